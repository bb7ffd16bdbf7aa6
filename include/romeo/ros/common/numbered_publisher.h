// A publisher that numbers header.seq itself: message n of a topic carries seq n, whoever subscribes and
// since when. roscpp's own numbering does not: it counts a message when it serialises it or when nobody
// subscribes, but not when only nodelets of the same manager take it by pointer, nor one that was not
// published because nobody listened; so a subscriber that comes later would see numbers that depend on
// who listened before it (STYLE.md 11). Advertised without roscpp's header flag, so roscpp leaves seq as
// set here; nothing else changes (same topic, type, md5sum, zero-copy publishing).
#ifndef ROMEO_ROS_COMMON_NUMBERED_PUBLISHER_H
#define ROMEO_ROS_COMMON_NUMBERED_PUBLISHER_H

#include <atomic>
#include <cstdint>
#include <string>

#include <ros/ros.h>

namespace romeo
{

/// ros::Publisher for messages with a std_msgs/Header `header`; publish() and skip() may be called from any thread.
class NumberedPublisher
{
public:
  NumberedPublisher() = default;
  NumberedPublisher(NumberedPublisher&& o) noexcept : pub_(std::move(o.pub_)), next_(o.next_.load()) {}
  NumberedPublisher& operator=(NumberedPublisher&& o) noexcept
  {
    pub_ = std::move(o.pub_);
    next_ = o.next_.load();
    return *this;
  }

  /// Advertises topic (relative to nh) for message type M.
  template <class M>
  static NumberedPublisher advertise(ros::NodeHandle& nh, const std::string& topic, std::uint32_t queue_size,
                                     bool latch = false)
  {
    ros::AdvertiseOptions ops;
    ops.template init<M>(topic, queue_size);
    ops.latch = latch;
    ops.has_header = false;  // roscpp then leaves header.seq as set here
    NumberedPublisher p;
    p.pub_ = nh.advertise(ops);
    return p;
  }

  /// Publishes msg with the next seq (the pointer is handed on, never copied: zero copy in the manager).
  template <class M>
  void publish(const boost::shared_ptr<M>& msg) const
  {
    msg->header.seq = next_++;
    pub_.publish(msg);
  }
  /// A message not published because nobody subscribes: its number is used up all the same.
  void skip() const { ++next_; }

  std::uint32_t getNumSubscribers() const { return pub_.getNumSubscribers(); }
  std::string getTopic() const { return pub_.getTopic(); }

private:
  ros::Publisher pub_;
  mutable std::atomic<std::uint32_t> next_{ 0 };
};

}  // namespace romeo

#endif  // ROMEO_ROS_COMMON_NUMBERED_PUBLISHER_H
