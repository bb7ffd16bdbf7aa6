// romeo/SickLmsDriver: a SICK LMS 2xx on a serial port (sick_lms_driver.h).
#include <memory>
#include <string>

#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include "romeo/nodelets/start_component.h"
#include "romeo/ros/hw/sick_lms_driver.h"

namespace romeo
{

class SickLmsDriverNodelet : public nodelet::Nodelet
{
  void onInit() override
  {
    startComponent(getName(), impl_, [this] {
      const ros::NodeHandle& pnh = getPrivateNodeHandle();
      return std::make_unique<SickLmsDriver>(getNodeHandle(), readSickLmsDriverConfig(pnh), RobotFrames::read(pnh),
                                             getName());
    });
  }
  std::unique_ptr<SickLmsDriver> impl_;
};

}  // namespace romeo

PLUGINLIB_EXPORT_CLASS(romeo::SickLmsDriverNodelet, nodelet::Nodelet)
