#include "romeo/ros/joint_states_publisher.h"

namespace romeo
{

sensor_msgs::JointState jointStatesOf(const ros::Time& stamp, const VehicleConfig& vehicle, double curvature,
                                      const WheelSpin& spin)
{
  sensor_msgs::JointState joints;
  joints.header.stamp = stamp;
  const SteeringAngles steer = ackermannAngles(vehicle, curvature);
  joints.name = { "front_left_steering_joint", "front_right_steering_joint", "front_left_wheel_joint",
                  "front_right_wheel_joint",   "rear_left_wheel_joint",      "rear_right_wheel_joint" };
  joints.position = { steer.left, steer.right, spin.front_left, spin.front_right, spin.rear_left, spin.rear_right };
  return joints;
}

JointStatesPublisher::JointStatesPublisher(ros::NodeHandle nh, const VehicleConfig& vehicle) : vehicle_(vehicle)
{
  pub_ = NumberedPublisher::advertise<sensor_msgs::JointState>(nh, "joint_states", 50);
}

void JointStatesPublisher::publish(const ros::Time& stamp, double curvature, const WheelSpin& spin)
{
  pub_.publish(sensor_msgs::JointState::Ptr(
      new sensor_msgs::JointState(jointStatesOf(stamp, vehicle_, curvature, spin))));
}

}  // namespace romeo
