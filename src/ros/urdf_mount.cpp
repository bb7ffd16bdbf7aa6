#include "romeo/ros/urdf_mount.h"

#include <stdexcept>

#include <urdf/model.h>

namespace romeo
{

Eigen::Isometry3d mountFromUrdf(const std::string& urdf_xml, const std::string& base, const std::string& link)
{
  urdf::Model model;
  if (!model.initString(urdf_xml))
    throw std::runtime_error("robot_description does not parse as URDF");
  urdf::LinkConstSharedPtr l = model.getLink(link);
  if (!l)
    throw std::runtime_error("robot_description has no link '" + link + "'");
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  while (l->name != base)
  {
    const urdf::JointConstSharedPtr j = l->parent_joint;
    if (!j)
      throw std::runtime_error("link '" + link + "' does not hang below '" + base + "' in robot_description");
    const urdf::Pose& o = j->parent_to_joint_origin_transform;
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.translate(Eigen::Vector3d(o.position.x, o.position.y, o.position.z));
    t.rotate(Eigen::Quaterniond(o.rotation.w, o.rotation.x, o.rotation.y, o.rotation.z));
    pose = t * pose;
    l = model.getLink(j->parent_link_name);
  }
  return pose;
}

Eigen::Isometry3d readMount(const ros::NodeHandle& nh, const std::string& base, const std::string& link)
{
  std::string key, xml;
  if (!nh.searchParam("robot_description", key) || !nh.getParam(key, xml))
    throw std::runtime_error("no robot_description parameter above " + nh.getNamespace() + " (for link '" +
                             link + "')");
  return mountFromUrdf(xml, base, link);
}

}  // namespace romeo
