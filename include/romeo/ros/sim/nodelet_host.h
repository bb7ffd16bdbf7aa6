// Nodelets loaded into this process with their callbacks on a WorkerPool (worker_pool.h) instead of
// nodelet's CallbackQueueManager: what fleet_manager runs its vehicles on. Each nodelet gets a queue of its
// own, so its callbacks run one at a time as with nodelet::Loader; any of the pool's threads runs them.
#ifndef ROMEO_ROS_SIM_NODELET_HOST_H
#define ROMEO_ROS_SIM_NODELET_HOST_H

#include <memory>
#include <string>
#include <vector>

#include <nodelet/nodelet.h>
#include <pluginlib/class_loader.hpp>

#include "romeo/ros/sim/worker_pool.h"

namespace romeo
{

class NodeletHost
{
public:
  /// threads: worker threads of the pool (>= 1).
  explicit NodeletHost(std::size_t threads);
  /// Stops the pool, then unloads the nodelets, last loaded first.
  ~NodeletHost();
  NodeletHost(const NodeletHost&) = delete;
  NodeletHost& operator=(const NodeletHost&) = delete;

  /// Creates the nodelet `type` (e.g. "romeo/LaserSimulator") as `name` and initialises it; false, with
  /// the reason logged, when the type is unknown or its onInit throws.
  bool load(const std::string& name, const std::string& type, const nodelet::M_string& remappings,
            const nodelet::V_string& argv);
  WorkerPool& pool() { return pool_; }

private:
  struct Loaded
  {
    boost::shared_ptr<nodelet::Nodelet> nodelet;
    std::shared_ptr<SerialQueue> queue;
  };
  pluginlib::ClassLoader<nodelet::Nodelet> classes_;
  WorkerPool pool_;
  std::vector<Loaded> loaded_;
};

}  // namespace romeo

#endif  // ROMEO_ROS_SIM_NODELET_HOST_H
