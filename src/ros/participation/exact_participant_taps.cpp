// ExactParticipants' taps: the typed subscriptions through which the manager sees each input of an exact
// participant published (its header.seq), and which topics can be inputs at all.
#include "romeo/ros/participation/exact_participants.h"

#include <functional>
#include <map>
#include <mutex>
#include <string>

#include <geometry_msgs/TwistWithCovarianceStamped.h>
#include <nav_msgs/Odometry.h>
#include <ros/publication.h>
#include <ros/topic_manager.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/JointState.h>
#include <sensor_msgs/LaserScan.h>
#include <sensor_msgs/NavSatFix.h>
#include <sensor_msgs/Range.h>

#include "romeo/DcxState.h"

namespace romeo
{
namespace
{
// The simulation's sensor types, the inputs an exact participant may read. Taken by pointer, of their own
// type: roscpp then hands each one over inside publish() (zero copy), before the publishing member counts
// its callback off; another type (a ShapeShifter) would get it later, from the poll thread.
template <class M>
ros::Subscriber typedTap(ros::NodeHandle& nh, const std::string& topic, const std::function<void(std::uint32_t)>& seen)
{
  return nh.subscribe<M>(topic, 100000, [seen](const boost::shared_ptr<const M>& m) { seen(m->header.seq); });
}

using TapMaker = ros::Subscriber (*)(ros::NodeHandle&, const std::string&, const std::function<void(std::uint32_t)>&);
const std::map<std::string, TapMaker>& tapMakers()
{
  static const std::map<std::string, TapMaker> makers = {
    { "sensor_msgs/LaserScan", &typedTap<sensor_msgs::LaserScan> },
    { "sensor_msgs/Range", &typedTap<sensor_msgs::Range> },
    { "sensor_msgs/NavSatFix", &typedTap<sensor_msgs::NavSatFix> },
    { "sensor_msgs/Imu", &typedTap<sensor_msgs::Imu> },
    { "sensor_msgs/JointState", &typedTap<sensor_msgs::JointState> },
    { "nav_msgs/Odometry", &typedTap<nav_msgs::Odometry> },
    { "geometry_msgs/TwistWithCovarianceStamped", &typedTap<geometry_msgs::TwistWithCovarianceStamped> },
    { "romeo/DcxState", &typedTap<romeo::DcxState> },
  };
  return makers;
}
}  // namespace

std::string ExactParticipants::inputProblem(const std::string& topic)
{
  const ros::PublicationPtr p = ros::TopicManager::instance()->lookupPublication(topic);
  if (!p)
    return "input '" + topic + "' is not published in this manager (" + ros::this_node::getName() + ")";
  if (!tapMakers().count(p->getDataType()))
    return "input '" + topic + "' is a " + p->getDataType() + ", not one of the simulation's sensor types";
  return "";
}

ros::Subscriber ExactParticipants::tap(const std::string& topic, const std::string& type)
{
  return tapMakers().at(type)(tap_nh_, topic, [this, topic](std::uint32_t seq) {
    std::lock_guard<std::mutex> lock(mutex_);
    last_seq_[topic] = seq;
  });
}

}  // namespace romeo
