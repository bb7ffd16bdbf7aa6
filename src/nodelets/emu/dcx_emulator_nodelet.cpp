// romeo/DcxEmulator: the DCX controller end of an emulated serial line, driving the physics in hil.launch (dcx_emulator.h).
#include <memory>
#include <string>

#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include "romeo/nodelets/start_component.h"
#include "romeo/ros/emu/dcx_emulator.h"

namespace romeo
{

class DcxEmulatorNodelet : public nodelet::Nodelet
{
  void onInit() override
  {
    startComponent(getName(), impl_, [this] {
      const ros::NodeHandle& pnh = getPrivateNodeHandle();
      return std::make_unique<DcxEmulator>(getNodeHandle(), pnh, readDcxEmulatorConfig(pnh), getName());
    });
  }
  std::unique_ptr<DcxEmulator> impl_;
};

}  // namespace romeo

PLUGINLIB_EXPORT_CLASS(romeo::DcxEmulatorNodelet, nodelet::Nodelet)
