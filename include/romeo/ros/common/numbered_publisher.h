// The simulation's publisher: numbers header.seq itself and publishes straight into its publication.
//
// Numbering: message n of a topic carries seq n, whoever subscribes and since when. roscpp's own numbering
// does not: it counts a message when it serialises it or when nobody subscribes, but not when only
// nodelets of the same manager take it by pointer, nor one that was not published because nobody
// listened; so a subscriber that comes later would see numbers that depend on who listened before it
// (STYLE.md 11). Advertised without roscpp's header flag, so roscpp leaves seq as set here; nothing else
// changes (same topic, type, md5sum, zero-copy publishing). Messages without a header are not numbered.
// The count is the topic's, not the publisher's: a reset (start_component.h) rebuilds the publisher, and
// the new run's messages number on from the old run's, so that no subscriber mistakes a late message of the
// old run for one of the new (lockstep participants drop the old run's by number).
//
// Publishing: ros::Publisher::publish() finds the publication by comparing its topic name with every
// publication of the process in turn, holding a lock that every publish of the process takes
// (TopicManager::publish and lookupPublicationWithoutLock in roscpp's topic_manager.cpp): with a fleet in
// one manager, thousands of publications, that is a scan of thousands of names per message, one thread at
// a time. This publisher finds the publication once, at advertise time, and then does what
// TopicManager::publish does after its lookup: zero-copy to subscribers in this process, serialised for
// the others. Latched topics, and a publication that is gone (shutdown), go through ros::Publisher.
#ifndef ROMEO_ROS_COMMON_NUMBERED_PUBLISHER_H
#define ROMEO_ROS_COMMON_NUMBERED_PUBLISHER_H

#include <atomic>
#include <memory>
#include <cstdint>
#include <string>
#include <typeinfo>

#include <ros/message_traits.h>
#include <ros/publication.h>
#include <ros/ros.h>
#include <ros/serialization.h>

namespace romeo
{

/// publish() and skip() may be called from any thread.
class NumberedPublisher
{
public:
  NumberedPublisher() = default;
  NumberedPublisher(NumberedPublisher&&) noexcept = default;
  NumberedPublisher& operator=(NumberedPublisher&&) noexcept = default;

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
    p.findPublication();
    p.next_ = counter(p.pub_.getTopic());
    return p;
  }

  /// Publishes msg with the next seq (the pointer is handed on, never copied: zero copy in the manager).
  template <class M>
  void publish(const boost::shared_ptr<M>& msg) const
  {
    if constexpr (ros::message_traits::HasHeader<M>::value)
      msg->header.seq = (*next_)++;
    ros::Publication* p = publication_.get();
    if (!p || p->isDropped())
    {
      pub_.publish(msg);
      return;
    }
    if (!p->hasSubscribers())
      return;
    ros::SerializedMessage m;
    m.type_info = &typeid(M);
    m.message = msg;
    send(*p, m, [&] { return ros::serialization::serializeMessage(*msg); });
  }
  /// A message not published because nobody subscribes: its number is used up all the same.
  void skip() const { ++*next_; }

  /// Subscribers of the topic (in this process and elsewhere).
  std::uint32_t getNumSubscribers() const;
  std::string getTopic() const { return pub_.getTopic(); }

private:
  void findPublication();
  /// The process's count of a topic's messages: every publisher of the topic, and the one a reset builds in
  /// place of the first, numbers on from the same count, so that a subscriber never sees a number again.
  static std::shared_ptr<std::atomic<std::uint32_t>> counter(const std::string& topic);
  template <typename Serialize>
  static void send(ros::Publication& p, ros::SerializedMessage& m, Serialize serialize)
  {
    // TopicManager::publish, after its lookup.
    bool nocopy = false, serialize_it = false;
    p.getPublishTypes(serialize_it, nocopy, *m.type_info);
    if (!nocopy)
    {
      m.message.reset();
      m.type_info = nullptr;
    }
    if (serialize_it)
    {
      const ros::SerializedMessage s = serialize();
      m.buf = s.buf;
      m.num_bytes = s.num_bytes;
      m.message_start = s.message_start;
    }
    p.publish(m);
    if (serialize_it)
      signalPoll();  // the poll thread writes it out
  }
  static void signalPoll();

  ros::Publisher pub_;               ///< keeps the advertisement
  ros::PublicationPtr publication_;  ///< null: publish through pub_ (latched, or not found)
  std::shared_ptr<std::atomic<std::uint32_t>> next_ = std::make_shared<std::atomic<std::uint32_t>>(0);
};

}  // namespace romeo

#endif  // ROMEO_ROS_COMMON_NUMBERED_PUBLISHER_H
