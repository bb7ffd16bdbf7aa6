#include "romeo/ros/common/numbered_publisher.h"

#include <map>
#include <mutex>

#include <ros/poll_manager.h>
#include <ros/topic_manager.h>

namespace romeo
{

void NumberedPublisher::findPublication()
{
  // Latched topics keep their last message in ros::Publisher: they keep going through it.
  if (pub_ && !pub_.isLatched())
    publication_ = ros::TopicManager::instance()->lookupPublication(pub_.getTopic());
}

std::uint32_t NumberedPublisher::getNumSubscribers() const
{
  ros::Publication* p = publication_.get();
  return p && !p->isDropped() ? p->getNumSubscribers() : pub_.getNumSubscribers();
}

std::shared_ptr<std::atomic<std::uint32_t>> NumberedPublisher::counter(const std::string& topic)
{
  static std::mutex mutex;
  static std::map<std::string, std::shared_ptr<std::atomic<std::uint32_t>>> counters;
  const std::lock_guard<std::mutex> lock(mutex);
  std::shared_ptr<std::atomic<std::uint32_t>>& c = counters[topic];
  if (!c)
    c = std::make_shared<std::atomic<std::uint32_t>>(0);
  return c;
}

void NumberedPublisher::signalPoll()
{
  ros::PollManager::instance()->getPollSet().signal();
}

}  // namespace romeo
