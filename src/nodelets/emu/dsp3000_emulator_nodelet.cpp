// romeo/Dsp3000Emulator: the DSP-3000 gyro end of an emulated serial line (dsp3000_emulator.h).
#include <memory>
#include <string>

#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include "romeo/nodelets/start_component.h"
#include "romeo/ros/emu/dsp3000_emulator.h"
#include "romeo/ros/common/urdf_mount.h"

namespace romeo
{

class Dsp3000EmulatorNodelet : public nodelet::Nodelet
{
  void onInit() override
  {
    startComponent(getName(), impl_, [this] {
      const ros::NodeHandle& pnh = getPrivateNodeHandle();
      const Dsp3000EmulatorConfig config = readDsp3000EmulatorConfig(pnh);
      return std::make_unique<Dsp3000Emulator>(getNodeHandle(), pnh, config,
                                               readMount(getNodeHandle(), "base_link", config.gyro.link), getName());
    });
  }
  std::unique_ptr<Dsp3000Emulator> impl_;
};

}  // namespace romeo

PLUGINLIB_EXPORT_CLASS(romeo::Dsp3000EmulatorNodelet, nodelet::Nodelet)
