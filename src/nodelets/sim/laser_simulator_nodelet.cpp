// romeo/LaserSimulator: LaserScan on `scan` cast against the manager's shared world (laser_simulator.h).
#include <memory>

#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include "romeo/nodelets/start_resettable.h"
#include "romeo/ros/common/manager_context.h"
#include "romeo/ros/sim/laser_simulator.h"
#include "romeo/ros/common/urdf_mount.h"

namespace romeo
{

class LaserSimulatorNodelet : public nodelet::Nodelet
{
  void onInit() override
  {
    reset_ = startResettable(getName(), impl_, managerContext(), [this] {
      const ros::NodeHandle& pnh = getPrivateNodeHandle();
      const LaserSimConfig config = readLaserSimConfig(pnh);
      return std::make_unique<LaserSimulator>(getNodeHandle(), managerContext(), config, RobotFrames::read(pnh),
                                              readMount(pnh, "base_link", config.link),
                                              getName(), readDiagnosticPeriod(pnh));
    });
  }
  std::unique_ptr<LaserSimulator> impl_;
  ResetRegistration reset_;  // after impl_: goes first
};

}  // namespace romeo

PLUGINLIB_EXPORT_CLASS(romeo::LaserSimulatorNodelet, nodelet::Nodelet)
