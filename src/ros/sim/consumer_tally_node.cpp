#include "romeo/ros/sim/consumer_tally_node.h"

#include "romeo/ros/sim/sensor_consumer.h"

namespace romeo
{

FleetTallyPublisher::FleetTallyPublisher(ros::NodeHandle nh, std::size_t vehicles) : tally_(vehicles)
{
  pub_ = NumberedPublisher::advertise<ConsumedSecond>(nh, "consumed", 1000);
  vehicle_sub_ = nh.subscribe("vehicle_counts", 100000, &FleetTallyPublisher::vehicleCb, this);
  if (vehicles == 0)
    clock_sub_ = nh.subscribe("/clock", 10, &FleetTallyPublisher::clockCb, this);
}

void FleetTallyPublisher::add(const CountedSecond& s)
{
  std::lock_guard<std::mutex> lock(mutex_);
  tally_.add(s, completed_);
  publish();
}

void FleetTallyPublisher::vehicleCb(const ConsumedSecond::ConstPtr& msg)
{
  add(countedSecondOf(*msg));
}

void FleetTallyPublisher::clockCb(const rosgraph_msgs::Clock::ConstPtr& msg)
{
  std::lock_guard<std::mutex> lock(mutex_);
  tally_.tick(msg->clock.toSec(), completed_);
  publish();
}

void FleetTallyPublisher::publish()
{
  const double wall = ros::WallTime::now().toSec();
  for (const CountedSecond& s : completed_)
    pub_.publish(ConsumedSecond::Ptr(new ConsumedSecond(consumedSecondOf(s, tally_.vehicles(), wall))));
  completed_.clear();
}

}  // namespace romeo
