// romeo/NmeaGpsEmulator: the GPS receiver end of an emulated serial line (nmea_gps_emulator.h).
#include <memory>
#include <string>

#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include "romeo/nodelets/start_component.h"
#include "romeo/ros/emu/nmea_gps_emulator.h"
#include "romeo/ros/common/urdf_mount.h"

namespace romeo
{

class NmeaGpsEmulatorNodelet : public nodelet::Nodelet
{
  void onInit() override
  {
    startComponent(getName(), impl_, [this] {
      const ros::NodeHandle& pnh = getPrivateNodeHandle();
      const NmeaGpsEmulatorConfig config = readNmeaGpsEmulatorConfig(pnh);
      return std::make_unique<NmeaGpsEmulator>(getNodeHandle(), pnh, config,
                                               readMount(getNodeHandle(), "base_link", config.gps.link),
                                               RobotFrames::read(pnh), getName());
    });
  }
  std::unique_ptr<NmeaGpsEmulator> impl_;
};

}  // namespace romeo

PLUGINLIB_EXPORT_CLASS(romeo::NmeaGpsEmulatorNodelet, nodelet::Nodelet)
