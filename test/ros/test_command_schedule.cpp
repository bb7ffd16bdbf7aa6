// Over ROS, in lockstep simulated time: a DriveCommand stamped in the future takes effect at its stamp
// (not when it arrives, and not never), up to 10 s ahead; one stamped further ahead is refused with an
// ERROR and never applied. All commands are published at once at T0 (the newest ground_truth stamp
// the test has seen; the manager's clock may be a little further on, hence the margins):
//   T0 + 3.0 ... 4.0  speed 1.5, straight       -> at rest before T0 + 3, moving after; the watchdog
//                                                  (cmd_timeout 0.5 s) stops it from T0 + 4.5
//   T0 + 9.0 ... 9.5  speed 0.8, curvature -0.1 -> at most 9 s ahead: accepted, applies at T0 + 9
//   T0 + 16.0         speed -1.0, curvature 0.2 -> 16 s ahead: refused, the vehicle never reverses
#include <rosgraph_msgs/Log.h>

#include <gtest/gtest.h>

#include "romeo/DriveCommand.h"
#include "test_helpers.h"

using romeo_test::Recorder;
using romeo_test::waitFor;

namespace
{
TEST(CommandSchedule, FutureStampsTakeEffectAtTheirStampAndBeyondTenSecondsAreRefused)
{
  ros::NodeHandle nh("romeo26");
  Recorder<nav_msgs::Odometry> truth(nh, "ground_truth");
  Recorder<rosgraph_msgs::Log> log(nh, "/rosout");
  ros::Publisher cmd = nh.advertise<romeo::DriveCommand>("cmd", 100);
  // Connected to every node's /rosout (the manager's among them) before the refused command goes out.
  ASSERT_TRUE(waitFor(
      [&] {
        return !truth.empty() && cmd.getNumSubscribers() > 0 &&
               log.publishers() >= romeo_test::masterNodeCount("/rosout", 0);
      },
      60.0));
  const double t0 = truth.last().header.stamp.toSec();
  auto send = [&](double at, double speed, double curvature) {
    romeo::DriveCommand c;
    c.header.stamp = ros::Time(t0 + at);
    c.speed = speed;
    c.curvature = curvature;
    cmd.publish(c);
  };
  for (int i = 0; i <= 10; ++i)
    send(3.0 + 0.1 * i, 1.5, 0.0);
  for (int i = 0; i <= 5; ++i)
    send(9.0 + 0.1 * i, 0.8, -0.1);
  send(16.0, -1.0, 0.2);
  ASSERT_TRUE(waitFor([&] { return truth.last().header.stamp.toSec() > t0 + 17.0; }, 60.0))
      << "simulated time stopped at " << truth.last().header.stamp.toSec() << " s";

  // The truth at T0 + x (the first message at or after it).
  auto at = [&](double x) -> const nav_msgs::Odometry& {
    for (const auto& m : truth.msgs())
      if (m->header.stamp.toSec() >= t0 + x - 1e-9)
        return *m;
    return truth.last();
  };
  const double x0 = at(0.0).pose.pose.position.x, y0 = at(0.0).pose.pose.position.y;
  int before = 0;
  for (const auto& m : truth.msgs())
  {
    const double t = m->header.stamp.toSec() - t0;
    // (The step that reaches the stamp already moves: stamps up to 1 µs short of it, for rounding.)
    if (t >= 0.0 && t < 3.0 - 1e-6)
    {
      ++before;
      EXPECT_EQ(m->twist.twist.linear.x, 0.0) << "moving at T0 + " << t << " s, before the first stamp";
      EXPECT_EQ(m->pose.pose.position.x, x0);
      EXPECT_EQ(m->pose.pose.position.y, y0);
    }
    // The refused command (reverse) never applies.
    EXPECT_GT(m->twist.twist.linear.x, -1e-6) << "reversing at T0 + " << t << " s";
  }
  EXPECT_GT(before, 50) << "ground_truth messages between T0 and T0 + 3 s";
  // From the first stamp on it drives (speed lag 1 s: 1.5·(1 − e^{−0.2}) = 0.27 m/s after 0.2 s).
  EXPECT_GT(at(3.2).twist.twist.linear.x, 0.2);
  EXPECT_GT(at(4.0).twist.twist.linear.x, 0.8);
  // Stopped by the watchdog well before the second series.
  EXPECT_LT(at(8.95).twist.twist.linear.x, 0.03);
  // The 9 s-ahead series applies at its stamp: speeding up again and turning right.
  EXPECT_GT(at(9.4).twist.twist.linear.x, at(8.95).twist.twist.linear.x + 0.1);
  EXPECT_LT(at(9.6).twist.twist.angular.z, -0.005);
  bool refused = false;
  for (const auto& m : log.msgs())
    refused = refused || (m->level == rosgraph_msgs::Log::ERROR &&
                          m->msg.find("refused a command stamped") != std::string::npos);
  EXPECT_TRUE(refused) << "no ERROR about the command stamped 16 s ahead";
}
}  // namespace

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_command_schedule");
  return RUN_ALL_TESTS();
}
