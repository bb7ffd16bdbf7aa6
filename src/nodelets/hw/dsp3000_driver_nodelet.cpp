// romeo/Dsp3000GyroDriver: a KVH DSP-3000 gyro on a serial port (dsp3000_driver.h).
#include <memory>
#include <string>

#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include "romeo/nodelets/start_component.h"
#include "romeo/ros/hw/dsp3000_driver.h"

namespace romeo
{

class Dsp3000GyroDriverNodelet : public nodelet::Nodelet
{
  void onInit() override
  {
    startComponent(getName(), impl_, [this] {
      const ros::NodeHandle& pnh = getPrivateNodeHandle();
      return std::make_unique<Dsp3000Driver>(getNodeHandle(), readDsp3000DriverConfig(pnh), RobotFrames::read(pnh),
                                             getName());
    });
  }
  std::unique_ptr<Dsp3000Driver> impl_;
};

}  // namespace romeo

PLUGINLIB_EXPORT_CLASS(romeo::Dsp3000GyroDriverNodelet, nodelet::Nodelet)
