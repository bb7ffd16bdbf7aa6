// romeo/DcxDriver: the DCX motion controller over its line protocol (dcx_driver.h).
#include <memory>
#include <string>

#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include "romeo/nodelets/start_component.h"
#include "romeo/ros/hw/dcx_driver.h"

namespace romeo
{

class DcxDriverNodelet : public nodelet::Nodelet
{
  void onInit() override
  {
    startComponent(getName(), impl_, [this] {
      const ros::NodeHandle& pnh = getPrivateNodeHandle();
      return std::make_unique<DcxDriver>(getNodeHandle(), readDcxDriverConfig(pnh), RobotFrames::read(pnh),
                                         getName());
    });
  }
  std::unique_ptr<DcxDriver> impl_;
};

}  // namespace romeo

PLUGINLIB_EXPORT_CLASS(romeo::DcxDriverNodelet, nodelet::Nodelet)
