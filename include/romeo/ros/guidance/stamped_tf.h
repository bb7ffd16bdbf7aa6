// tf for a lockstep participant: a lookup at a stamp whose answer does not depend on when /tf arrived.
// tf2_ros::Buffer's lookup at a stamp t that is its latest entry returns that entry; once a later entry has
// arrived it interpolates between the two with ratio 0, and the slerp rounds the rotation (1 ulp), so the
// same stamp gives different bits depending on arrival. Here the /tf messages wait aside, and a lookup at t
// moves only those stamped at or before t into a tf2::BufferCore: every lookup at t sees exactly the
// transforms up to t. It waits (wall time, bounded) until the chain has a transform at t (as the
// simulation's ground_truth_tf gives one per odom stamp; a localiser must do the same for a lookup at the
// odom stamp). /tf_static goes straight in.
#ifndef ROMEO_ROS_GUIDANCE_STAMPED_TF_H
#define ROMEO_ROS_GUIDANCE_STAMPED_TF_H

#include <condition_variable>
#include <map>
#include <mutex>
#include <string>

#include <geometry_msgs/TransformStamped.h>
#include <ros/ros.h>
#include <tf2/buffer_core.h>
#include <tf2_msgs/TFMessage.h>

namespace romeo
{

class StampedTf
{
public:
  /// Subscribes to /tf and /tf_static through nh (its callback queue must be spun by another thread
  /// than the one calling lookup()).
  explicit StampedTf(ros::NodeHandle nh);

  /// target <- source at stamp from the transforms stamped <= stamp; waits up to timeout_s (wall) for them.
  /// false with why on timeout.
  bool lookup(const std::string& target, const std::string& source, const ros::Time& stamp, double timeout_s,
              geometry_msgs::TransformStamped& out, std::string& why);

  /// Forgets every transform: a reset of the simulation, whose time starts again at t0. From then on a
  /// transform stamped more than kAhead after the last lookup (t0 at first) is a late one of the old run, not
  /// yet due in this one, and is dropped: in the lockstep the simulation is never more than the lag ahead.
  void clear(const ros::Time& t0);
  static constexpr double kAhead = 1.0;  ///< s

private:
  void tfCb(const tf2_msgs::TFMessage::ConstPtr& msg, bool is_static);

  std::mutex mutex_;
  std::condition_variable arrived_;
  std::multimap<ros::Time, geometry_msgs::TransformStamped> pending_;  ///< by stamp, not yet in core_
  tf2::BufferCore core_;
  ros::Time looked_up_;  ///< the last lookup's stamp (or the reset's t0); zero: accept everything
  ros::Subscriber tf_sub_, static_sub_;
};

}  // namespace romeo

#endif  // ROMEO_ROS_GUIDANCE_STAMPED_TF_H
