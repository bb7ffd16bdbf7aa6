// Over ROS (seed_timing.test): the seed-fidelity parameters. config/seed_timing.yaml, loaded through
// sim.launch's `overrides`, times every sensor at the seed's T_CONTROL of 50 ms; cmd_timeout 0 keeps the
// last reference when commands stop, as the seed's HAM does; dcx_speed_at rear_left measures the speed
// at the rear left wheel, v (1 - gamma track / 2) on a curve.
#include <cmath>
#include <string>

#include <gtest/gtest.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/JointState.h>
#include <sensor_msgs/LaserScan.h>
#include <sensor_msgs/NavSatFix.h>
#include <sensor_msgs/Range.h>

#include "romeo/DcxState.h"
#include "romeo/DriveCommand.h"
#include "test_helpers.h"

using romeo_test::Recorder;
using romeo_test::waitFor;

namespace
{
constexpr double kTControl = 0.05, kTrack = 1.20;

/// Stamp spacing of consecutive messages (seq + 1) of a recording: the number of pairs, and how many
/// were not kTControl apart.
template <typename Msg>
std::pair<int, int> spacing(const Recorder<Msg>& r)
{
  int pairs = 0, off = 0;
  const auto& m = r.msgs();
  for (std::size_t i = 1; i < m.size(); ++i)
    if (m[i]->header.seq == m[i - 1]->header.seq + 1)
    {
      ++pairs;
      off += std::fabs((m[i]->header.stamp - m[i - 1]->header.stamp).toSec() - kTControl) > 1e-6;
    }
  return { pairs, off };
}

class SeedTiming : public ::testing::Test
{
protected:
  ros::NodeHandle nh_{ "romeo12" };
  Recorder<nav_msgs::Odometry> truth_{ nh_, "ground_truth" };
  Recorder<romeo::DcxState> dcx_{ nh_, "dcx" };
  ros::Publisher cmd_ = nh_.advertise<romeo::DriveCommand>("cmd", 10);
};

TEST_F(SeedTiming, EverySensorEvery50ms)
{
  Recorder<nav_msgs::Odometry> odom(nh_, "odom");
  Recorder<sensor_msgs::JointState> joints(nh_, "joint_states");
  Recorder<sensor_msgs::LaserScan> scan(nh_, "scan");
  Recorder<sensor_msgs::Range> sonar(nh_, "sonar/0");
  Recorder<sensor_msgs::NavSatFix> fix(nh_, "gps/fix");
  Recorder<sensor_msgs::Imu> gyro(nh_, "gyro");
  auto enough = [](const auto& r) { return r.msgs().size() >= 25; };
  ASSERT_TRUE(waitFor([&] { return enough(dcx_) && enough(odom) && enough(joints) && enough(scan) && enough(sonar) &&
                                   enough(fix) && enough(gyro); }, 30.0))
      << dcx_.msgs().size() << " " << odom.msgs().size() << " " << joints.msgs().size() << " " << scan.msgs().size()
      << " " << sonar.msgs().size() << " " << fix.msgs().size() << " " << gyro.msgs().size();
  auto check = [](const std::string& topic, std::pair<int, int> s) {
    EXPECT_GE(s.first, 15) << topic;
    EXPECT_EQ(s.second, 0) << topic << ": " << s.second << " of " << s.first << " gaps are not 50 ms";
  };
  check("dcx", spacing(dcx_));
  check("odom", spacing(odom));
  check("scan", spacing(scan));
  check("sonar/0", spacing(sonar));
  check("gps/fix", spacing(fix));
  check("gyro", spacing(gyro));
  check("joint_states", spacing(joints));
}

TEST_F(SeedTiming, TheRearLeftWheelsSpeedAndNoWatchdog)
{
  ASSERT_TRUE(waitFor([&] { return !truth_.empty() && cmd_.getNumSubscribers() > 0; }, 20.0));
  const double v = 2.0, gamma = 0.2;
  romeo::DriveCommand c;
  c.speed = v;
  c.curvature = gamma;
  ros::WallTimer drive = nh_.createWallTimer(ros::WallDuration(0.05), [&](const ros::WallTimerEvent&) { cmd_.publish(c); });
  ASSERT_TRUE(waitFor([&] { return std::fabs(truth_.last().twist.twist.linear.x - v) < 1e-3; }, 20.0));

  // The inner rear wheel on a 5 m circle: 2 (1 - 0.2 * 0.6) = 1.76 m/s, not the centre's 2.
  dcx_.clear();
  ASSERT_TRUE(waitFor([&] { return dcx_.msgs().size() >= 40; }, 10.0));
  double mean = 0.0;
  for (const auto& m : dcx_.msgs())
    mean += m->speed / dcx_.msgs().size();
  EXPECT_NEAR(mean, v * (1.0 - gamma * 0.5 * kTrack), 0.005);
  EXPECT_NEAR(dcx_.last().curvature, gamma, 0.005);

  // Commands stop: with cmd_timeout 0 the last reference stands, for four times the default timeout.
  drive.stop();
  truth_.clear();
  romeo_test::spinFor(2.0);
  ASSERT_GT(truth_.msgs().size(), 100u);
  for (const auto& m : truth_.msgs())
    ASSERT_NEAR(m->twist.twist.linear.x, v, 1e-3) << "stopped without cmd_timeout";
  // An explicit stop still stops it.
  c.speed = 0.0;
  cmd_.publish(c);
  EXPECT_TRUE(waitFor([&] { return std::fabs(truth_.last().twist.twist.linear.x) < 0.05; }, 10.0));
}

}  // namespace

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_seed_timing");
  return RUN_ALL_TESTS();
}
