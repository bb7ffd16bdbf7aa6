// The one ROS-side component that publishes the laser, in simulation (LaserSimulator casts the scans)
// and on the vehicle (SickLmsDriver decodes them from the LMS line), so both publish identical
// messages. Topic, relative to the robot's namespace:
//   scan  sensor_msgs/LaserScan, counter-clockwise from angle_min, stamp = first beam; ranges in m with
//         REP-117 values (+Inf no return, -Inf closer than range_min); intensities empty.
#ifndef ROMEO_ROS_COMMON_LASER_PUBLISHER_H
#define ROMEO_ROS_COMMON_LASER_PUBLISHER_H

#include <string>
#include <vector>

#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>

#include "romeo/core/sensors/laser_scanner.h"
#include "romeo/ros/common/numbered_publisher.h"

namespace romeo
{

/// The fixed fields of every scan.
struct LaserPublisherConfig
{
  std::string frame_id;          ///< the laser's frame, e.g. romeo1/laser_link
  double angle_min = 0.0;        ///< rad, first beam
  double angle_max = 0.0;        ///< rad, last beam
  double angle_increment = 0.0;  ///< rad between beams
  double time_increment = 0.0;   ///< s between beams
  double scan_time = 0.0;        ///< s between scans
  double range_min = 0.0;        ///< m
  double range_max = 0.0;        ///< m
};

/// A SICK LMS 200's mirror turns at 75 Hz, one full circle per turn: the time between beams.
double lmsBeamTime(double angle_increment);

/// The publisher fields of a simulated LMS-class scanner: its angles and ranges, scan_time 1/rate.
LaserPublisherConfig laserPublisherConfig(const LaserConfig& laser, const std::string& frame_id);

/// The message of one scan.
sensor_msgs::LaserScan scanOf(const ros::Time& stamp, const std::vector<float>& ranges,
                              const LaserPublisherConfig& config);

/// Advertises `scan` on nh and publishes scans on it.
class LaserPublisher
{
public:
  LaserPublisher(ros::NodeHandle nh, const LaserPublisherConfig& config);

  void publish(const ros::Time& stamp, const std::vector<float>& ranges);
  /// Replaces the fixed fields (a driver that configured another field of view).
  void setConfig(const LaserPublisherConfig& config) { config_ = config; }
  /// True when someone subscribes (casters skip the work otherwise).
  bool wanted() const { return pub_.getNumSubscribers() > 0; }
  /// Every topic has a subscriber (a replay waiting for its listeners: wait_for_subscribers).
  bool subscribed() const { return wanted(); }
  /// A scan not cast because nobody subscribes: counts it as published, as roscpp counts a publish()
  /// without subscribers, so the next scan's header.seq is the one it would have had.
  void skip();

private:
  LaserPublisherConfig config_;
  NumberedPublisher pub_;
};

}  // namespace romeo

#endif  // ROMEO_ROS_COMMON_LASER_PUBLISHER_H
