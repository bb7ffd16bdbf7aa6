#include "romeo/ros/sim/sensor_consumer.h"

#include <cmath>

namespace romeo
{
namespace
{
// Channels of the tally: scan, then the sonars, then these.
enum : std::size_t
{
  kScan = 0,
  kFix = 1,
  kGyro = 2,
  kOdom = 3,
  kDcx = 4,
  kSonar0 = 5
};

double finite(double v)
{
  return std::isfinite(v) ? v : 0.0;
}

template <typename Array>
double sum(const Array& a)
{
  double s = 0.0;
  for (const auto& v : a)
    s += finite(v);
  return s;
}
}  // namespace

ConsumedSecond consumedSecondOf(const CountedSecond& s, std::size_t vehicles, double wall_time)
{
  ConsumedSecond m;
  m.second = static_cast<std::uint32_t>(s.first);
  m.vehicles = static_cast<std::uint32_t>(vehicles);
  m.wall_time = wall_time;
  m.scans = s.second.scans;
  m.scan_ranges = s.second.scan_ranges;
  m.sonar_ranges = s.second.sonar_ranges;
  m.fixes = s.second.fixes;
  m.gyros = s.second.gyros;
  m.odoms = s.second.odoms;
  m.dcxs = s.second.dcxs;
  m.checksum = s.second.checksum;
  return m;
}

CountedSecond countedSecondOf(const ConsumedSecond& m)
{
  ConsumedCounts c;
  c.scans = m.scans;
  c.scan_ranges = m.scan_ranges;
  c.sonar_ranges = m.sonar_ranges;
  c.fixes = m.fixes;
  c.gyros = m.gyros;
  c.odoms = m.odoms;
  c.dcxs = m.dcxs;
  c.checksum = m.checksum;
  return CountedSecond(m.second, c);
}

SensorConsumer::SensorConsumer(ros::NodeHandle nh, int sonars, int queue_size, Callback callback)
  : callback_(std::move(callback)), tally_(kSonar0 + static_cast<std::size_t>(std::max(0, sonars)))
{
  const ros::TransportHints hints = ros::TransportHints().tcpNoDelay();
  subs_.push_back(nh.subscribe("scan", queue_size, &SensorConsumer::scanCb, this, hints));
  subs_.push_back(nh.subscribe("gps/fix", queue_size, &SensorConsumer::fixCb, this, hints));
  subs_.push_back(nh.subscribe("gyro", queue_size, &SensorConsumer::gyroCb, this, hints));
  subs_.push_back(nh.subscribe("odom", queue_size, &SensorConsumer::odomCb, this, hints));
  subs_.push_back(nh.subscribe("dcx", queue_size, &SensorConsumer::dcxCb, this, hints));
  for (int i = 0; i < sonars; ++i)
  {
    const boost::function<void(const sensor_msgs::Range::ConstPtr&)> cb =
        [this, i](const sensor_msgs::Range::ConstPtr& m) { sonarCb(static_cast<std::size_t>(i), m); };
    subs_.push_back(nh.subscribe<sensor_msgs::Range>("sonar/" + std::to_string(i), queue_size, cb,
                                                     ros::VoidConstPtr(), hints));
  }
}

bool SensorConsumer::connected() const
{
  for (const ros::Subscriber& s : subs_)
    if (s.getNumPublishers() == 0)
      return false;
  return true;
}

void SensorConsumer::count(std::size_t channel, const ros::Time& stamp, const ConsumedCounts& delta)
{
  std::lock_guard<std::mutex> lock(mutex_);
  // Seconds before every stream was connected may be partial: count from the second after next.
  if (!tally_.begun() && connected())
    tally_.begin(static_cast<std::int64_t>(stamp.sec) + 2);
  completed_.clear();
  tally_.add(channel, stamp.sec, delta, completed_);
  for (const CountedSecond& s : completed_)
    callback_(s);
}

void SensorConsumer::scanCb(const sensor_msgs::LaserScan::ConstPtr& m)
{
  ConsumedCounts d;
  d.scans = 1;
  d.scan_ranges = m->ranges.size();
  d.checksum = sum(m->ranges) + sum(m->intensities) + m->angle_min + m->angle_max + m->angle_increment +
               m->time_increment + m->scan_time + m->range_min + m->range_max;
  count(kScan, m->header.stamp, d);
}

void SensorConsumer::sonarCb(std::size_t i, const sensor_msgs::Range::ConstPtr& m)
{
  ConsumedCounts d;
  d.sonar_ranges = 1;
  d.checksum = finite(m->range) + m->field_of_view + m->min_range + m->max_range + m->radiation_type;
  count(kSonar0 + i, m->header.stamp, d);
}

void SensorConsumer::fixCb(const sensor_msgs::NavSatFix::ConstPtr& m)
{
  ConsumedCounts d;
  d.fixes = 1;
  d.checksum = finite(m->latitude) + finite(m->longitude) + finite(m->altitude) + sum(m->position_covariance) +
               m->status.status + m->status.service + m->position_covariance_type;
  count(kFix, m->header.stamp, d);
}

void SensorConsumer::gyroCb(const sensor_msgs::Imu::ConstPtr& m)
{
  ConsumedCounts d;
  d.gyros = 1;
  d.checksum = m->orientation.x + m->orientation.y + m->orientation.z + m->orientation.w + m->angular_velocity.x +
               m->angular_velocity.y + m->angular_velocity.z + m->linear_acceleration.x + m->linear_acceleration.y +
               m->linear_acceleration.z + sum(m->orientation_covariance) + sum(m->angular_velocity_covariance) +
               sum(m->linear_acceleration_covariance);
  count(kGyro, m->header.stamp, d);
}

void SensorConsumer::odomCb(const nav_msgs::Odometry::ConstPtr& m)
{
  ConsumedCounts d;
  d.odoms = 1;
  const auto& p = m->pose.pose;
  const auto& t = m->twist.twist;
  d.checksum = p.position.x + p.position.y + p.position.z + p.orientation.x + p.orientation.y + p.orientation.z +
               p.orientation.w + t.linear.x + t.linear.y + t.linear.z + t.angular.x + t.angular.y + t.angular.z +
               sum(m->pose.covariance) + sum(m->twist.covariance);
  count(kOdom, m->header.stamp, d);
}

void SensorConsumer::dcxCb(const DcxState::ConstPtr& m)
{
  ConsumedCounts d;
  d.dcxs = 1;
  d.checksum = m->speed + m->curvature + m->steering_angle + static_cast<double>(m->traction_ticks) +
               m->steering_ticks;
  count(kDcx, m->header.stamp, d);
}

}  // namespace romeo
