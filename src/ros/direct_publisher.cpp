#include "romeo/ros/direct_publisher.h"

#include <ros/topic_manager.h>

namespace romeo
{

DirectPublisher::DirectPublisher(const ros::Publisher& pub) : pub_(pub)
{
  // Latched topics keep their last message in ros::Publisher: they keep going through it.
  if (pub_ && !pub_.isLatched())
    publication_ = ros::TopicManager::instance()->lookupPublication(pub_.getTopic());
}

DirectPublisher& DirectPublisher::operator=(const ros::Publisher& pub)
{
  *this = DirectPublisher(pub);
  return *this;
}

std::uint32_t DirectPublisher::getNumSubscribers() const
{
  ros::Publication* p = publication_.get();
  return p && !p->isDropped() ? p->getNumSubscribers() : pub_.getNumSubscribers();
}

void DirectPublisher::shutdown()
{
  publication_.reset();
  pub_.shutdown();
}

}  // namespace romeo
