#include "romeo/ros/gps_publisher.h"

#include <cmath>

namespace romeo
{

int navSatStatusOf(GnssFixType type)
{
  using sensor_msgs::NavSatStatus;
  switch (type)
  {
    case GnssFixType::kStandalone:
      return NavSatStatus::STATUS_FIX;
    case GnssFixType::kSbas:
      return NavSatStatus::STATUS_SBAS_FIX;
    case GnssFixType::kDgps:
    case GnssFixType::kRtk:
      // Both are corrected by a ground reference station: ground-based augmentation.
      return NavSatStatus::STATUS_GBAS_FIX;
    case GnssFixType::kNoFix:
      break;
  }
  return NavSatStatus::STATUS_NO_FIX;
}

sensor_msgs::NavSatFix navSatFixOf(const GnssFix& fix, const GpsPublisherConfig& config)
{
  sensor_msgs::NavSatFix m;
  m.header.stamp = ros::Time(fix.stamp);
  m.header.frame_id = config.frame_id;
  m.status.service = sensor_msgs::NavSatStatus::SERVICE_GPS;
  m.status.status = static_cast<std::int8_t>(navSatStatusOf(fix.fix_type));
  if (!fix.valid())
  {
    // Message defaults: position and covariance zero, type UNKNOWN.
    m.position_covariance_type = sensor_msgs::NavSatFix::COVARIANCE_TYPE_UNKNOWN;
    return m;
  }
  m.latitude = fix.lat_deg;
  m.longitude = fix.lon_deg;
  m.altitude = fix.alt_m;
  if (fix.covariance == GnssCovariance::kUnknown)
  {
    m.position_covariance_type = sensor_msgs::NavSatFix::COVARIANCE_TYPE_UNKNOWN;
    return m;
  }
  // Row-major 3x3 in ENU (east, north, up), m², as NavSatFix.msg specifies.
  for (int i = 0; i < 3; ++i)
    m.position_covariance[i * 4] = fix.position_sigma[i] * fix.position_sigma[i];
  m.position_covariance_type = fix.covariance == GnssCovariance::kKnown ?
                                   sensor_msgs::NavSatFix::COVARIANCE_TYPE_DIAGONAL_KNOWN :
                                   sensor_msgs::NavSatFix::COVARIANCE_TYPE_APPROXIMATED;
  return m;
}

geometry_msgs::TwistWithCovarianceStamped velocityOf(const GnssFix& fix, const GpsPublisherConfig& config)
{
  geometry_msgs::TwistWithCovarianceStamped m;
  m.header.stamp = ros::Time(fix.stamp);
  m.header.frame_id = config.frame_id;
  m.twist.twist.linear.x = fix.velocity_enu.x();
  m.twist.twist.linear.y = fix.velocity_enu.y();
  m.twist.twist.linear.z = fix.velocity_enu.z();
  // Row-major 6x6 over (vx, vy, vz, wx, wy, wz).
  auto& c = m.twist.covariance;
  for (int i = 0; i < 3; ++i)
    c[i * 7] = fix.velocity_sigma[i] * fix.velocity_sigma[i];
  for (int i = 3; i < 6; ++i)
    c[i * 7] = kUnmeasuredVariance;
  return m;
}

bool publishable(const GnssFix& fix)
{
  if (!std::isfinite(fix.stamp) || fix.stamp < 0.0 || fix.stamp > ros::TIME_MAX.toSec())
    return false;
  // A no-fix record publishes no position, whatever it holds.
  return !fix.valid() || (std::isfinite(fix.lat_deg) && std::isfinite(fix.lon_deg) && std::isfinite(fix.alt_m) &&
                          fix.position_sigma.allFinite() && fix.velocity_enu.allFinite() &&
                          fix.velocity_sigma.allFinite());
}

GpsPublisher::GpsPublisher(ros::NodeHandle nh, const GpsPublisherConfig& config) : config_(config)
{
  fix_pub_ = NumberedPublisher::advertise<sensor_msgs::NavSatFix>(nh, "gps/fix", 20);
  vel_pub_ = NumberedPublisher::advertise<geometry_msgs::TwistWithCovarianceStamped>(nh, "gps/vel", 20);
}

bool GpsPublisher::publish(const GnssFix& fix)
{
  if (!publishable(fix))
    return false;
  // Shared pointers, never touched after publish(): zero copy to nodelets in the same manager.
  fix_pub_.publish(sensor_msgs::NavSatFix::Ptr(new sensor_msgs::NavSatFix(navSatFixOf(fix, config_))));
  if (fix.valid())
    vel_pub_.publish(geometry_msgs::TwistWithCovarianceStamped::Ptr(
        new geometry_msgs::TwistWithCovarianceStamped(velocityOf(fix, config_))));
  return true;
}

}  // namespace romeo
