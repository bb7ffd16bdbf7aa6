// romeo/SonarSimulator: a ring of sensor_msgs/Range on `sonar/<i>` against the shared world (sonar_simulator.h).
#include <memory>
#include <string>
#include <vector>

#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include "romeo/nodelets/start_resettable.h"
#include "romeo/ros/common/manager_context.h"
#include "romeo/ros/sim/sonar_simulator.h"
#include "romeo/ros/common/sonar_publisher.h"
#include "romeo/ros/common/urdf_mount.h"

namespace romeo
{

class SonarSimulatorNodelet : public nodelet::Nodelet
{
  void onInit() override
  {
    reset_ = startResettable(getName(), impl_, managerContext(), [this] {
      const ros::NodeHandle& pnh = getPrivateNodeHandle();
      const SonarSimConfig config = readSonarSimConfig(pnh);
      std::vector<Eigen::Isometry3d> mounts = readMounts(pnh, "base_link", sonarLinks(config.count));
      return std::make_unique<SonarSimulator>(getNodeHandle(), managerContext(), config, RobotFrames::read(pnh),
                                              std::move(mounts), getName(),
                                              readDiagnosticPeriod(pnh));
    });
  }
  std::unique_ptr<SonarSimulator> impl_;
  ResetRegistration reset_;  // after impl_: goes first
};

}  // namespace romeo

PLUGINLIB_EXPORT_CLASS(romeo::SonarSimulatorNodelet, nodelet::Nodelet)
