// Over ROS: loading a caster with a world file that does not exist fails with an error naming the file
// and the reason; the load is refused (nothing half-runs), the manager survives and the vehicle runs on.
#include <rosgraph_msgs/Log.h>

#include <gtest/gtest.h>

#include "../process_helpers.h"
#include "test_helpers.h"

using romeo_test::Recorder;
using romeo_test::waitFor;

namespace
{
const char kBadWorld[] = "/nonexistent/no_such_world.bt";

class BadWorld : public ::testing::TestWithParam<const char*>
{
};

TEST_P(BadWorld, ClearErrorAndTheManagerSurvives)
{
  const std::string type = GetParam();
  const std::string name = "bad_" + type.substr(type.find('/') + 1);
  ros::NodeHandle nh;
  Recorder<rosgraph_msgs::Log> log(nh, "/rosout");
  Recorder<nav_msgs::Odometry> truth(nh, "/romeo9/ground_truth");
  ASSERT_TRUE(waitFor([&] { return !truth.empty(); }, 30.0));
  ros::param::set("/romeo9/" + name + "/world", std::string(kBadWorld));
  // Wait until every node's /rosout publisher (the manager's among them) is connected to us, so that
  // no error can be missed.
  ASSERT_TRUE(waitFor(
      [&] {
        const std::size_t n = romeo_test::masterPublisherCount("/rosout");
        return n > 0 && log.publishers() >= n;
      },
      10.0));

  const romeo_test::Child c = romeo_test::spawnInGroup(
      { "rosrun", "nodelet", "nodelet", "load", type, "/romeo9/manager", "__name:=" + name, "__ns:=/romeo9" },
      "/tmp/romeo_test_bad_world.out");
  const int status = romeo_test::waitExit(c, 20.0);
  ASSERT_NE(status, -1) << "the load did not end";
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) != 0) << "the load must be refused";

  auto fatal_names_the_file = [&] {
    for (const auto& m : log.msgs())
      if (m->level == rosgraph_msgs::Log::FATAL && m->msg.find("/romeo9/" + name) != std::string::npos &&
          m->msg.find("world file '" + std::string(kBadWorld) + "'") != std::string::npos &&
          m->msg.find("cannot open") != std::string::npos)
        return true;
    return false;
  };
  EXPECT_TRUE(waitFor(fatal_names_the_file, 10.0));
  // The manager and the vehicle's other nodelets keep going.
  truth.clear();
  EXPECT_TRUE(waitFor([&] { return truth.msgs().size() > 50; }, 10.0));
}

INSTANTIATE_TEST_SUITE_P(Casters, BadWorld, ::testing::Values("romeo/LaserSimulator", "romeo/SonarSimulator"));
}  // namespace

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_bad_world");
  return RUN_ALL_TESTS();
}
