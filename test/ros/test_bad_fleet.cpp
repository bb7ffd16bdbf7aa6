// A fleet file with a duplicate id or an unknown override: one FATAL line naming the entry, and nothing
// starts (no vehicle topic is ever advertised).
#include <gtest/gtest.h>

#include "../process_helpers.h"
#include "test_helpers.h"

using romeo_test::waitFor;

namespace
{

class BadFleet : public ::testing::TestWithParam<std::pair<const char*, const char*>>
{
};

TEST_P(BadFleet, NamedErrorAndNothingStarts)
{
  const std::string file = std::string(ROMEO_TEST_DATA) + "/fleet/" + GetParam().first;
  const romeo_test::Child c = romeo_test::spawnInGroup(
      { "roslaunch", "romeo", "fleet.launch", "fleet:=" + file, "world_markers:=false" }, "/tmp/romeo_bad_fleet.out");
  bool vehicle_topic = false;
  const int status = [&] {
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(60.0);
    while (ros::WallTime::now() < end)
    {
      ros::master::V_TopicInfo topics;
      if (ros::master::getTopics(topics))
        for (const auto& t : topics)
          vehicle_topic = vehicle_topic || t.name.rfind("/romeo2", 0) == 0;
      const int s = romeo_test::waitExit(c, 0.05);
      if (s != -1)
        return s;
    }
    return -1;
  }();
  if (status == -1)
    kill(-c.pid, SIGKILL);
  ASSERT_NE(status, -1) << "roslaunch did not stop after the manager refused the fleet";
  const std::string out = romeo_test::slurp(c.output_path);
  EXPECT_NE(out.find("bad fleet, nothing started"), std::string::npos) << out;
  EXPECT_NE(out.find(GetParam().second), std::string::npos) << out;
  EXPECT_FALSE(vehicle_topic);
  EXPECT_TRUE(romeo_test::groupGone(c.pid, 5.0));
}

INSTANTIATE_TEST_SUITE_P(Files, BadFleet,
                         ::testing::Values(std::make_pair("bad_duplicate.yaml", "'vehicles[2].id': duplicate robot id 21"),
                                           std::make_pair("bad_override.yaml",
                                                          "'vehicles[0].overrides.laser.range_nois': unknown parameter")));
}  // namespace

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_bad_fleet");
  return RUN_ALL_TESTS();
}
