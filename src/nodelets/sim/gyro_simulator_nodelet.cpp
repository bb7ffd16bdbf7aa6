// romeo/GyroSimulator: the simulated fibre-optic yaw gyro (see gyro_simulator.h).
#include <memory>

#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include "romeo/nodelets/start_resettable.h"
#include "romeo/ros/common/manager_context.h"
#include "romeo/ros/sim/gyro_simulator.h"
#include "romeo/ros/common/urdf_mount.h"

namespace romeo
{

class GyroSimulatorNodelet : public nodelet::Nodelet
{
  void onInit() override
  {
    reset_ = startResettable(getName(), impl_, managerContext(), [this] {
      const GyroSimulatorConfig config = readGyroSimulatorConfig(getPrivateNodeHandle());
      return std::make_unique<GyroSimulator>(getNodeHandle(), managerContext(), config,
                                             readMount(getNodeHandle(), "base_link", config.link),
                                             RobotFrames::read(getPrivateNodeHandle()), getName(),
                                             readDiagnosticPeriod(getPrivateNodeHandle()));
    });
  }
  std::unique_ptr<GyroSimulator> impl_;
  ResetRegistration reset_;  // after impl_: goes first
};

}  // namespace romeo

PLUGINLIB_EXPORT_CLASS(romeo::GyroSimulatorNodelet, nodelet::Nodelet)
