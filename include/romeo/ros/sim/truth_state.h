// The simulated truth as the sensor simulators use it: ground_truth (nav_msgs/Odometry, world frame
// `map`, ENU) turned into Eigen, plus the pose of a mounted sensor.
#ifndef ROMEO_ROS_SIM_TRUTH_STATE_H
#define ROMEO_ROS_SIM_TRUTH_STATE_H

#include <string>

#include <Eigen/Geometry>
#include <nav_msgs/Odometry.h>
#include <ros/time.h>

namespace romeo
{

/// The true state of base_link at one stamp.
struct TruthState
{
  double stamp = 0.0;                                       ///< s (ROS time of the step)
  ros::Time time;                                           ///< the same, exact: stamp outputs with it
  std::string frame_id;  ///< the world frame of the message; empty when taken from the FleetRegistry
  Eigen::Isometry3d world_from_base = Eigen::Isometry3d::Identity();  ///< pose in `map` (m)
  Eigen::Vector3d linear_velocity_base = Eigen::Vector3d::Zero();     ///< m/s in base_link axes
  Eigen::Vector3d angular_velocity_base = Eigen::Vector3d::Zero();    ///< rad/s in base_link axes

  /// Velocity (m/s, map axes) of a point fixed to the vehicle at `offset` (m, base_link axes).
  Eigen::Vector3d pointVelocityWorld(const Eigen::Vector3d& offset) const;
};

/// Converts a ground_truth message.
TruthState truthFromOdometry(const nav_msgs::Odometry& msg);

}  // namespace romeo

#endif  // ROMEO_ROS_SIM_TRUTH_STATE_H
