// The vehicle's joint states for robot_state_publisher: both front steering angles (Ackermann) and
// the spin of the four wheels, from the true state in simulation (MotionSimulator) and from the
// DCX controller's measurements on the vehicle (DcxDriver). Topic, relative to the namespace:
//   joint_states  sensor_msgs/JointState, the joint names of urdf/romeo.urdf, positions in rad.
#ifndef ROMEO_ROS_COMMON_JOINT_STATES_PUBLISHER_H
#define ROMEO_ROS_COMMON_JOINT_STATES_PUBLISHER_H

#include <ros/ros.h>
#include <sensor_msgs/JointState.h>

#include "romeo/core/vehicle/wheel_geometry.h"
#include "romeo/core/vehicle/vehicle_config.h"
#include "romeo/ros/common/numbered_publisher.h"

namespace romeo
{

/// The message for a curvature (1/m) and the wheels' accumulated spin.
sensor_msgs::JointState jointStatesOf(const ros::Time& stamp, const VehicleConfig& vehicle, double curvature,
                                      const WheelSpin& spin);

/// Advertises `joint_states` on nh and publishes on it.
class JointStatesPublisher
{
public:
  JointStatesPublisher(ros::NodeHandle nh, const VehicleConfig& vehicle);

  void publish(const ros::Time& stamp, double curvature, const WheelSpin& spin);
  /// Every topic has a subscriber (a replay waiting for its listeners: wait_for_subscribers).
  bool subscribed() const { return pub_.getNumSubscribers() > 0; }

private:
  VehicleConfig vehicle_;
  NumberedPublisher pub_;
};

}  // namespace romeo

#endif  // ROMEO_ROS_COMMON_JOINT_STATES_PUBLISHER_H
