#include "romeo/ros/common/urdf_mount.h"

#include <stdexcept>

#include <urdf/model.h>

namespace romeo
{

namespace
{
Eigen::Isometry3d toIsometry(const urdf::Pose& o)
{
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(Eigen::Vector3d(o.position.x, o.position.y, o.position.z));
  t.rotate(Eigen::Quaterniond(o.rotation.w, o.rotation.x, o.rotation.y, o.rotation.z));
  return t;
}

urdf::Model parse(const std::string& urdf_xml)
{
  urdf::Model model;
  if (!model.initString(urdf_xml))
    throw std::runtime_error("robot_description does not parse as URDF");
  return model;
}

Eigen::Isometry3d linkPose(const urdf::Model& model, const std::string& base, const std::string& link)
{
  urdf::LinkConstSharedPtr l = model.getLink(link);
  if (!l)
    throw std::runtime_error("robot_description has no link '" + link + "'");
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  while (l->name != base)
  {
    const urdf::JointConstSharedPtr j = l->parent_joint;
    if (!j)
      throw std::runtime_error("link '" + link + "' does not hang below '" + base + "' in robot_description");
    pose = toIsometry(j->parent_to_joint_origin_transform) * pose;
    l = model.getLink(j->parent_link_name);
  }
  return pose;
}

// Half extents of a shape in its own frame, or false for shapes without a known size (meshes).
bool halfExtents(const urdf::GeometrySharedPtr& g, Eigen::Vector3d& half)
{
  if (!g)
    return false;
  if (g->type == urdf::Geometry::BOX)
  {
    const urdf::Vector3& d = static_cast<const urdf::Box&>(*g).dim;
    half = 0.5 * Eigen::Vector3d(d.x, d.y, d.z);
    return true;
  }
  if (g->type == urdf::Geometry::CYLINDER)
  {
    const urdf::Cylinder& c = static_cast<const urdf::Cylinder&>(*g);
    half = Eigen::Vector3d(c.radius, c.radius, 0.5 * c.length);
    return true;
  }
  return false;
}
}  // namespace

Eigen::Isometry3d mountFromUrdf(const std::string& urdf_xml, const std::string& base, const std::string& link)
{
  return linkPose(parse(urdf_xml), base, link);
}

std::vector<Eigen::Isometry3d> mountsFromUrdf(const std::string& urdf_xml, const std::string& base,
                                              const std::vector<std::string>& links)
{
  const urdf::Model model = parse(urdf_xml);
  std::vector<Eigen::Isometry3d> mounts;
  for (const std::string& link : links)
    mounts.push_back(linkPose(model, base, link));
  return mounts;
}

BodyBox bodyBoxFromUrdf(const std::string& urdf_xml, const std::string& base)
{
  const urdf::Model model = parse(urdf_xml);
  BodyBox box;
  bool any = false;
  auto grow = [&](const Eigen::Isometry3d& shape_pose, const Eigen::Vector3d& half) {
    for (int corner = 0; corner < 8; ++corner)
    {
      const Eigen::Vector3d local((corner & 1) ? half.x() : -half.x(), (corner & 2) ? half.y() : -half.y(),
                                  (corner & 4) ? half.z() : -half.z());
      const Eigen::Vector3d p = shape_pose * local;
      box.min = any ? box.min.cwiseMin(p) : p;
      box.max = any ? box.max.cwiseMax(p) : p;
      any = true;
    }
  };
  for (const auto& kv : model.links_)
  {
    Eigen::Vector3d half;
    for (const auto& c : kv.second->collision_array)
      if (c && halfExtents(c->geometry, half))
        grow(linkPose(model, base, kv.first) * toIsometry(c->origin), half);
  }
  if (!any)
    throw std::runtime_error("robot_description has no <collision> box or cylinder: the vehicle's collision shape "
                             "(and the body other vehicles' sensors see) is made of them");
  return box;
}

BodyBox readBodyBox(const ros::NodeHandle& nh, const std::string& base)
{
  std::string key, xml;
  if (!nh.searchParam("robot_description", key) || !nh.getParam(key, xml))
    throw std::runtime_error("no robot_description parameter above " + nh.getNamespace());
  return bodyBoxFromUrdf(xml, base);
}

Eigen::Isometry3d readMount(const ros::NodeHandle& nh, const std::string& base, const std::string& link)
{
  return readMounts(nh, base, {link}).front();
}

std::vector<Eigen::Isometry3d> readMounts(const ros::NodeHandle& nh, const std::string& base,
                                          const std::vector<std::string>& links)
{
  std::string key, xml;
  if (!nh.searchParam("robot_description", key) || !nh.getParam(key, xml))
    throw std::runtime_error("no robot_description parameter above " + nh.getNamespace() + " (for link '" +
                             (links.empty() ? std::string() : links.front()) + "')");
  return mountsFromUrdf(xml, base, links);
}

}  // namespace romeo
