// The one ROS-side component that publishes the yaw gyro, in simulation (GyroSimulator feeds it the core
// model's samples) and on the vehicle (the DSP-3000 driver feeds it decoded lines), so both publish
// identical topics. Topic, relative to the robot's namespace:
//   gyro  sensor_msgs/Imu: angular_velocity.z (rad/s, + counter-clockwise about the sensor's z, up);
//         orientation and linear_acceleration not provided (covariance[0] = −1, Imu.msg).
#ifndef ROMEO_ROS_COMMON_GYRO_PUBLISHER_H
#define ROMEO_ROS_COMMON_GYRO_PUBLISHER_H

#include <string>

#include <ros/ros.h>
#include <sensor_msgs/Imu.h>

#include "romeo/core/noise/gyro_model.h"
#include "romeo/ros/common/numbered_publisher.h"

namespace romeo
{

/// How the gyro topic is labelled.
struct GyroPublisherConfig
{
  std::string frame_id;  ///< the gyro's frame, e.g. romeo1/gyro_link
};

/// Variance, (rad/s)², of the angular rates a single-axis gyro does not measure (x and y).
constexpr double kUnmeasuredRateVariance = 1e6;

/// The Imu message of one sample, stamped with the sample epoch: angular_velocity = (0, 0, rate_z),
/// angular_velocity_covariance = diag(kUnmeasuredRateVariance, kUnmeasuredRateVariance, variance);
/// orientation the identity quaternion (so a consumer that normalises it gets no NaN) with
/// orientation_covariance[0] = −1; linear_acceleration zero with linear_acceleration_covariance[0] = −1.
sensor_msgs::Imu imuOf(const GyroSample& sample, const GyroPublisherConfig& config);

/// True when the stamp is a valid ros::Time (finite, 0 ... TIME_MAX s) and rate and variance are finite.
bool publishable(const GyroSample& sample);

/// Advertises `gyro` on nh and publishes samples on it.
class GyroPublisher
{
public:
  GyroPublisher(ros::NodeHandle nh, const GyroPublisherConfig& config);

  /// Publishes one sample; returns false, publishing nothing, unless publishable(sample).
  bool publish(const GyroSample& sample);
  /// Every topic has a subscriber (a replay waiting for its listeners: wait_for_subscribers).
  bool subscribed() const { return pub_.getNumSubscribers() > 0; }

private:
  GyroPublisherConfig config_;
  NumberedPublisher pub_;
};

}  // namespace romeo

#endif  // ROMEO_ROS_COMMON_GYRO_PUBLISHER_H
