// romeo/NmeaGpsDriver: an NMEA 0183 GPS receiver on a serial port (nmea_gps_driver.h).
#include <memory>
#include <string>

#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include "romeo/nodelets/start_component.h"
#include "romeo/ros/hw/nmea_gps_driver.h"

namespace romeo
{

class NmeaGpsDriverNodelet : public nodelet::Nodelet
{
  void onInit() override
  {
    startComponent(getName(), impl_, [this] {
      const ros::NodeHandle& pnh = getPrivateNodeHandle();
      return std::make_unique<NmeaGpsDriver>(getNodeHandle(), readNmeaGpsDriverConfig(pnh), RobotFrames::read(pnh),
                                             getName());
    });
  }
  std::unique_ptr<NmeaGpsDriver> impl_;
};

}  // namespace romeo

PLUGINLIB_EXPORT_CLASS(romeo::NmeaGpsDriverNodelet, nodelet::Nodelet)
