// A benchmark's stand-in for what uses a vehicle's sensors (a planner, a recorder): subscribes to every
// sensor stream of one vehicle (scan, sonar/<i>, gps/fix, gyro, odom, dcx, relative to its namespace),
// reads every value of every message, and counts them per second of simulated time (VehicleTally). Used
// by the romeo/SensorConsumer nodelet (one per vehicle, in the fleet's manager: zero-copy) and by the
// sensor_consumer program (one process for the whole fleet: serialised over TCP).
#ifndef ROMEO_ROS_SIM_SENSOR_CONSUMER_H
#define ROMEO_ROS_SIM_SENSOR_CONSUMER_H

#include <functional>
#include <mutex>
#include <string>
#include <vector>

#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/LaserScan.h>
#include <sensor_msgs/NavSatFix.h>
#include <sensor_msgs/Range.h>

#include "romeo/ConsumedSecond.h"
#include "romeo/DcxState.h"
#include "romeo/core/fleet/consumer_tally.h"

namespace romeo
{

/// The message of a counted second; wall_time: when it completed (s, system clock).
ConsumedSecond consumedSecondOf(const CountedSecond& s, std::size_t vehicles, double wall_time);
/// Back from the message.
CountedSecond countedSecondOf(const ConsumedSecond& msg);

/// Subscribes to one vehicle's sensors and reports each completed second (callbacks may run on several threads).
class SensorConsumer
{
public:
  using Callback = std::function<void(const CountedSecond&)>;

  /// nh: the vehicle's namespace; sonars: how many sonar/<i> topics; queue_size: per subscription.
  SensorConsumer(ros::NodeHandle nh, int sonars, int queue_size, Callback callback);

  /// True once every subscription has a publisher.
  bool connected() const;

private:
  void scanCb(const sensor_msgs::LaserScan::ConstPtr& msg);
  void sonarCb(std::size_t i, const sensor_msgs::Range::ConstPtr& msg);
  void fixCb(const sensor_msgs::NavSatFix::ConstPtr& msg);
  void gyroCb(const sensor_msgs::Imu::ConstPtr& msg);
  void odomCb(const nav_msgs::Odometry::ConstPtr& msg);
  void dcxCb(const DcxState::ConstPtr& msg);
  void count(std::size_t channel, const ros::Time& stamp, const ConsumedCounts& delta);

  Callback callback_;
  std::mutex mutex_;
  VehicleTally tally_;
  std::vector<ros::Subscriber> subs_;
  std::vector<CountedSecond> completed_;
};

}  // namespace romeo

#endif  // ROMEO_ROS_SIM_SENSOR_CONSUMER_H
