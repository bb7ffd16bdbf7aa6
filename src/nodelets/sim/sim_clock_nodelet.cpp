// romeo/SimClock: /clock for the whole simulation, in lockstep with the manager's vehicles (sim_clock.h).
#include <memory>

#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include "romeo/nodelets/start_component.h"
#include "romeo/ros/common/manager_context.h"
#include "romeo/ros/sim/sim_clock.h"

namespace romeo
{

class SimClockNodelet : public nodelet::Nodelet
{
  void onInit() override
  {
    startComponent(getName(), impl_, [this] {
      return std::make_unique<SimClock>(getPrivateNodeHandle(), managerContext(), readSimClockConfig(getPrivateNodeHandle()),
                                        getName());
    });
  }
  std::unique_ptr<SimClock> impl_;
};

}  // namespace romeo

PLUGINLIB_EXPORT_CLASS(romeo::SimClockNodelet, nodelet::Nodelet)
