// Helpers for the GPS and gyro rostests: the true antenna state at any stamp (interpolated between
// ground_truth messages, as the models do) and finiteness checks over every published field.
#ifndef ROMEO_TEST_ROS_SENSOR_TEST_HELPERS_H
#define ROMEO_TEST_ROS_SENSOR_TEST_HELPERS_H

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Geometry>
#include <geometry_msgs/TwistWithCovarianceStamped.h>
#include <nav_msgs/Odometry.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/NavSatFix.h>

namespace romeo_test
{

/// The true state of a point fixed to the vehicle at one stamp.
struct PointTruth
{
  Eigen::Vector3d position;  ///< m, map ENU
  Eigen::Vector3d velocity;  ///< m/s, map axes
  double yaw_rate = 0.0;     ///< rad/s about base_link z
};

/// The state of the point `offset` (m, base_link) at one ground_truth message.
inline PointTruth pointAt(const nav_msgs::Odometry& m, const Eigen::Vector3d& offset)
{
  const auto& p = m.pose.pose.position;
  const auto& q = m.pose.pose.orientation;
  const Eigen::Matrix3d r = Eigen::Quaterniond(q.w, q.x, q.y, q.z).normalized().toRotationMatrix();
  const Eigen::Vector3d v(m.twist.twist.linear.x, m.twist.twist.linear.y, m.twist.twist.linear.z);
  const Eigen::Vector3d w(m.twist.twist.angular.x, m.twist.twist.angular.y, m.twist.twist.angular.z);
  PointTruth t;
  t.position = Eigen::Vector3d(p.x, p.y, p.z) + r * offset;
  t.velocity = r * (v + w.cross(offset));
  t.yaw_rate = w.z();
  return t;
}

/// Interpolates linearly between the two recorded ground_truth messages around `stamp` (s); false
/// when the stamp is outside the recording. `truth` must be in stamp order.
inline bool truthAt(const std::vector<nav_msgs::Odometry::ConstPtr>& truth, double stamp,
                    const Eigen::Vector3d& offset, PointTruth& out)
{
  const auto after = std::lower_bound(truth.begin(), truth.end(), stamp,
                                      [](const nav_msgs::Odometry::ConstPtr& m, double t) {
                                        return m->header.stamp.toSec() < t - 1e-9;
                                      });
  if (after == truth.end() || after == truth.begin())
    return false;
  const PointTruth a = pointAt(**(after - 1), offset), b = pointAt(**after, offset);
  const double t0 = (*(after - 1))->header.stamp.toSec(), t1 = (*after)->header.stamp.toSec();
  const double w = std::fabs(t1 - stamp) < 1e-9 ? 1.0 : (stamp - t0) / (t1 - t0);
  out.position = a.position + w * (b.position - a.position);
  out.velocity = a.velocity + w * (b.velocity - a.velocity);
  out.yaw_rate = a.yaw_rate + w * (b.yaw_rate - a.yaw_rate);
  return true;
}

template <typename Array>
bool allFinite(const Array& a)
{
  return std::all_of(a.begin(), a.end(), [](double v) { return std::isfinite(v); });
}

inline bool allFinite(const sensor_msgs::NavSatFix& m)
{
  return std::isfinite(m.latitude) && std::isfinite(m.longitude) && std::isfinite(m.altitude) &&
         allFinite(m.position_covariance);
}

inline bool allFinite(const geometry_msgs::TwistWithCovarianceStamped& m)
{
  const auto& l = m.twist.twist.linear;
  const auto& a = m.twist.twist.angular;
  return std::isfinite(l.x) && std::isfinite(l.y) && std::isfinite(l.z) && std::isfinite(a.x) &&
         std::isfinite(a.y) && std::isfinite(a.z) && allFinite(m.twist.covariance);
}

inline bool allFinite(const sensor_msgs::Imu& m)
{
  const auto& o = m.orientation;
  const auto& w = m.angular_velocity;
  const auto& a = m.linear_acceleration;
  return std::isfinite(o.x) && std::isfinite(o.y) && std::isfinite(o.z) && std::isfinite(o.w) &&
         std::isfinite(w.x) && std::isfinite(w.y) && std::isfinite(w.z) && std::isfinite(a.x) &&
         std::isfinite(a.y) && std::isfinite(a.z) && allFinite(m.orientation_covariance) &&
         allFinite(m.angular_velocity_covariance) && allFinite(m.linear_acceleration_covariance);
}

/// Distance (s) of a stamp from the nearest multiple of period, a period that divides one second;
/// computed on the integer nanoseconds, so it is exact at Unix-epoch stamps.
inline double offGrid(const ros::Time& t, double period)
{
  const long p = std::lround(period * 1e9);
  const long r = static_cast<long>(t.nsec) % p;
  return static_cast<double>(std::min(r, p - r)) * 1e-9;
}

}  // namespace romeo_test

#endif  // ROMEO_TEST_ROS_SENSOR_TEST_HELPERS_H
