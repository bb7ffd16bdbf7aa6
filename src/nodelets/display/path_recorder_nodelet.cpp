// romeo/PathRecorder: display support, the vehicle's tracks as nav_msgs/Path (see path_recorder.h).
#include <memory>

#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include "romeo/nodelets/start_resettable.h"
#include "romeo/ros/common/manager_context.h"
#include "romeo/ros/display/path_recorder.h"

namespace romeo
{

class PathRecorderNodelet : public nodelet::Nodelet
{
  void onInit() override
  {
    reset_ = startResettable(getName(), impl_, managerContext(), [this] {
      return std::make_unique<PathRecorder>(getNodeHandle(), managerContext(), readPathRecorderConfig(getPrivateNodeHandle()));
    });
  }
  std::unique_ptr<PathRecorder> impl_;
  ResetRegistration reset_;  // after impl_: goes first
};

}  // namespace romeo

PLUGINLIB_EXPORT_CLASS(romeo::PathRecorderNodelet, nodelet::Nodelet)
