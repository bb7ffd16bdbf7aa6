// romeo/MotionSimulator: the original HAM's vehicle model and control thread (see motion_simulator.h).
#include <memory>

#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include "romeo/nodelets/start_resettable.h"
#include "romeo/ros/common/manager_context.h"
#include "romeo/ros/sim/motion_simulator.h"
#include "romeo/ros/common/urdf_mount.h"

namespace romeo
{

class MotionSimulatorNodelet : public nodelet::Nodelet
{
  void onInit() override
  {
    reset_ = startResettable(getName(), impl_, managerContext(), [this] {
      const ros::NodeHandle& pnh = getPrivateNodeHandle();
      int robot_id = 0;
      readParam(pnh, "robot_id", robot_id);
      const BodyBox body = readBodyBox(pnh, "base_link");
      CollisionSetup collision = readCollisionSetup(pnh);
      loadCollisionWorld(managerContext(), collision, body);  // before the simulator joins the lockstep
      return std::make_unique<MotionSimulator>(getNodeHandle(), managerContext(), readMotionConfig(pnh), RobotFrames::read(pnh), getName(),
                                               robot_id, body, readDiagnosticPeriod(pnh), collision);
    });
  }
  std::unique_ptr<MotionSimulator> impl_;
  ResetRegistration reset_;  // after impl_: goes first
};

}  // namespace romeo

PLUGINLIB_EXPORT_CLASS(romeo::MotionSimulatorNodelet, nodelet::Nodelet)
