// romeo/Odometry: dead reckoning from dcx (and gyro), the same on the vehicle and in simulation.
#include <memory>

#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include "romeo/nodelets/start_resettable.h"
#include "romeo/ros/common/manager_context.h"
#include "romeo/ros/common/odometry_publisher.h"

namespace romeo
{

class OdometryNodelet : public nodelet::Nodelet
{
  void onInit() override
  {
    reset_ = startResettable(getName(), impl_, managerContext(), [this] {
      return std::make_unique<OdometryPublisher>(getNodeHandle(), readOdometryPublisherConfig(getPrivateNodeHandle()),
                                                 RobotFrames::read(getPrivateNodeHandle()), managerContext().barrier,
                                                 getName());
    });
  }
  std::unique_ptr<OdometryPublisher> impl_;
  ResetRegistration reset_;  // after impl_: goes first
};

}  // namespace romeo

PLUGINLIB_EXPORT_CLASS(romeo::OdometryNodelet, nodelet::Nodelet)
