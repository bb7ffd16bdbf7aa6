// A fleet split over two nodelet managers (fleet_two_hosts.launch, both "hosts" this machine) offers the
// same topics (names and types) and the same tf frames as the same fleet in one manager.
#include <set>
#include <string>

#include <gtest/gtest.h>
#include <tf2_msgs/TFMessage.h>

#include "../process_helpers.h"
#include "test_helpers.h"

using romeo_test::waitFor;

namespace
{
struct Graph
{
  std::set<std::string> topics;  // "name type", vehicle topics and /tf, /tf_static, /world_markers
  std::set<std::string> frames;  // "parent -> child"
  std::set<std::string> nodes;
};

Graph observe(const std::vector<std::string>& launch_cmd, const std::string& out)
{
  Graph g;
  const romeo_test::Child c = romeo_test::spawnInGroup(launch_cmd, out);
  ros::NodeHandle nh;
  auto tfCb = [&g](const tf2_msgs::TFMessage::ConstPtr& m) {
    for (const auto& t : m->transforms)
      g.frames.insert(t.header.frame_id + " -> " + t.child_frame_id);
  };
  ros::Subscriber tf = nh.subscribe<tf2_msgs::TFMessage>("/tf", 1000, tfCb);
  ros::Subscriber tf_static = nh.subscribe<tf2_msgs::TFMessage>("/tf_static", 1000, tfCb);
  // Three vehicles: each has map->odom, odom->base_link, and robot_state_publisher's 17 links.
  const bool up = waitFor(
      [&] {
        ros::master::V_TopicInfo all;
        std::size_t scans = 0;
        if (ros::master::getTopics(all))
          for (const auto& t : all)
            scans += t.name.size() > 5 && t.name.compare(t.name.size() - 5, 5, "/scan") == 0;
        return scans == 3 && g.frames.size() >= 3 * 19;
      },
      90.0);
  romeo_test::spinFor(1.0);
  ros::master::V_TopicInfo all;
  ros::master::getTopics(all);
  for (const auto& t : all)
    if (t.name.rfind("/romeo", 0) == 0 || t.name == "/tf" || t.name == "/tf_static" || t.name == "/world_markers")
      g.topics.insert(t.name + " " + t.datatype);
  std::vector<std::string> nodes;
  ros::master::getNodes(nodes);
  g.nodes.insert(nodes.begin(), nodes.end());
  EXPECT_TRUE(up) << romeo_test::slurp(out);
  kill(-c.pid, SIGINT);
  romeo_test::waitExit(c, 20.0);
  if (!romeo_test::groupGone(c.pid, 10.0))
    kill(-c.pid, SIGKILL);
  // Let the master forget the first graph before the second starts.
  waitFor(
      [] {
        std::vector<std::string> n;
        ros::master::getNodes(n);
        for (const std::string& s : n)
          if (s.rfind("/fleet_manager", 0) == 0 || s.find("robot_state_publisher") != std::string::npos)
            return false;
        return true;
      },
      20.0);
  return g;
}

TEST(TwoManagers, SameTopicsAndFramesAsOneManager)
{
  const std::string fleet = std::string("fleet:=") + ROMEO_TEST_DATA + "/fleet/facing.yaml";
  const Graph one = observe({ "roslaunch", "romeo", "fleet.launch", fleet }, "/tmp/romeo_one_manager.out");
  const Graph two = observe({ "roslaunch", "romeo", "fleet_two_hosts.launch", fleet, "ids_a:=[11, 12]", "ids_b:=[13]" },
                            "/tmp/romeo_two_managers.out");
  EXPECT_TRUE(one.nodes.count("/fleet_manager"));
  EXPECT_TRUE(two.nodes.count("/fleet_manager_a"));
  EXPECT_TRUE(two.nodes.count("/fleet_manager_b"));
  EXPECT_GT(one.topics.size(), 3u * 15u);
  EXPECT_EQ(one.topics, two.topics);
  EXPECT_GE(one.frames.size(), 3u * 19u);
  EXPECT_EQ(one.frames, two.frames);
}
}  // namespace

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_two_managers");
  return RUN_ALL_TESTS();
}
