// Over ROS, the default GPS (DGPS profile) and gyro while driving a circle, with one scripted outage 6-8 s
// after the start (gps_gyro_drive.test): no NaN in any field; frames, stamps on the epoch grid, the
// latency; NO_FIX during the outage and fixes around it; the published covariances are the models' total
// variances; errors of plausible size; and the odometry, which takes its heading from the gyro, still
// follows the true heading.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <utility>
#include <vector>

#include <GeographicLib/LocalCartesian.hpp>
#include <gtest/gtest.h>

#include "romeo/DriveCommand.h"
#include "romeo/core/noise/gps_profile.h"
#include "romeo/core/noise/gyro_model.h"
#include "romeo/ros/common/urdf_mount.h"
#include "sensor_test_helpers.h"
#include "test_helpers.h"

using romeo_test::allFinite;
using romeo_test::offGrid;
using romeo_test::PointTruth;
using romeo_test::Recorder;
using romeo_test::truthAt;
using romeo_test::waitFor;
using sensor_msgs::NavSatFix;
using sensor_msgs::NavSatStatus;

namespace
{

constexpr double kSpeed = 2.0, kCurvature = 0.15;

double wrap(double a)
{
  return std::atan2(std::sin(a), std::cos(a));
}

// One drive through the outage, then two sets of checks on what it recorded.
class GpsGyroDrive : public ::testing::Test
{
protected:
  void drive()
  {
    fix_sub_ = nh_.subscribe<NavSatFix>("gps/fix", 100, [this](const NavSatFix::ConstPtr& m) {
      fixes_.emplace_back(ros::Time::now(), m);
    });
    cmd_ = nh_.advertise<romeo::DriveCommand>("cmd", 10);
    ASSERT_TRUE(waitFor([&] { return !truth_.empty() && !fixes_.empty() && cmd_.getNumSubscribers() > 0; }, 20.0));
    first_truth_ = truth_.msgs().front()->header.stamp.toSec();
    pub_ = nh_.createWallTimer(ros::WallDuration(0.05), [this](const ros::WallTimerEvent&) {
      romeo::DriveCommand c;
      c.speed = kSpeed;
      c.curvature = kCurvature;
      cmd_.publish(c);
    });
    // Until the outage has come and gone, and a second more.
    const auto outage_over = [this] {
      bool seen = false;
      int after = 0;
      for (const auto& f : fixes_)
      {
        seen = seen || f.second->status.status == NavSatStatus::STATUS_NO_FIX;
        after += seen && f.second->status.status != NavSatStatus::STATUS_NO_FIX;
      }
      return after >= 5;
    };
    ASSERT_TRUE(waitFor(outage_over, 40.0));
  }

  void checkGps();
  void checkGyroAndOdometry();

  ros::NodeHandle nh_{ "romeo9" };
  Recorder<nav_msgs::Odometry> truth_{ nh_, "ground_truth" };
  Recorder<nav_msgs::Odometry> odom_{ nh_, "odom" };
  Recorder<geometry_msgs::TwistWithCovarianceStamped> vel_{ nh_, "gps/vel" };
  Recorder<sensor_msgs::Imu> gyro_{ nh_, "gyro" };
  std::vector<std::pair<ros::Time, NavSatFix::ConstPtr>> fixes_;  // (received, message)
  ros::Subscriber fix_sub_;
  ros::Publisher cmd_;
  ros::WallTimer pub_;
  double first_truth_ = 0.0;
};

void GpsGyroDrive::checkGps()
{
  const romeo::GpsErrorParams dgps = romeo::gpsProfileParams(romeo::GpsProfile::kDgps);
  double lat0 = 0, lon0 = 0, alt0 = 0;
  ASSERT_TRUE(nh_.getParam("gps_simulator/datum_lat", lat0) && nh_.getParam("gps_simulator/datum_lon", lon0) &&
              nh_.getParam("gps_simulator/datum_alt", alt0));
  const GeographicLib::LocalCartesian datum(lat0, lon0, alt0);
  const Eigen::Vector3d antenna = romeo::readMount(nh_, "base_link", "gps_link").translation();

  std::vector<double> latencies;
  std::vector<std::size_t> no_fix;
  std::vector<double> valid_stamps;
  for (std::size_t i = 0; i < fixes_.size(); ++i)
  {
    const NavSatFix& f = *fixes_[i].second;
    const double stamp = f.header.stamp.toSec();
    ASSERT_TRUE(allFinite(f)) << "fix " << i;
    EXPECT_EQ(f.header.frame_id, "romeo9/gps_link");
    EXPECT_EQ(f.status.service, NavSatStatus::SERVICE_GPS);
    EXPECT_LT(offGrid(f.header.stamp, 0.2), 1e-6) << "fix stamp " << stamp << " is not an epoch of 5 Hz";
    if (i > 0)
      EXPECT_NEAR(stamp - fixes_[i - 1].second->header.stamp.toSec(), 0.2, 1e-6) << "fix " << i;
    latencies.push_back((fixes_[i].first - f.header.stamp).toSec());
    if (f.status.status == NavSatStatus::STATUS_NO_FIX)
    {
      no_fix.push_back(i);
      EXPECT_EQ(f.position_covariance_type, NavSatFix::COVARIANCE_TYPE_UNKNOWN);
      EXPECT_EQ(f.latitude, 0.0);
      EXPECT_EQ(f.longitude, 0.0);
      EXPECT_EQ(f.altitude, 0.0);
      continue;
    }
    valid_stamps.push_back(stamp);
    EXPECT_EQ(f.status.status, NavSatStatus::STATUS_GBAS_FIX);  // DGPS
    EXPECT_EQ(f.position_covariance_type, NavSatFix::COVARIANCE_TYPE_DIAGONAL_KNOWN);
    EXPECT_NEAR(f.position_covariance[0], std::pow(dgps.totalSigmaH(), 2), 1e-12);
    EXPECT_NEAR(f.position_covariance[4], std::pow(dgps.totalSigmaH(), 2), 1e-12);
    EXPECT_NEAR(f.position_covariance[8], std::pow(dgps.totalSigmaV(), 2), 1e-12);
    EXPECT_EQ(f.position_covariance[1], 0.0);
    PointTruth t;
    if (truthAt(truth_.msgs(), stamp, antenna, t))
    {
      Eigen::Vector3d enu;
      datum.Forward(f.latitude, f.longitude, f.altitude, enu.x(), enu.y(), enu.z());
      const Eigen::Vector3d e = enu - t.position;
      EXPECT_LT(std::hypot(e.x(), e.y()), 5.0 * dgps.totalSigmaH()) << "fix " << i;
      EXPECT_LT(std::fabs(e.z()), 5.0 * dgps.totalSigmaV()) << "fix " << i;
    }
  }

  // Released latency_s (0.1 s) after the time of validity, never before.
  ASSERT_FALSE(latencies.empty());
  EXPECT_GE(*std::min_element(latencies.begin(), latencies.end()), 0.1 - 1e-6);
  std::nth_element(latencies.begin(), latencies.begin() + latencies.size() / 2, latencies.end());
  EXPECT_LT(latencies[latencies.size() / 2], 0.2);

  // One block of NO_FIX, 2 s long at 5 Hz, about 6 s after the start, with fixes before and after.
  ASSERT_FALSE(no_fix.empty());
  EXPECT_EQ(no_fix.back() - no_fix.front() + 1, no_fix.size()) << "NO_FIX is not one contiguous block";
  EXPECT_GE(no_fix.size(), 9u);
  EXPECT_LE(no_fix.size(), 11u);
  ASSERT_GT(no_fix.front(), 0u);
  ASSERT_LT(no_fix.back() + 1, fixes_.size());
  const double outage_start = fixes_[no_fix.front()].second->header.stamp.toSec();
  EXPECT_NEAR(outage_start - first_truth_, 6.0, 2.0);
  std::cout << "[gps] " << fixes_.size() << " fixes, NO_FIX x" << no_fix.size() << " from " << outage_start - first_truth_
            << " s after the first ground_truth seen; median latency " << latencies[latencies.size() / 2] << " s\n";

  // gps/vel: one per valid fix, with the same stamps and the same frame; none during the outage.
  std::vector<double> vel_stamps;
  for (const auto& v : vel_.msgs())
  {
    ASSERT_TRUE(allFinite(*v));
    EXPECT_EQ(v->header.frame_id, "romeo9/gps_link");
    vel_stamps.push_back(v->header.stamp.toSec());
    EXPECT_NEAR(v->twist.covariance[0], 0.05 * 0.05, 1e-12);
    EXPECT_NEAR(v->twist.covariance[14], 0.10 * 0.10, 1e-12);
    PointTruth t;
    if (truthAt(truth_.msgs(), vel_stamps.back(), antenna, t))
      EXPECT_LT(std::hypot(v->twist.twist.linear.x - t.velocity.x(), v->twist.twist.linear.y - t.velocity.y()), 0.5);
  }
  for (double s : vel_stamps)
    EXPECT_TRUE(std::any_of(valid_stamps.begin(), valid_stamps.end(), [&](double v) { return std::fabs(v - s) < 1e-9; }))
        << "gps/vel at " << s << " has no valid fix";
  EXPECT_GE(vel_stamps.size() + 3, valid_stamps.size());
}

void GpsGyroDrive::checkGyroAndOdometry()
{
  const double variance = romeo::GyroModel(romeo::GyroConfig()).variance();
  const std::vector<sensor_msgs::Imu::ConstPtr>& g = gyro_.msgs();
  ASSERT_GE(g.size(), 300u);
  int compared = 0;
  for (std::size_t i = 0; i < g.size(); ++i)
  {
    ASSERT_TRUE(allFinite(*g[i])) << "gyro " << i;
    EXPECT_EQ(g[i]->header.frame_id, "romeo9/gyro_link");
    EXPECT_LT(offGrid(g[i]->header.stamp, 0.02), 1e-6);
    if (i > 0)
      EXPECT_NEAR((g[i]->header.stamp - g[i - 1]->header.stamp).toSec(), 0.02, 1e-6) << "gyro " << i;
    EXPECT_NEAR(g[i]->angular_velocity_covariance[8], variance, 1e-6 * variance);
    EXPECT_EQ(g[i]->orientation_covariance[0], -1.0);
    EXPECT_EQ(g[i]->linear_acceleration_covariance[0], -1.0);
    PointTruth t;
    if (truthAt(truth_.msgs(), g[i]->header.stamp.toSec(), Eigen::Vector3d::Zero(), t))
    {
      // ARW ~1.4e-4 rad/s per sample at 50 Hz; biases and scale factor add a few 1e-4.
      EXPECT_NEAR(g[i]->angular_velocity.z, t.yaw_rate, 2e-3);
      ++compared;
    }
  }
  EXPECT_GE(compared, 300);

  // The odometry's heading (from the gyro by default) follows the true heading: compare the change in
  // yaw since the first odom message, at equal stamps. The turning rate is ~0.3 rad/s, so a heading
  // taken from a wrong or missing gyro would be far off.
  const auto& odom = odom_.msgs();
  const auto& truth = truth_.msgs();
  ASSERT_GE(odom.size(), 100u);
  const nav_msgs::Odometry* odom0 = nullptr;
  const nav_msgs::Odometry* truth0 = nullptr;
  int matched = 0, steady = 0;
  double turned = 0.0, rate_sq = 0.0;
  std::size_t j = 0;
  for (const auto& o : odom)
  {
    while (j < truth.size() && truth[j]->header.stamp < o->header.stamp)
      ++j;
    if (j == truth.size())
      break;
    if (truth[j]->header.stamp != o->header.stamp)
      continue;
    if (!odom0)
    {
      odom0 = o.get();
      truth0 = truth[j].get();
      continue;
    }
    const double d_odom = wrap(romeo_test::yawOf(*o) - romeo_test::yawOf(*odom0));
    const double d_truth = wrap(romeo_test::yawOf(*truth[j]) - romeo_test::yawOf(*truth0));
    EXPECT_NEAR(wrap(d_odom - d_truth), 0.0, 0.02);
    turned = std::max(turned, std::fabs(d_truth));
    ++matched;
    if (std::fabs(truth[j]->twist.twist.angular.z - kSpeed * kCurvature) < 1e-3)
    {
      rate_sq += std::pow(o->twist.twist.angular.z - truth[j]->twist.twist.angular.z, 2);
      ++steady;
    }
  }
  EXPECT_GE(matched, 100);
  EXPECT_GT(turned, 1.0);
  ASSERT_GE(steady, 50);
  const double rate_rms = std::sqrt(rate_sq / steady);
  std::cout << "[odometry] yaw rate error RMS in the steady turn: " << rate_rms << " rad/s over " << steady
            << " samples\n";
  // The odometry really uses the gyro (use_gyro defaults to true): its yaw rate is the gyro's, 2-4e-4 rad/s
  // RMS from the truth (bias, scale factor, ARW); from the DCX curvature and speed it is ~1.8e-3 rad/s.
  EXPECT_LT(rate_rms, 7e-4);
}

TEST_F(GpsGyroDrive, ThroughAnOutage)
{
  ASSERT_NO_FATAL_FAILURE(drive());
  {
    SCOPED_TRACE("gps");
    checkGps();
  }
  {
    SCOPED_TRACE("gyro and odometry");
    checkGyroAndOdometry();
  }
}

}  // namespace

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_gps_gyro_drive");
  return RUN_ALL_TESTS();
}
