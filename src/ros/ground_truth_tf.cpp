#include "romeo/ros/ground_truth_tf.h"

#include <geometry_msgs/TransformStamped.h>
#include <tf2/convert.h>

namespace romeo
{
namespace
{
// Both streams come from the same simulator step with identical stamps; a few steps of buffer absorb
// the order in which the manager's threads deliver them.
constexpr std::size_t kMaxPending = 20;

tf2::Transform toTransform(const geometry_msgs::Pose& p)
{
  return tf2::Transform(tf2::Quaternion(p.orientation.x, p.orientation.y, p.orientation.z, p.orientation.w),
                        tf2::Vector3(p.position.x, p.position.y, p.position.z));
}

template <typename Map>
void trim(Map& m)
{
  while (m.size() > kMaxPending)
    m.erase(m.begin());
}
}  // namespace

GroundTruthTf::GroundTruthTf(ros::NodeHandle nh)
{
  truth_sub_ = nh.subscribe("ground_truth", 20, &GroundTruthTf::truthCb, this);
  odom_sub_ = nh.subscribe("odom", 20, &GroundTruthTf::odomCb, this);
}

void GroundTruthTf::truthCb(const nav_msgs::Odometry::ConstPtr& msg)
{
  truth_[msg->header.stamp] = msg;
  trim(truth_);
  match(msg->header.stamp);
}

void GroundTruthTf::odomCb(const nav_msgs::Odometry::ConstPtr& msg)
{
  odom_[msg->header.stamp] = msg;
  trim(odom_);
  match(msg->header.stamp);
}

void GroundTruthTf::match(const ros::Time& stamp)
{
  auto t = truth_.find(stamp);
  auto o = odom_.find(stamp);
  if (t == truth_.end() || o == odom_.end())
    return;
  // map->base (truth) = map->odom * odom->base (estimate)  =>  map->odom = truth * estimate^-1
  const tf2::Transform map_odom = toTransform(t->second->pose.pose) * toTransform(o->second->pose.pose).inverse();
  geometry_msgs::TransformStamped tf;
  tf.header.stamp = stamp;
  tf.header.frame_id = t->second->header.frame_id;
  tf.child_frame_id = o->second->header.frame_id;
  tf.transform.translation.x = map_odom.getOrigin().x();
  tf.transform.translation.y = map_odom.getOrigin().y();
  tf.transform.translation.z = map_odom.getOrigin().z();
  const tf2::Quaternion q = map_odom.getRotation();
  tf.transform.rotation.x = q.x();
  tf.transform.rotation.y = q.y();
  tf.transform.rotation.z = q.z();
  tf.transform.rotation.w = q.w();
  tf_broadcaster_.sendTransform(tf);
  truth_.erase(truth_.begin(), std::next(t));
  odom_.erase(odom_.begin(), std::next(o));
}

}  // namespace romeo
