#include "romeo/ros/sim/nodelet_host.h"

#include <ros/console.h>

namespace romeo
{

NodeletHost::NodeletHost(std::size_t threads) : classes_("nodelet", "nodelet::Nodelet"), pool_(threads) {}

NodeletHost::~NodeletHost()
{
  // Nothing runs a callback once the pool has stopped: the nodelets can go, last first (the clock).
  pool_.stop();
  while (!loaded_.empty())
    loaded_.pop_back();
}

bool NodeletHost::load(const std::string& name, const std::string& type, const nodelet::M_string& remappings,
                       const nodelet::V_string& argv)
{
  Loaded l;
  try
  {
    l.nodelet = classes_.createInstance(type);
  }
  catch (const std::exception& e)
  {
    ROS_ERROR("cannot create nodelet %s of type %s: %s", name.c_str(), type.c_str(), e.what());
    return false;
  }
  l.queue = pool_.makeQueue();
  try
  {
    // Single- and multi-threaded node handles share the queue: the nodelet's callbacks run one at a time.
    l.nodelet->init(name, remappings, argv, l.queue.get(), l.queue.get());
  }
  catch (const std::exception& e)
  {
    ROS_ERROR("nodelet %s (%s) did not start: %s", name.c_str(), type.c_str(), e.what());
    return false;
  }
  loaded_.push_back(std::move(l));
  return true;
}

}  // namespace romeo
