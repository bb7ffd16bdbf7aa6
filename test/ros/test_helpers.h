// Helpers for rostest gtest nodes: bounded waits that spin callbacks instead of sleeping.
#ifndef ROMEO_TEST_ROS_TEST_HELPERS_H
#define ROMEO_TEST_ROS_TEST_HELPERS_H

#include <cmath>
#include <cstdint>
#include <mutex>
#include <vector>

#include <nav_msgs/Odometry.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>

namespace romeo_test
{

/// Spins the global callback queue until pred() holds or timeout_s of wall time pass; returns pred().
template <typename Pred>
bool waitFor(Pred pred, double timeout_s)
{
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(timeout_s);
  while (!pred() && ros::ok() && ros::WallTime::now() < end)
    ros::getGlobalCallbackQueue()->callAvailable(ros::WallDuration(0.01));
  return pred();
}

/// Spins for a wall-clock span while callbacks keep arriving (used to observe, never to wait for state).
inline void spinFor(double seconds)
{
  waitFor([] { return false; }, seconds);
}

/// REP-103 yaw (rad) of an Odometry pose.
inline double yawOf(const nav_msgs::Odometry& m)
{
  const auto& q = m.pose.pose.orientation;
  return std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
}

/// Collects every message of one topic.
template <typename Msg>
class Recorder
{
public:
  Recorder(ros::NodeHandle& nh, const std::string& topic)
  {
    sub_ = nh.subscribe<Msg>(topic, 100, [this](const typename Msg::ConstPtr& m) { msgs_.push_back(m); });
  }
  const std::vector<typename Msg::ConstPtr>& msgs() const { return msgs_; }
  bool empty() const { return msgs_.empty(); }
  const Msg& last() const { return *msgs_.back(); }
  void clear() { msgs_.clear(); }
  /// Publishers this recorder is connected to.
  std::uint32_t publishers() const { return sub_.getNumPublishers(); }

private:
  ros::Subscriber sub_;
  std::vector<typename Msg::ConstPtr> msgs_;
};

}  // namespace romeo_test

#endif  // ROMEO_TEST_ROS_TEST_HELPERS_H
