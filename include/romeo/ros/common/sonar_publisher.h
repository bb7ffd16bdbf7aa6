// The one ROS-side component that publishes the sonar ring, in simulation (SonarSimulator) and on the
// vehicle (SonarDriver, from the ring's serial line). Topics, relative to the robot's namespace:
//   sonar/<i>  sensor_msgs/Range, ULTRASOUND, frame <ns>/sonar_<i>_link, field_of_view = full cone
//              angle; range in m with REP-117 values (+Inf no echo, -Inf closer than min_range).
#ifndef ROMEO_ROS_COMMON_SONAR_PUBLISHER_H
#define ROMEO_ROS_COMMON_SONAR_PUBLISHER_H

#include <string>
#include <vector>

#include <ros/ros.h>
#include <sensor_msgs/Range.h>

#include "romeo/ros/common/params.h"
#include "romeo/ros/common/numbered_publisher.h"

namespace romeo
{

/// The fixed fields of every reading.
struct SonarPublisherConfig
{
  std::vector<std::string> frame_ids;  ///< one per sonar, index = ring position
  double field_of_view = 0.0;          ///< rad, full cone angle
  double range_min = 0.0;              ///< m
  double range_max = 0.0;              ///< m
};

/// The ring's URDF link names, sonar_<i>_link for i < count (unprefixed: where each sonar is mounted).
std::vector<std::string> sonarLinks(int count);

/// Frame ids <prefix>/sonar_<i>_link for i < count.
std::vector<std::string> sonarFrameIds(const RobotFrames& frames, int count);

/// The message of one reading of sonar `index` (< frame_ids.size()).
sensor_msgs::Range rangeOf(const ros::Time& stamp, std::size_t index, float range, const SonarPublisherConfig& config);

/// Advertises sonar/<i> on nh for every sonar and publishes readings on them.
class SonarPublisher
{
public:
  SonarPublisher(ros::NodeHandle nh, const SonarPublisherConfig& config);

  /// Publishes one sonar's reading; false (nothing published) for an index outside the ring.
  bool publish(const ros::Time& stamp, std::size_t index, float range);
  std::size_t size() const { return pubs_.size(); }
  /// Every topic has a subscriber (a replay waiting for its listeners: wait_for_subscribers).
  bool subscribed() const;
  /// True when anyone subscribes to any sonar (casters skip the work otherwise).
  bool wanted() const;
  /// A firing not cast because nobody subscribes: counts one reading on every sonar as published (as
  /// roscpp counts a publish() without subscribers), so the next header.seq are those they would have had.
  void skip();

private:
  SonarPublisherConfig config_;
  std::vector<NumberedPublisher> pubs_;
};

}  // namespace romeo

#endif  // ROMEO_ROS_COMMON_SONAR_PUBLISHER_H
