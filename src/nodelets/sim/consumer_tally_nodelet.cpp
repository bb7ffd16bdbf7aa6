// romeo/ConsumerTally: the fleet's benchmark tally in the manager (consumer_tally_node.h).
#include <memory>

#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include "romeo/core/common/config_check.h"
#include "romeo/nodelets/start_resettable.h"
#include "romeo/ros/common/manager_context.h"
#include "romeo/ros/sim/consumer_tally_node.h"
#include "romeo/ros/common/params.h"

namespace romeo
{

class ConsumerTallyNodelet : public nodelet::Nodelet
{
  void onInit() override
  {
    reset_ = startResettable(getName(), impl_, managerContext(), [this] {
      int vehicles = 0;
      readParam(getPrivateNodeHandle(), "vehicles", vehicles);
      if (vehicles < 0)
        throw ConfigError("vehicles", "must be >= 0");
      return std::make_unique<FleetTallyPublisher>(getNodeHandle(), static_cast<std::size_t>(vehicles));
    });
  }
  std::unique_ptr<FleetTallyPublisher> impl_;
  ResetRegistration reset_;  // after impl_: goes first
};

}  // namespace romeo

PLUGINLIB_EXPORT_CLASS(romeo::ConsumerTallyNodelet, nodelet::Nodelet)
