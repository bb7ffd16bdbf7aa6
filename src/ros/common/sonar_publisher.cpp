#include "romeo/ros/common/sonar_publisher.h"

namespace romeo
{

std::vector<std::string> sonarLinks(int count)
{
  std::vector<std::string> links;
  for (int i = 0; i < count; ++i)
    links.push_back("sonar_" + std::to_string(i) + "_link");
  return links;
}

std::vector<std::string> sonarFrameIds(const RobotFrames& frames, int count)
{
  std::vector<std::string> ids;
  for (const std::string& link : sonarLinks(count))
    ids.push_back(frames.frame(link));
  return ids;
}

sensor_msgs::Range rangeOf(const ros::Time& stamp, std::size_t index, float range, const SonarPublisherConfig& c)
{
  sensor_msgs::Range r;
  r.header.stamp = stamp;
  r.header.frame_id = c.frame_ids.at(index);
  r.radiation_type = sensor_msgs::Range::ULTRASOUND;
  r.field_of_view = static_cast<float>(c.field_of_view);
  r.min_range = static_cast<float>(c.range_min);
  r.max_range = static_cast<float>(c.range_max);
  r.range = range;
  return r;
}

SonarPublisher::SonarPublisher(ros::NodeHandle nh, const SonarPublisherConfig& config) : config_(config)
{
  for (std::size_t i = 0; i < config_.frame_ids.size(); ++i)
    pubs_.push_back(NumberedPublisher::advertise<sensor_msgs::Range>(nh, "sonar/" + std::to_string(i), 20));
}

bool SonarPublisher::publish(const ros::Time& stamp, std::size_t index, float range)
{
  if (index >= pubs_.size())
    return false;
  pubs_[index].publish(sensor_msgs::Range::Ptr(new sensor_msgs::Range(rangeOf(stamp, index, range, config_))));
  return true;
}

bool SonarPublisher::wanted() const
{
  for (const NumberedPublisher& p : pubs_)
    if (p.getNumSubscribers() > 0)
      return true;
  return false;
}

bool SonarPublisher::subscribed() const
{
  for (const NumberedPublisher& p : pubs_)
    if (p.getNumSubscribers() == 0)
      return false;
  return true;
}

void SonarPublisher::skip()
{
  for (const NumberedPublisher& p : pubs_)
    p.skip();
}

}  // namespace romeo
