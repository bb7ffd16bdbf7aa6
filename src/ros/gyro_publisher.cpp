#include "romeo/ros/gyro_publisher.h"

#include <cmath>

namespace romeo
{

sensor_msgs::Imu imuOf(const GyroSample& sample, const GyroPublisherConfig& config)
{
  sensor_msgs::Imu m;
  m.header.stamp = ros::Time(sample.stamp);
  m.header.frame_id = config.frame_id;
  m.orientation.w = 1.0;
  m.orientation_covariance[0] = -1.0;
  m.angular_velocity.z = sample.rate_z;
  // Row-major 3x3 about the sensor's x, y, z.
  m.angular_velocity_covariance[0] = kUnmeasuredRateVariance;
  m.angular_velocity_covariance[4] = kUnmeasuredRateVariance;
  m.angular_velocity_covariance[8] = sample.variance;
  m.linear_acceleration_covariance[0] = -1.0;
  return m;
}

bool publishable(const GyroSample& sample)
{
  return std::isfinite(sample.stamp) && sample.stamp >= 0.0 && sample.stamp <= ros::TIME_MAX.toSec() &&
         std::isfinite(sample.rate_z) && std::isfinite(sample.variance);
}

GyroPublisher::GyroPublisher(ros::NodeHandle nh, const GyroPublisherConfig& config) : config_(config)
{
  pub_ = NumberedPublisher::advertise<sensor_msgs::Imu>(nh, "gyro", 100);
}

bool GyroPublisher::publish(const GyroSample& sample)
{
  if (!publishable(sample))
    return false;
  // A shared pointer, never touched after publish(): zero copy to the odometry in the same manager.
  pub_.publish(sensor_msgs::Imu::Ptr(new sensor_msgs::Imu(imuOf(sample, config_))));
  return true;
}

}  // namespace romeo
