// Over ROS, hil.launch (hil_drive.test): a command reaches the physics through the DCX driver, line and
// emulator (dcx, odom and the true pose follow it; the driver's watchdog stops the vehicle); every
// public topic has exactly one publisher, the driver's; each sensor topic comes at its line-limited
// rate with sane values: the GPS within 5 sigma of the true antenna, the gyro near the true yaw rate,
// 361-beam scans and eight sonars with REP-117 values, strictly increasing dcx stamps; and the busy
// manager's physics loses no step. A Twist on cmd_vel takes the same path.
#include <algorithm>
#include <cmath>
#include <string>

#include <GeographicLib/LocalCartesian.hpp>
#include <gtest/gtest.h>
#include <geometry_msgs/Twist.h>
#include <sensor_msgs/JointState.h>
#include <sensor_msgs/LaserScan.h>
#include <sensor_msgs/Range.h>

#include "romeo/DcxState.h"
#include "romeo/DriveCommand.h"
#include "romeo/ros/urdf_mount.h"
#include "sensor_test_helpers.h"
#include "test_helpers.h"

using romeo_test::masterPublisherCount;
using romeo_test::PointTruth;
using romeo_test::Recorder;
using romeo_test::truthAt;
using romeo_test::waitFor;

namespace
{

constexpr double kSpeed = 1.5, kCurvature = 0.1;

/// Messages per second over the last `window` seconds of a recording (by receipt count and stamps).
template <typename Msg>
double rateOf(const Recorder<Msg>& r, double window)
{
  const auto& m = r.msgs();
  if (m.size() < 2)
    return 0.0;
  const double end = m.back()->header.stamp.toSec();
  const auto first = std::find_if(m.begin(), m.end(), [&](const auto& x) { return x->header.stamp.toSec() >= end - window; });
  const double span = end - (*first)->header.stamp.toSec();
  return span > 0.0 ? static_cast<double>(m.end() - first - 1) / span : 0.0;
}

class HilDrive : public ::testing::Test
{
protected:
  void SetUp() override
  {
    for (int i = 0; i < 8; ++i)
      sonars_.emplace_back(new Recorder<sensor_msgs::Range>(nh_, "sonar/" + std::to_string(i)));
    cmd_ = nh_.advertise<romeo::DriveCommand>("cmd", 10);
  }
  void drive(bool on)
  {
    if (!on)
    {
      timer_.stop();
      return;
    }
    timer_ = nh_.createWallTimer(ros::WallDuration(0.1), [this](const ros::WallTimerEvent&) {
      romeo::DriveCommand c;
      c.speed = kSpeed;
      c.curvature = kCurvature;
      cmd_.publish(c);
    });
  }

  ros::NodeHandle nh_{ "romeo23" };
  Recorder<nav_msgs::Odometry> truth_{ nh_, "ground_truth" };
  Recorder<nav_msgs::Odometry> odom_{ nh_, "odom" };
  Recorder<romeo::DcxState> dcx_{ nh_, "dcx" };
  Recorder<sensor_msgs::JointState> joints_{ nh_, "joint_states" };
  Recorder<sensor_msgs::NavSatFix> fix_{ nh_, "gps/fix" };
  Recorder<geometry_msgs::TwistWithCovarianceStamped> vel_{ nh_, "gps/vel" };
  Recorder<sensor_msgs::Imu> gyro_{ nh_, "gyro" };
  Recorder<sensor_msgs::LaserScan> scan_{ nh_, "scan" };
  std::vector<std::unique_ptr<Recorder<sensor_msgs::Range>>> sonars_;
  ros::Publisher cmd_;
  ros::WallTimer timer_;
};

TEST_F(HilDrive, CommandToSensorsThroughTheHardwarePath)
{
  // Everything up: the drivers configured their devices (the SICK start-up included).
  auto all_up = [&] {
    bool sonars = std::all_of(sonars_.begin(), sonars_.end(), [](const auto& s) { return !s->empty(); });
    return sonars && !truth_.empty() && !odom_.empty() && !dcx_.empty() && !joints_.empty() && !fix_.empty() &&
           !vel_.empty() && !gyro_.empty() && !scan_.empty() && cmd_.getNumSubscribers() > 0;
  };
  ASSERT_TRUE(waitFor(all_up, 40.0));
  // One publisher each: the drivers'. The simulator's dcx and joint_states went to hil/.
  for (const char* t : { "dcx", "joint_states", "odom", "gps/fix", "gps/vel", "gyro", "scan", "sonar/0", "sonar/7" })
    EXPECT_EQ(masterPublisherCount(std::string("/romeo23/") + t), 1u) << t;
  EXPECT_EQ(masterPublisherCount("/romeo23/hil/dcx"), 1u);

  drive(true);
  ASSERT_TRUE(waitFor([&] { return truth_.last().twist.twist.linear.x > 1.3; }, 10.0)) << "cmd never reached the physics";
  dcx_.clear();
  odom_.clear();
  joints_.clear();
  fix_.clear();
  vel_.clear();
  gyro_.clear();
  scan_.clear();
  for (auto& s : sonars_)
    s->clear();
  truth_.clear();
  romeo_test::spinFor(4.0);  // observe while driving: rates and values

  EXPECT_NEAR(rateOf(dcx_, 3.0), 20.0, 1.5);
  EXPECT_NEAR(rateOf(odom_, 3.0), 20.0, 1.5);
  EXPECT_NEAR(rateOf(joints_, 3.0), 20.0, 1.5);
  EXPECT_NEAR(rateOf(fix_, 3.0), 5.0, 0.7);
  EXPECT_NEAR(rateOf(vel_, 3.0), 5.0, 0.7);
  EXPECT_NEAR(rateOf(gyro_, 3.0), 50.0, 4.0);
  // 361 values at 38400 baud are 0.19 s on the wire: the sensor sends every other 10 Hz epoch.
  EXPECT_NEAR(rateOf(scan_, 3.0), 5.0, 0.7);
  for (auto& s : sonars_)
    EXPECT_NEAR(rateOf(*s, 3.0), 10.0, 1.0);

  // The physics kept to the clock: consecutive ground_truth messages (seq + 1; a gap in seq is this
  // node missing messages) are one 10 ms step apart. A loaded manager's timer skips ticks; the
  // simulator makes them up.
  const auto& t = truth_.msgs();
  ASSERT_GT(t.size(), 300u);
  int lost = 0;
  for (std::size_t i = 1; i < t.size(); ++i)
    if (t[i]->header.seq == t[i - 1]->header.seq + 1)
      lost += std::fabs((t[i]->header.stamp - t[i - 1]->header.stamp).toSec() - 0.01) > 1e-6;
  EXPECT_EQ(lost, 0) << "ground_truth stamps jump between consecutive messages: physics steps lost";

  // dcx: the measured speed follows the truth; stamps strictly increasing (the controller's clock).
  ASSERT_GT(dcx_.msgs().size(), 40u);
  for (std::size_t i = 1; i < dcx_.msgs().size(); ++i)
    ASSERT_GT(dcx_.msgs()[i]->header.stamp, dcx_.msgs()[i - 1]->header.stamp) << i;
  EXPECT_NEAR(dcx_.last().speed, truth_.last().twist.twist.linear.x, 0.1);
  EXPECT_NEAR(dcx_.last().curvature, kCurvature, 0.01);
  EXPECT_EQ(dcx_.last().header.frame_id, "romeo23/base_link");
  EXPECT_GE(odom_.msgs().size() + 2, dcx_.msgs().size()) << "odometry dropped dcx samples";

  // gyro: the true yaw rate v * curvature, within the noise and the scale and turn-on errors.
  const double truth_rate = truth_.last().twist.twist.angular.z;
  EXPECT_NEAR(gyro_.last().angular_velocity.z, truth_rate, 0.005);
  EXPECT_EQ(gyro_.last().header.frame_id, "romeo23/gyro_link");
  EXPECT_GT(gyro_.last().angular_velocity_covariance[8], 0.0);

  // gps: each fix within 5 sigma of the true antenna position at its stamp.
  double lat0 = 0, lon0 = 0, alt0 = 0;
  ASSERT_TRUE(nh_.getParam("gps_emulator/datum_lat", lat0) && nh_.getParam("gps_emulator/datum_lon", lon0) &&
              nh_.getParam("gps_emulator/datum_alt", alt0));
  const GeographicLib::LocalCartesian datum(lat0, lon0, alt0);
  const Eigen::Vector3d antenna = romeo::readMount(nh_, "base_link", "gps_link").translation();
  int checked = 0;
  for (const auto& f : fix_.msgs())
  {
    ASSERT_TRUE(romeo_test::allFinite(*f));
    EXPECT_EQ(f->header.frame_id, "romeo23/gps_link");
    EXPECT_EQ(f->status.status, sensor_msgs::NavSatStatus::STATUS_GBAS_FIX);
    EXPECT_EQ(f->position_covariance_type, sensor_msgs::NavSatFix::COVARIANCE_TYPE_DIAGONAL_KNOWN) << "from GST";
    EXPECT_LT(romeo_test::offGrid(f->header.stamp, 0.2), 1e-6) << "the receiver's time of validity";
    PointTruth t;
    if (!truthAt(truth_.msgs(), f->header.stamp.toSec(), antenna, t))
      continue;
    Eigen::Vector3d enu;
    datum.Forward(f->latitude, f->longitude, f->altitude, enu.x(), enu.y(), enu.z());
    const double sigma_h = std::sqrt(f->position_covariance[0]);
    EXPECT_LT(std::hypot(enu.x() - t.position.x(), enu.y() - t.position.y()), 5.0 * sigma_h);
    ++checked;
  }
  EXPECT_GE(checked, 10);

  // scan and sonars: the configured shapes, REP-117 values, something seen.
  const sensor_msgs::LaserScan& s = scan_.last();
  EXPECT_EQ(s.header.frame_id, "romeo23/laser_link");
  ASSERT_EQ(s.ranges.size(), 361u);
  EXPECT_NEAR(s.angle_increment, M_PI / 360.0, 1e-6);
  int finite = 0;
  for (float r : s.ranges)
  {
    ASSERT_FALSE(std::isnan(r));
    if (std::isfinite(r))
    {
      EXPECT_GE(r, s.range_min);
      EXPECT_LE(r, s.range_max);
      ++finite;
    }
  }
  EXPECT_GT(finite, 10) << "the campus is not empty within 8 m";
  for (int i = 0; i < 8; ++i)
  {
    const sensor_msgs::Range& r = sonars_[i]->last();
    EXPECT_EQ(r.header.frame_id, "romeo23/sonar_" + std::to_string(i) + "_link");
    EXPECT_EQ(r.radiation_type, sensor_msgs::Range::ULTRASOUND);
    EXPECT_FALSE(std::isnan(r.range));
  }

  // Commands stop: the driver's watchdog sends stop set-points, the vehicle comes to rest.
  drive(false);
  EXPECT_TRUE(waitFor([&] { return std::fabs(truth_.last().twist.twist.linear.x) < 0.02; }, 10.0));
  EXPECT_TRUE(waitFor([&] { return std::fabs(dcx_.last().speed) < 0.05; }, 3.0));
}

TEST_F(HilDrive, ATwistOnCmdVelGoesDownTheDcxLineToo)
{
  // The DCX driver takes geometry_msgs/Twist as the simulator does. The simulator's own cmd_vel is
  // remapped to hil/ plumbing that nobody publishes on, so a Twist reaches the physics only down the DCX
  // line. (Both nodelets share one manager node: the master cannot tell them apart on the public topic.)
  ros::Publisher cmd_vel = nh_.advertise<geometry_msgs::Twist>("cmd_vel", 10);
  ASSERT_TRUE(waitFor([&] { return cmd_vel.getNumSubscribers() > 0 && !truth_.empty() && !dcx_.empty(); }, 20.0));
  EXPECT_EQ(romeo_test::masterSubscriberCount("/romeo23/hil/cmd_vel"), 1u) << "the simulator's, remapped";
  EXPECT_EQ(romeo_test::masterPublisherCount("/romeo23/hil/cmd_vel"), 0u);
  geometry_msgs::Twist t;
  t.linear.x = kSpeed;
  t.angular.z = kSpeed * -kCurvature;  // curvature -0.1 1/m: right, unlike the cmd test before
  ros::WallTimer timer = nh_.createWallTimer(ros::WallDuration(0.1), [&](const ros::WallTimerEvent&) { cmd_vel.publish(t); });
  ASSERT_TRUE(waitFor([&] { return truth_.last().twist.twist.linear.x > 1.3; }, 10.0)) << "cmd_vel never reached the physics";
  EXPECT_TRUE(waitFor([&] { return std::fabs(dcx_.last().curvature + kCurvature) < 0.01; }, 5.0)) << dcx_.last().curvature;
  EXPECT_TRUE(waitFor([&] { return std::fabs(truth_.last().twist.twist.angular.z - t.angular.z) < 0.01; }, 5.0));
  // The driver's watchdog covers cmd_vel: no more Twists, the vehicle comes to rest.
  timer.stop();
  EXPECT_TRUE(waitFor([&] { return std::fabs(truth_.last().twist.twist.linear.x) < 0.02; }, 10.0));
}

}  // namespace

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_hil_drive");
  return RUN_ALL_TESTS();
}
