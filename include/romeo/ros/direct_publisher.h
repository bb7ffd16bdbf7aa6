// A ros::Publisher that publishes straight into its publication. roscpp's Publisher::publish() finds the
// publication by comparing its topic name with every publication of the process in turn, holding a lock
// that every publish of the process takes (TopicManager::publish and lookupPublicationWithoutLock in
// roscpp's topic_manager.cpp): with a fleet in one manager, thousands of publications, that is a scan of
// thousands of names per message, one thread at a time. DirectPublisher finds the publication once and then
// does what TopicManager::publish does after its lookup: zero-copy to subscribers in this process,
// serialised for the others, the sequence counted as roscpp counts it. Latched topics, and a publication
// that is gone (shutdown), go through ros::Publisher as before.
//
// Drop-in: `DirectPublisher pub_ = nh.advertise<M>(...)`, then pub_.publish(...) as with ros::Publisher.
#ifndef ROMEO_ROS_DIRECT_PUBLISHER_H
#define ROMEO_ROS_DIRECT_PUBLISHER_H

#include <string>
#include <typeinfo>

#include <ros/poll_manager.h>
#include <ros/publication.h>
#include <ros/publisher.h>
#include <ros/serialization.h>

namespace romeo
{

class DirectPublisher
{
public:
  DirectPublisher() = default;
  /// Takes over an advertisement (from NodeHandle::advertise).
  DirectPublisher(const ros::Publisher& pub);  // NOLINT: implicit, so that `pub_ = nh.advertise<M>(...)` works
  DirectPublisher& operator=(const ros::Publisher& pub);

  /// Publishes a message that is not touched afterwards (zero-copy within the process).
  template <typename M>
  void publish(const boost::shared_ptr<M>& message) const
  {
    ros::Publication* p = publication_.get();
    if (!p || p->isDropped())
    {
      pub_.publish(message);
      return;
    }
    if (!p->hasSubscribers() && !p->isLatching())
    {
      p->incrementSequence();  // as roscpp does: the next message's seq is the one it would have had
      return;
    }
    ros::SerializedMessage m;
    m.type_info = &typeid(M);
    m.message = message;
    send(*p, m, [&] { return ros::serialization::serializeMessage(*message); });
  }

  /// Publishes a copy.
  template <typename M>
  void publish(const M& message) const
  {
    ros::Publication* p = publication_.get();
    if (!p || p->isDropped())
    {
      pub_.publish(message);
      return;
    }
    if (!p->hasSubscribers() && !p->isLatching())
    {
      p->incrementSequence();
      return;
    }
    ros::SerializedMessage m;
    send(*p, m, [&] { return ros::serialization::serializeMessage(message); });
  }

  /// Subscribers of the topic (in this process and elsewhere).
  std::uint32_t getNumSubscribers() const;
  std::string getTopic() const { return pub_.getTopic(); }
  void shutdown();
  explicit operator bool() const { return static_cast<bool>(pub_); }

private:
  template <typename Serialize>
  static void send(ros::Publication& p, ros::SerializedMessage& m, Serialize serialize)
  {
    // TopicManager::publish, after its lookup.
    bool nocopy = false, serialize_it = false;
    if (m.type_info && m.message)
      p.getPublishTypes(serialize_it, nocopy, *m.type_info);
    else
      serialize_it = true;
    if (!nocopy)
    {
      m.message.reset();
      m.type_info = nullptr;
    }
    if (serialize_it || p.isLatching())
    {
      const ros::SerializedMessage s = serialize();
      m.buf = s.buf;
      m.num_bytes = s.num_bytes;
      m.message_start = s.message_start;
    }
    p.publish(m);
    if (serialize_it)
      ros::PollManager::instance()->getPollSet().signal();  // the poll thread writes it out
  }

  ros::Publisher pub_;                 ///< keeps the advertisement
  ros::PublicationPtr publication_;    ///< null: publish through pub_ (latched, or not found)
};

}  // namespace romeo

#endif  // ROMEO_ROS_DIRECT_PUBLISHER_H
