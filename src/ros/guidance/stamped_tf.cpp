#include "romeo/ros/guidance/stamped_tf.h"

#include <algorithm>
#include <chrono>

namespace romeo
{

StampedTf::StampedTf(ros::NodeHandle nh)
{
  tf_sub_ = nh.subscribe<tf2_msgs::TFMessage>(
      "/tf", 1000, [this](const tf2_msgs::TFMessage::ConstPtr& m) { tfCb(m, false); }, ros::VoidConstPtr(),
      ros::TransportHints().tcpNoDelay());
  static_sub_ = nh.subscribe<tf2_msgs::TFMessage>("/tf_static", 100,
                                                  [this](const tf2_msgs::TFMessage::ConstPtr& m) { tfCb(m, true); });
}

void StampedTf::tfCb(const tf2_msgs::TFMessage::ConstPtr& msg, bool is_static)
{
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& t : msg->transforms)
      if (is_static)
        core_.setTransform(t, "tf_static", true);
      else if (looked_up_.isZero() || t.header.stamp <= looked_up_ + ros::Duration(kAhead))
        pending_.emplace(t.header.stamp, t);
  }
  arrived_.notify_all();
}

bool StampedTf::lookup(const std::string& target, const std::string& source, const ros::Time& stamp,
                       double timeout_s, geometry_msgs::TransformStamped& out, std::string& why)
{
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                               std::chrono::duration<double>(timeout_s));
  std::unique_lock<std::mutex> lock(mutex_);
  looked_up_ = std::max(looked_up_, stamp);
  while (true)
  {
    // In stamp order, only up to the stamp: the core's entries at the lookup are the same in every run.
    const auto end = pending_.upper_bound(stamp);
    for (auto it = pending_.begin(); it != end; ++it)
      core_.setTransform(it->second, "tf");
    pending_.erase(pending_.begin(), end);
    if (core_.canTransform(target, source, stamp, &why))
    {
      out = core_.lookupTransform(target, source, stamp);
      return true;
    }
    if (arrived_.wait_until(lock, deadline) == std::cv_status::timeout)
    {
      core_.canTransform(target, source, stamp, &why);
      return false;
    }
  }
}

void StampedTf::clear(const ros::Time& t0)
{
  std::lock_guard<std::mutex> lock(mutex_);
  pending_.clear();
  core_.clear();
  looked_up_ = t0;
}

}  // namespace romeo
