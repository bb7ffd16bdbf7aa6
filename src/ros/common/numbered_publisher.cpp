#include "romeo/ros/common/numbered_publisher.h"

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

void NumberedPublisher::signalPoll()
{
  ros::PollManager::instance()->getPollSet().signal();
}

}  // namespace romeo
