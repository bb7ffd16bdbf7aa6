// Helpers for rostest gtest nodes: bounded waits that spin callbacks instead of sleeping.
#ifndef ROMEO_TEST_ROS_TEST_HELPERS_H
#define ROMEO_TEST_ROS_TEST_HELPERS_H

#include <cmath>
#include <cstdint>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include <nav_msgs/Odometry.h>
#include <ros/callback_queue.h>
#include <ros/master.h>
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

/// Number of nodes the master lists for each topic in getSystemState's list `which` (0 publishers,
/// 1 subscribers); empty if the master cannot be asked.
inline std::map<std::string, std::size_t> masterNodeCounts(int which)
{
  std::map<std::string, std::size_t> counts;
  XmlRpc::XmlRpcValue request, response, payload;
  request[0] = ros::this_node::getName();
  if (!ros::master::execute("getSystemState", request, response, payload, false))
    return counts;
  XmlRpc::XmlRpcValue& list = payload[which];
  for (int i = 0; i < list.size(); ++i)
    counts[static_cast<std::string>(list[i][0])] = static_cast<std::size_t>(list[i][1].size());
  return counts;
}

/// Number of nodes the master lists for a topic in getSystemState's list `which` (0 publishers,
/// 1 subscribers); 0 if the master cannot be asked.
inline std::size_t masterNodeCount(const std::string& topic, int which)
{
  const auto counts = masterNodeCounts(which);
  const auto it = counts.find(topic);
  return it == counts.end() ? 0 : it->second;
}

/// Number of publishers the master lists for a topic (0 if the master cannot be asked).
inline std::size_t masterPublisherCount(const std::string& topic)
{
  return masterNodeCount(topic, 0);
}

/// Number of subscribers the master lists for a topic (0 if the master cannot be asked).
inline std::size_t masterSubscriberCount(const std::string& topic)
{
  return masterNodeCount(topic, 1);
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
  /// The last message; throws (a test failure that names the topic, not undefined behaviour) when none came.
  const Msg& last() const
  {
    if (msgs_.empty())
      throw std::logic_error("no message recorded on " + sub_.getTopic());
    return *msgs_.back();
  }
  void clear() { msgs_.clear(); }
  /// Publishers this recorder is connected to.
  std::uint32_t publishers() const { return sub_.getNumPublishers(); }

private:
  ros::Subscriber sub_;
  std::vector<typename Msg::ConstPtr> msgs_;
};

}  // namespace romeo_test

#endif  // ROMEO_TEST_ROS_TEST_HELPERS_H
