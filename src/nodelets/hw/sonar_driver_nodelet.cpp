// romeo/SonarDriver: the ultrasonic ring on a serial port (sonar_driver.h).
#include <memory>
#include <string>

#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include "romeo/nodelets/start_component.h"
#include "romeo/ros/hw/sonar_driver.h"

namespace romeo
{

class SonarDriverNodelet : public nodelet::Nodelet
{
  void onInit() override
  {
    startComponent(getName(), impl_, [this] {
      const ros::NodeHandle& pnh = getPrivateNodeHandle();
      return std::make_unique<SonarDriver>(getNodeHandle(), readSonarDriverConfig(pnh), RobotFrames::read(pnh),
                                           getName());
    });
  }
  std::unique_ptr<SonarDriver> impl_;
};

}  // namespace romeo

PLUGINLIB_EXPORT_CLASS(romeo::SonarDriverNodelet, nodelet::Nodelet)
