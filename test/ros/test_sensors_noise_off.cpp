// Over ROS, every error switched off (sensors_noise_off.test): each fix is the true antenna position at its
// stamp converted to WGS-84 by an independent GeographicLib::LocalCartesian on the same datum (1e-9 deg),
// gps/vel the antenna's true velocity, and each gyro sample the true yaw rate at its stamp. Matching at
// the stamp, while the vehicle moves at 2 m/s, is what shows the stamp is the time of validity.
#include <cmath>

#include <GeographicLib/LocalCartesian.hpp>
#include <gtest/gtest.h>

#include "romeo/DriveCommand.h"
#include "romeo/ros/common/urdf_mount.h"
#include "sensor_test_helpers.h"
#include "test_helpers.h"

using romeo_test::PointTruth;
using romeo_test::Recorder;
using romeo_test::truthAt;
using romeo_test::waitFor;

namespace
{

TEST(SensorsNoiseOff, OutputsEqualTheTruth)
{
  ros::NodeHandle nh("romeo10");
  Recorder<nav_msgs::Odometry> truth(nh, "ground_truth");
  Recorder<sensor_msgs::NavSatFix> fix(nh, "gps/fix");
  Recorder<geometry_msgs::TwistWithCovarianceStamped> vel(nh, "gps/vel");
  Recorder<sensor_msgs::Imu> gyro(nh, "gyro");
  ros::Publisher cmd = nh.advertise<romeo::DriveCommand>("cmd", 10);
  ASSERT_TRUE(waitFor([&] { return !truth.empty() && !gyro.empty() && cmd.getNumSubscribers() > 0; }, 20.0));

  double lat0 = 0, lon0 = 0, alt0 = 0;
  ASSERT_TRUE(nh.getParam("gps_simulator/datum_lat", lat0));
  ASSERT_TRUE(nh.getParam("gps_simulator/datum_lon", lon0));
  ASSERT_TRUE(nh.getParam("gps_simulator/datum_alt", alt0));
  const GeographicLib::LocalCartesian datum(lat0, lon0, alt0);
  const Eigen::Vector3d antenna = romeo::readMount(nh, "base_link", "gps_link").translation();

  // A turn one way, then the other: speed and yaw rate keep changing through the lags.
  const ros::WallTime start = ros::WallTime::now();
  ros::WallTimer pub = nh.createWallTimer(ros::WallDuration(0.05), [&](const ros::WallTimerEvent&) {
    romeo::DriveCommand c;
    c.speed = 2.0;
    c.curvature = (ros::WallTime::now() - start).toSec() < 3.0 ? 0.25 : -0.2;
    cmd.publish(c);
  });
  ASSERT_TRUE(waitFor([&] { return (ros::WallTime::now() - start).toSec() > 7.0; }, 10.0));

  int fixes = 0, moving = 0;
  for (const auto& f : fix.msgs())
  {
    PointTruth t;
    if (!truthAt(truth.msgs(), f->header.stamp.toSec(), antenna, t))
      continue;
    ++fixes;
    moving += t.velocity.norm() > 1.0;
    double lat = 0, lon = 0, alt = 0;
    datum.Reverse(t.position.x(), t.position.y(), t.position.z(), lat, lon, alt);
    EXPECT_EQ(f->status.status, sensor_msgs::NavSatStatus::STATUS_GBAS_FIX);
    EXPECT_NEAR(f->latitude, lat, 1e-9);
    EXPECT_NEAR(f->longitude, lon, 1e-9);
    EXPECT_NEAR(f->altitude, alt, 1e-6);
    // The model's total variance is zero here, and that is what is published.
    EXPECT_EQ(f->position_covariance_type, sensor_msgs::NavSatFix::COVARIANCE_TYPE_DIAGONAL_KNOWN);
    for (double c : f->position_covariance)
      EXPECT_EQ(c, 0.0);
  }
  EXPECT_GE(fixes, 25);
  EXPECT_GE(moving, 15);

  int vels = 0;
  for (const auto& v : vel.msgs())
  {
    PointTruth t;
    if (!truthAt(truth.msgs(), v->header.stamp.toSec(), antenna, t))
      continue;
    ++vels;
    EXPECT_NEAR(v->twist.twist.linear.x, t.velocity.x(), 1e-9);
    EXPECT_NEAR(v->twist.twist.linear.y, t.velocity.y(), 1e-9);
    EXPECT_NEAR(v->twist.twist.linear.z, t.velocity.z(), 1e-9);
  }
  EXPECT_GE(vels, 25);

  int rates = 0, turning = 0;
  for (const auto& g : gyro.msgs())
  {
    PointTruth t;
    if (!truthAt(truth.msgs(), g->header.stamp.toSec(), Eigen::Vector3d::Zero(), t))
      continue;
    ++rates;
    turning += std::fabs(t.yaw_rate) > 0.2;
    EXPECT_NEAR(g->angular_velocity.z, t.yaw_rate, 1e-12);
    EXPECT_EQ(g->angular_velocity_covariance[8], 0.0);
  }
  EXPECT_GE(rates, 250);
  EXPECT_GE(turning, 100);
}

}  // namespace

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_sensors_noise_off");
  return RUN_ALL_TESTS();
}
