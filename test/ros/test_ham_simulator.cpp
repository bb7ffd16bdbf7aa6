// `ham_simulator <id> <x> <y> <deg>` starts robot <id> at that pose; Ctrl+C (SIGINT to its process group,
// as a terminal sends it) ends every process it started within 5 s.
#include <cmath>

#include <gtest/gtest.h>

#include "../process_helpers.h"
#include "test_helpers.h"

using romeo_test::Recorder;
using romeo_test::waitFor;
using romeo_test::yawOf;

namespace
{

TEST(HamSimulator, StartsTheRobotAtThePoseAndStopsOnSigint)
{
  const romeo_test::Child c =
      romeo_test::spawnInGroup({ HAM_SIMULATOR_PATH, "7", "1.5", "-2", "-45" }, "/tmp/romeo_test_ham_simulator.out");
  ros::NodeHandle nh("romeo7");
  Recorder<nav_msgs::Odometry> truth(nh, "ground_truth");
  const bool up = waitFor([&] { return !truth.empty(); }, 40.0);
  if (!up)
    kill(-c.pid, SIGKILL);
  ASSERT_TRUE(up) << romeo_test::slurp(c.output_path);
  EXPECT_NEAR(truth.last().pose.pose.position.x, 1.5, 1e-9);
  EXPECT_NEAR(truth.last().pose.pose.position.y, -2.0, 1e-9);
  EXPECT_NEAR(yawOf(truth.last()), 45.0 * M_PI / 180.0, 1e-9);  // seed -45 deg from +Y = REP-103 +45 deg
  EXPECT_EQ(truth.last().child_frame_id, "romeo7/base_link");

  const ros::WallTime t0 = ros::WallTime::now();
  ASSERT_EQ(kill(-c.pid, SIGINT), 0);
  const int status = romeo_test::waitExit(c, 5.0);
  const bool gone = romeo_test::groupGone(c.pid, std::max(0.0, 5.0 - (ros::WallTime::now() - t0).toSec()));
  const double took = (ros::WallTime::now() - t0).toSec();
  if (!gone)
    kill(-c.pid, SIGKILL);
  EXPECT_NE(status, -1) << "ham_simulator did not exit within 5 s";
  EXPECT_TRUE(gone) << "processes of ham_simulator still alive after 5 s";
  EXPECT_LT(took, 5.0);
  RecordProperty("sigint_to_all_gone_s", std::to_string(took));
}
}  // namespace

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_ham_simulator");
  return RUN_ALL_TESTS();
}
