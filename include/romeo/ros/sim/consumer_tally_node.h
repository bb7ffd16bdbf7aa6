// The fleet's benchmark tally inside a manager: sums what every romeo/SensorConsumer of the manager
// reports on `vehicle_counts` (one romeo/ConsumedSecond per vehicle and simulated second) and publishes
// each second once all `vehicles` have reported it on `consumed`, stamped with the wall time it
// completed. With vehicles = 0 nothing is consumed and it publishes each second as /clock passes it, so
// a benchmark measures simulated time the same way in every mode without listening to /clock itself.
#ifndef ROMEO_ROS_SIM_CONSUMER_TALLY_NODE_H
#define ROMEO_ROS_SIM_CONSUMER_TALLY_NODE_H

#include <mutex>
#include <vector>

#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>

#include "romeo/ConsumedSecond.h"
#include "romeo/core/fleet/consumer_tally.h"
#include "romeo/ros/common/numbered_publisher.h"

namespace romeo
{

/// Publishes the fleet's completed seconds on `consumed` (relative to nh). Thread-safe: add() may be
/// called from any thread.
class FleetTallyPublisher
{
public:
  FleetTallyPublisher(ros::NodeHandle nh, std::size_t vehicles);

  /// One vehicle's completed second.
  void add(const CountedSecond& vehicle_second);

private:
  void vehicleCb(const ConsumedSecond::ConstPtr& msg);
  void clockCb(const rosgraph_msgs::Clock::ConstPtr& msg);
  void publish();

  std::mutex mutex_;
  FleetTally tally_;
  std::vector<CountedSecond> completed_;
  NumberedPublisher pub_;
  ros::Subscriber vehicle_sub_, clock_sub_;
};

}  // namespace romeo

#endif  // ROMEO_ROS_SIM_CONSUMER_TALLY_NODE_H
