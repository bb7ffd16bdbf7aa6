// The messages of the publishing components shared by the simulators and the hardware drivers (laser,
// sonar, DCX, joint states) and the GPS covariance types a driver reports (no master needed).
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "romeo/ros/common/dcx_publisher.h"
#include "romeo/ros/common/gps_publisher.h"
#include "romeo/ros/common/joint_states_publisher.h"
#include "romeo/ros/common/laser_publisher.h"
#include "romeo/ros/common/sonar_publisher.h"

namespace romeo
{
namespace
{

constexpr float kInf = std::numeric_limits<float>::infinity();

TEST(LaserMessages, SimulatedLmsFields)
{
  LaserConfig l;  // SICK LMS 200 defaults: 180 deg at 0.5 deg, 10 Hz
  const LaserPublisherConfig c = laserPublisherConfig(l, "romeo4/laser_link");
  const sensor_msgs::LaserScan s = scanOf(ros::Time(100, 5), { 1.0f, kInf, -kInf }, c);
  EXPECT_EQ(s.header.stamp, ros::Time(100, 5));
  EXPECT_EQ(s.header.frame_id, "romeo4/laser_link");
  EXPECT_FLOAT_EQ(s.angle_min, -M_PI / 2);
  EXPECT_FLOAT_EQ(s.angle_max, M_PI / 2);
  EXPECT_FLOAT_EQ(s.angle_increment, M_PI / 360);
  // 0.5 deg of a mirror turning at 75 Hz.
  EXPECT_FLOAT_EQ(s.time_increment, 1.0 / 75.0 / 720.0);
  EXPECT_FLOAT_EQ(s.scan_time, 0.1);
  EXPECT_FLOAT_EQ(s.range_min, 0.1);
  EXPECT_FLOAT_EQ(s.range_max, 30.0);
  ASSERT_EQ(s.ranges.size(), 3u);
  EXPECT_EQ(s.ranges[1], kInf);
  EXPECT_EQ(s.ranges[2], -kInf);
  EXPECT_TRUE(s.intensities.empty());
}

TEST(SonarMessages, UltrasoundRangeOfEachSonar)
{
  RobotFrames frames;
  frames.prefix = "romeo4";
  SonarPublisherConfig c;
  c.frame_ids = sonarFrameIds(frames, 8);
  c.field_of_view = 0.4363;
  c.range_min = 0.15;
  c.range_max = 6.0;
  ASSERT_EQ(c.frame_ids.size(), 8u);
  EXPECT_EQ(c.frame_ids[7], "romeo4/sonar_7_link");
  const sensor_msgs::Range r = rangeOf(ros::Time(7.5), 3, 1.234f, c);
  EXPECT_EQ(r.header.frame_id, "romeo4/sonar_3_link");
  EXPECT_EQ(r.radiation_type, sensor_msgs::Range::ULTRASOUND);
  EXPECT_FLOAT_EQ(r.field_of_view, 0.4363f);
  EXPECT_FLOAT_EQ(r.min_range, 0.15f);
  EXPECT_FLOAT_EQ(r.max_range, 6.0f);
  EXPECT_FLOAT_EQ(r.range, 1.234f);
  EXPECT_THROW(rangeOf(ros::Time(7.5), 8, 1.0f, c), std::out_of_range);
}

TEST(DcxMessages, MeasurementFields)
{
  DcxMeasurement m;
  m.speed = 1.5;
  m.curvature = 0.1;
  m.steering_angle = 0.163;
  m.traction_ticks = 123456789012LL;
  m.steering_ticks = -640;
  const DcxState s = dcxStateOf(ros::Time(3.25), m, "romeo4/base_link");
  EXPECT_EQ(s.header.frame_id, "romeo4/base_link");
  EXPECT_EQ(s.header.stamp, ros::Time(3.25));
  EXPECT_EQ(s.speed, 1.5);
  EXPECT_EQ(s.curvature, 0.1);
  EXPECT_EQ(s.steering_angle, 0.163);
  EXPECT_EQ(s.traction_ticks, 123456789012LL);
  EXPECT_EQ(s.steering_ticks, -640);
}

TEST(JointStateMessages, AckermannAnglesAndWheelSpin)
{
  VehicleConfig v;
  WheelSpin spin;
  spin.advance(v, 0.5, 0.0);  // half a metre straight: every wheel turns 0.5 / r (< pi, not wrapped)
  const sensor_msgs::JointState j = jointStatesOf(ros::Time(1.0), v, 0.0, spin);
  ASSERT_EQ(j.name.size(), 6u);
  ASSERT_EQ(j.position.size(), 6u);
  EXPECT_EQ(j.name[0], "front_left_steering_joint");
  EXPECT_DOUBLE_EQ(j.position[0], 0.0);
  EXPECT_NEAR(j.position[4], 0.5 / v.wheel_radius, 1e-12);
  const sensor_msgs::JointState left = jointStatesOf(ros::Time(1.0), v, 0.2, spin);
  EXPECT_GT(left.position[0], left.position[1]) << "the inner (left) wheel steers more";
}

GpsFix fixWith(GpsCovarianceType covariance)
{
  GpsFix f;
  f.stamp = 10.0;
  f.fix_type = GpsFixType::kDgps;
  f.lat_deg = 37.41;
  f.lon_deg = -6.0;
  f.position_sigma = Eigen::Vector3d(0.6, 0.6, 1.2);
  f.covariance = covariance;
  return f;
}

TEST(GpsCovariance, KnownApproximatedUnknown)
{
  const GpsPublisherConfig c{ "romeo4/gps_link" };
  using sensor_msgs::NavSatFix;
  EXPECT_EQ(navSatFixOf(fixWith(GpsCovarianceType::kKnown), c).position_covariance_type,
            NavSatFix::COVARIANCE_TYPE_DIAGONAL_KNOWN);
  const NavSatFix approx = navSatFixOf(fixWith(GpsCovarianceType::kApproximated), c);
  EXPECT_EQ(approx.position_covariance_type, NavSatFix::COVARIANCE_TYPE_APPROXIMATED);
  EXPECT_DOUBLE_EQ(approx.position_covariance[0], 0.36);
  EXPECT_DOUBLE_EQ(approx.position_covariance[8], 1.44);
  const NavSatFix unknown = navSatFixOf(fixWith(GpsCovarianceType::kUnknown), c);
  EXPECT_EQ(unknown.position_covariance_type, NavSatFix::COVARIANCE_TYPE_UNKNOWN);
  EXPECT_EQ(unknown.position_covariance[0], 0.0);
  EXPECT_EQ(unknown.latitude, 37.41) << "a position without a covariance is still a position";
}

}  // namespace
}  // namespace romeo
