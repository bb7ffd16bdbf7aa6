// Sensor mounts from the robot description: the fixed pose of a URDF link in base_link, so simulated
// sensors sit exactly where robot_state_publisher puts their frames.
#ifndef ROMEO_ROS_COMMON_URDF_MOUNT_H
#define ROMEO_ROS_COMMON_URDF_MOUNT_H

#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <ros/node_handle.h>

namespace romeo
{

/// Pose of `link` in `base` (metres, URDF link names without prefix), composing the joint origins
/// between them with every joint at zero. Throws std::runtime_error naming the link when the XML does
/// not parse, the link does not exist, or it does not hang below `base`.
Eigen::Isometry3d mountFromUrdf(const std::string& urdf_xml, const std::string& base, const std::string& link);

/// mountFromUrdf() of each link, in order, parsing the XML once.
std::vector<Eigen::Isometry3d> mountsFromUrdf(const std::string& urdf_xml, const std::string& base,
                                              const std::vector<std::string>& links);

/// As mountFromUrdf() on the `robot_description` parameter found by searching upwards from nh.
Eigen::Isometry3d readMount(const ros::NodeHandle& nh, const std::string& base, const std::string& link);

/// As mountsFromUrdf() on that parameter, fetched once: a sonar ring's mounts cost one parameter lookup
/// and one parse rather than one per sonar (the components are rebuilt at each reset).
std::vector<Eigen::Isometry3d> readMounts(const ros::NodeHandle& nh, const std::string& base,
                                          const std::vector<std::string>& links);

/// An axis-aligned box in base_link (m).
struct BodyBox
{
  Eigen::Vector3d min = Eigen::Vector3d::Zero();
  Eigen::Vector3d max = Eigen::Vector3d::Zero();
};

/// The box around the robot's <collision> boxes and cylinders, joints at zero: the one body of a vehicle,
/// which its collision check sweeps (padded) and other vehicles' sensors hit. Throws std::runtime_error
/// naming robot_description when the XML has no such shapes.
BodyBox bodyBoxFromUrdf(const std::string& urdf_xml, const std::string& base);

/// As bodyBoxFromUrdf() on the `robot_description` parameter found by searching upwards from nh.
BodyBox readBodyBox(const ros::NodeHandle& nh, const std::string& base);

}  // namespace romeo

#endif  // ROMEO_ROS_COMMON_URDF_MOUNT_H
