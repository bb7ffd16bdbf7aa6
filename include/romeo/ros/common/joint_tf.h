// The robot's link frames inside the nodelet manager: fixed joints of the URDF once on /tf_static,
// moving joints (steering, wheels) on /tf from joint_states, all prefixed with the robot's frame prefix.
// It does robot_state_publisher's job for fleets, where a robot_state_publisher process per vehicle
// would cost more than the vehicles (Debian ships it only as a program, not as a library or nodelet).
#ifndef ROMEO_ROS_COMMON_JOINT_TF_H
#define ROMEO_ROS_COMMON_JOINT_TF_H

#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_ros/transform_broadcaster.h>

#include "romeo/ros/common/params.h"

namespace romeo
{

/// One URDF joint as a transform parent -> child.
struct UrdfJoint
{
  std::string name, parent, child;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  bool moving = false;    ///< revolute or continuous (prismatic: moving, translates along axis)
  bool prismatic = false;

  /// parent -> child at joint position q (rad or m).
  Eigen::Isometry3d transform(double q) const;
};

/// Every joint of a URDF; throws std::runtime_error when it does not parse.
std::vector<UrdfJoint> urdfJoints(const std::string& urdf_xml);

/// Publishes the link frames of one robot.
class JointTf
{
public:
  JointTf(ros::NodeHandle nh, const std::string& urdf_xml, const RobotFrames& frames);

private:
  void jointsCb(const sensor_msgs::JointState::ConstPtr& msg);

  RobotFrames frames_;
  std::vector<UrdfJoint> joints_;
  tf2_ros::StaticTransformBroadcaster static_broadcaster_;
  tf2_ros::TransformBroadcaster broadcaster_;
  ros::Subscriber joints_sub_;
};

}  // namespace romeo

#endif  // ROMEO_ROS_COMMON_JOINT_TF_H
