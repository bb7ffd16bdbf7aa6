// romeo/CommandPlayer: a scripted command sequence onto `cmd` (command_player.h).
#include <memory>

#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include "romeo/nodelets/start_resettable.h"
#include "romeo/ros/common/manager_context.h"
#include "romeo/ros/sim/command_player.h"
#include "romeo/ros/common/params.h"

namespace romeo
{

class CommandPlayerNodelet : public nodelet::Nodelet
{
  void onInit() override
  {
    reset_ = startResettable(getName(), impl_, managerContext(), [this] {
      const ros::NodeHandle& pnh = getPrivateNodeHandle();
      int robot_id = 0;
      readParam(pnh, "robot_id", robot_id);
      return std::make_unique<CommandPlayer>(getNodeHandle(), managerContext(), readCommandScriptConfig(pnh), robot_id, getName());
    });
  }
  std::unique_ptr<CommandPlayer> impl_;
  ResetRegistration reset_;  // after impl_: goes first
};

}  // namespace romeo

PLUGINLIB_EXPORT_CLASS(romeo::CommandPlayerNodelet, nodelet::Nodelet)
