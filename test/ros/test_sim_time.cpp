// Over ROS: with use_sim_time and real_time_factor 10, simulated time (and every stamp) advances ten
// times faster than wall time, and every message is stamped in simulated time.
#include <gtest/gtest.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/LaserScan.h>
#include <sensor_msgs/NavSatFix.h>
#include <sensor_msgs/Range.h>

#include "romeo/DcxState.h"
#include "test_helpers.h"

using romeo_test::Recorder;
using romeo_test::waitFor;

namespace
{
constexpr double kFactor = 10.0;

TEST(SimTime, StampsAdvanceAtTheRealTimeFactor)
{
  ros::NodeHandle nh("romeo14");
  Recorder<nav_msgs::Odometry> truth(nh, "ground_truth"), odom(nh, "odom");
  Recorder<sensor_msgs::LaserScan> scan(nh, "scan");
  Recorder<sensor_msgs::Imu> gyro(nh, "gyro");
  Recorder<sensor_msgs::NavSatFix> fix(nh, "gps/fix");
  Recorder<sensor_msgs::Range> sonar(nh, "sonar/0");
  Recorder<romeo::DcxState> dcx(nh, "dcx");
  ASSERT_TRUE(waitFor([&] { return !truth.empty() && !scan.empty() && !fix.empty(); }, 60.0));
  // Skip the start-up, then measure over three seconds of wall time.
  ASSERT_TRUE(waitFor([&] { return truth.last().header.stamp.toSec() > 5.0; }, 30.0));
  const ros::WallTime w0 = ros::WallTime::now();
  const double s0 = truth.last().header.stamp.toSec();
  romeo_test::spinFor(3.0);
  const double wall = (ros::WallTime::now() - w0).toSec();
  const double sim = truth.last().header.stamp.toSec() - s0;
  const double factor = sim / wall;
  RecordProperty("achieved_real_time_factor", std::to_string(factor));
  EXPECT_NEAR(factor, kFactor, 0.15 * kFactor);
  // Simulated time started at 1 s: every stamp is small, none is Unix time.
  const double now = truth.last().header.stamp.toSec();
  for (double t : { odom.last().header.stamp.toSec(), scan.last().header.stamp.toSec(),
                    gyro.last().header.stamp.toSec(), fix.last().header.stamp.toSec(),
                    sonar.last().header.stamp.toSec(), dcx.last().header.stamp.toSec() })
  {
    EXPECT_GT(t, 1.0);
    // Recent: within a second of simulated time of the newest ground_truth. Not "not after it": each
    // topic has its own connection, so this process may take a sensor message in before the
    // ground_truth of the same step.
    EXPECT_NEAR(t, now, 1.0);
  }
  // ground_truth is stamped at every 10 ms step: no step skipped or merged at ten times real time. The
  // publisher numbers what it sends (header.seq), so a message this subscriber dropped (its queue full
  // on a loaded machine) is told apart from a step the simulator skipped: the stamps of any two
  // messages are 10 ms times the difference of their numbers.
  const auto& m = truth.msgs();
  std::size_t consecutive = 0;
  for (std::size_t i = 1; i < m.size(); ++i)
  {
    const double steps = static_cast<double>(m[i]->header.seq) - static_cast<double>(m[i - 1]->header.seq);
    ASSERT_GE(steps, 1.0) << i;
    ASSERT_NEAR((m[i]->header.stamp - m[i - 1]->header.stamp).toSec(), 0.01 * steps, 1e-9) << i;
    consecutive += steps == 1.0;
  }
  EXPECT_GT(consecutive, 1000u);  // ~3 s of wall time at 10x real time and 100 Hz: ~3000 steps
}
}  // namespace

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_sim_time");
  return RUN_ALL_TESTS();
}
