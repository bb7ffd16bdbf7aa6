// romeo/SonarEmulator: the sonar ring end of an emulated serial line (sonar_emulator.h).
#include <memory>
#include <string>
#include <vector>

#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include "romeo/nodelets/start_component.h"
#include "romeo/ros/common/manager_context.h"
#include "romeo/ros/emu/sonar_emulator.h"
#include "romeo/ros/common/sonar_publisher.h"
#include "romeo/ros/common/urdf_mount.h"

namespace romeo
{

class SonarEmulatorNodelet : public nodelet::Nodelet
{
  void onInit() override
  {
    startComponent(getName(), impl_, [this] {
      const ros::NodeHandle& pnh = getPrivateNodeHandle();
      const SonarEmulatorConfig config = readSonarEmulatorConfig(pnh);
      std::vector<Eigen::Isometry3d> mounts = readMounts(pnh, "base_link", sonarLinks(config.sonar.count));
      return std::make_unique<SonarEmulator>(getNodeHandle(), pnh, managerContext(), config, std::move(mounts),
                                             getName());
    });
  }
  std::unique_ptr<SonarEmulator> impl_;
};

}  // namespace romeo

PLUGINLIB_EXPORT_CLASS(romeo::SonarEmulatorNodelet, nodelet::Nodelet)
