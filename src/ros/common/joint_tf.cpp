#include "romeo/ros/common/joint_tf.h"

#include <map>
#include <stdexcept>

#include <geometry_msgs/TransformStamped.h>
#include <urdf/model.h>

namespace romeo
{
namespace
{
geometry_msgs::TransformStamped toMsg(const Eigen::Isometry3d& t, const ros::Time& stamp, const std::string& parent,
                                      const std::string& child)
{
  geometry_msgs::TransformStamped m;
  m.header.stamp = stamp;
  m.header.frame_id = parent;
  m.child_frame_id = child;
  m.transform.translation.x = t.translation().x();
  m.transform.translation.y = t.translation().y();
  m.transform.translation.z = t.translation().z();
  const Eigen::Quaterniond q(t.linear());
  m.transform.rotation.x = q.x();
  m.transform.rotation.y = q.y();
  m.transform.rotation.z = q.z();
  m.transform.rotation.w = q.w();
  return m;
}
}  // namespace

Eigen::Isometry3d UrdfJoint::transform(double q) const
{
  if (!moving)
    return origin;
  if (prismatic)
    return origin * Eigen::Translation3d(q * axis);
  return origin * Eigen::AngleAxisd(q, axis);
}

std::vector<UrdfJoint> urdfJoints(const std::string& urdf_xml)
{
  urdf::Model model;
  if (!model.initString(urdf_xml))
    throw std::runtime_error("robot_description does not parse as URDF");
  std::vector<UrdfJoint> out;
  for (const auto& kv : model.joints_)
  {
    const urdf::Joint& j = *kv.second;
    UrdfJoint u;
    u.name = j.name;
    u.parent = j.parent_link_name;
    u.child = j.child_link_name;
    const urdf::Pose& o = j.parent_to_joint_origin_transform;
    u.origin = Eigen::Translation3d(o.position.x, o.position.y, o.position.z) *
               Eigen::Quaterniond(o.rotation.w, o.rotation.x, o.rotation.y, o.rotation.z);
    u.axis = Eigen::Vector3d(j.axis.x, j.axis.y, j.axis.z);
    if (u.axis.norm() > 0.0)
      u.axis.normalize();
    u.moving = j.type == urdf::Joint::REVOLUTE || j.type == urdf::Joint::CONTINUOUS || j.type == urdf::Joint::PRISMATIC;
    u.prismatic = j.type == urdf::Joint::PRISMATIC;
    out.push_back(u);
  }
  return out;
}

JointTf::JointTf(ros::NodeHandle nh, const std::string& urdf_xml, const RobotFrames& frames)
  : frames_(frames), joints_(urdfJoints(urdf_xml))
{
  std::vector<geometry_msgs::TransformStamped> fixed;
  for (const UrdfJoint& j : joints_)
    if (!j.moving)
      fixed.push_back(toMsg(j.origin, ros::Time(0), frames_.frame(j.parent), frames_.frame(j.child)));
  static_broadcaster_.sendTransform(fixed);
  joints_sub_ = nh.subscribe("joint_states", 50, &JointTf::jointsCb, this);
}

void JointTf::jointsCb(const sensor_msgs::JointState::ConstPtr& msg)
{
  std::map<std::string, double> position;
  for (std::size_t i = 0; i < msg->name.size() && i < msg->position.size(); ++i)
    position[msg->name[i]] = msg->position[i];
  std::vector<geometry_msgs::TransformStamped> moving;
  for (const UrdfJoint& j : joints_)
  {
    if (!j.moving)
      continue;
    const auto p = position.find(j.name);
    if (p != position.end() && std::isfinite(p->second))
      moving.push_back(toMsg(j.transform(p->second), msg->header.stamp, frames_.frame(j.parent), frames_.frame(j.child)));
  }
  if (!moving.empty())
    broadcaster_.sendTransform(moving);
}

}  // namespace romeo
