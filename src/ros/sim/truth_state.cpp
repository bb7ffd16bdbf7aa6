#include "romeo/ros/sim/truth_state.h"

namespace romeo
{

Eigen::Vector3d TruthState::pointVelocityWorld(const Eigen::Vector3d& offset) const
{
  // Rigid body: v_point = v_base + w x r, both in base_link axes, then rotated into the world.
  return world_from_base.linear() * (linear_velocity_base + angular_velocity_base.cross(offset));
}

TruthState truthFromOdometry(const nav_msgs::Odometry& msg)
{
  TruthState s;
  s.stamp = msg.header.stamp.toSec();
  s.time = msg.header.stamp;
  s.frame_id = msg.header.frame_id;
  const auto& p = msg.pose.pose.position;
  const auto& q = msg.pose.pose.orientation;
  s.world_from_base = Eigen::Isometry3d::Identity();
  s.world_from_base.translate(Eigen::Vector3d(p.x, p.y, p.z));
  s.world_from_base.rotate(Eigen::Quaterniond(q.w, q.x, q.y, q.z).normalized());
  const auto& v = msg.twist.twist.linear;
  const auto& w = msg.twist.twist.angular;
  s.linear_velocity_base = Eigen::Vector3d(v.x, v.y, v.z);
  s.angular_velocity_base = Eigen::Vector3d(w.x, w.y, w.z);
  return s;
}

}  // namespace romeo
