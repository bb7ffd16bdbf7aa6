// romeo/SickLmsEmulator: the SICK LMS 2xx end of an emulated serial line (sick_lms_emulator.h).
#include <memory>
#include <string>
#include <vector>

#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include "romeo/nodelets/start_component.h"
#include "romeo/ros/common/manager_context.h"
#include "romeo/ros/emu/sick_lms_emulator.h"
#include "romeo/ros/common/urdf_mount.h"

namespace romeo
{

class SickLmsEmulatorNodelet : public nodelet::Nodelet
{
  void onInit() override
  {
    startComponent(getName(), impl_, [this] {
      const ros::NodeHandle& pnh = getPrivateNodeHandle();
      const SickLmsEmulatorConfig config = readSickLmsEmulatorConfig(pnh);
      return std::make_unique<SickLmsEmulator>(getNodeHandle(), pnh, managerContext(), config,
                                               readMount(pnh, "base_link", config.laser.link), getName());
    });
  }
  std::unique_ptr<SickLmsEmulator> impl_;
};

}  // namespace romeo

PLUGINLIB_EXPORT_CLASS(romeo::SickLmsEmulatorNodelet, nodelet::Nodelet)
