// `sensor_consumer`: the scale benchmark's external consumer, one process standing for what a user runs
// beside a fleet (rviz, a recorder): subscribes to every sensor stream of every vehicle (scan, sonar/<i>,
// gps/fix, gyro, odom, dcx; the ids from ~ids or /fleet/vehicles), reads every value, and publishes the
// fleet's count per simulated second on /benchmark/external/consumed (romeo/ConsumedSecond).
// Private parameters: ids ([] = the whole fleet), sonars (8), queue_size (10000: a consumer that falls behind
// catches up instead of losing messages), threads (1: ros::spin).
#include <memory>
#include <string>
#include <vector>

#include <ros/ros.h>

#include "romeo/core/common/config_check.h"
#include "romeo/ros/sim/consumer_tally_node.h"
#include "romeo/ros/common/params.h"
#include "romeo/ros/sim/sensor_consumer.h"

namespace
{
std::vector<int> fleetIds(const ros::NodeHandle& pnh)
{
  XmlRpc::XmlRpcValue list;
  if (!pnh.getParam("ids", list) || list.getType() != XmlRpc::XmlRpcValue::TypeArray || list.size() == 0)
  {
    if (!ros::param::get("/fleet/vehicles", list) || list.getType() != XmlRpc::XmlRpcValue::TypeArray)
      throw romeo::ConfigError("/fleet/vehicles", "is missing (and ~ids is empty)");
    std::vector<int> ids;
    for (int i = 0; i < list.size(); ++i)
    {
      if (list[i].getType() != XmlRpc::XmlRpcValue::TypeStruct || !list[i].hasMember("id") ||
          list[i]["id"].getType() != XmlRpc::XmlRpcValue::TypeInt)
        throw romeo::ConfigError("/fleet/vehicles[" + std::to_string(i) + "].id", "must be an integer");
      ids.push_back(static_cast<int>(list[i]["id"]));
    }
    return ids;
  }
  std::vector<int> ids;
  for (int i = 0; i < list.size(); ++i)
  {
    if (list[i].getType() != XmlRpc::XmlRpcValue::TypeInt)
      throw romeo::ConfigError("ids[" + std::to_string(i) + "]", "must be an integer");
    ids.push_back(static_cast<int>(list[i]));
  }
  return ids;
}
}  // namespace

int main(int argc, char** argv)
{
  ros::init(argc, argv, "sensor_consumer");
  ros::NodeHandle pnh("~");
  std::vector<int> ids;
  int sonars = 8, queue_size = 10000, threads = 1;
  try
  {
    ids = fleetIds(pnh);
    romeo::readParam(pnh, "sonars", sonars);
    romeo::readParam(pnh, "queue_size", queue_size);
    romeo::readParam(pnh, "threads", threads);
    if (sonars < 0 || queue_size < 1 || threads < 1)
      throw romeo::ConfigError("sonars/queue_size/threads", "must be >= 0, >= 1, >= 1");
  }
  catch (const std::exception& e)
  {
    ROS_FATAL("sensor_consumer: %s", e.what());
    return 1;
  }
  romeo::FleetTallyPublisher tally(ros::NodeHandle("/benchmark/external"), ids.size());
  std::vector<std::unique_ptr<romeo::SensorConsumer>> consumers;
  for (int id : ids)
    consumers.push_back(std::make_unique<romeo::SensorConsumer>(ros::NodeHandle("/romeo" + std::to_string(id)),
                                                                sonars, queue_size,
                                                                [&tally](const romeo::CountedSecond& s) { tally.add(s); }));
  ROS_INFO("sensor_consumer: %zu vehicles, %d thread(s)", ids.size(), threads);
  if (threads == 1)
    ros::spin();
  else
    ros::MultiThreadedSpinner(static_cast<std::uint32_t>(threads)).spin();
  return 0;
}
