// romeo/GroundTruthTf: simulation-only map -> odom so rviz shows the true pose (see ground_truth_tf.h).
#include <memory>

#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include "romeo/nodelets/start_resettable.h"
#include "romeo/ros/common/manager_context.h"
#include "romeo/ros/sim/ground_truth_tf.h"
#include "romeo/ros/common/params.h"

namespace romeo
{

class GroundTruthTfNodelet : public nodelet::Nodelet
{
  void onInit() override
  {
    reset_ = startResettable(getName(), impl_, managerContext(), [this] {
      const ros::NodeHandle& pnh = getPrivateNodeHandle();
      int robot_id = 0;
      readParam(pnh, "robot_id", robot_id);
      return std::make_unique<GroundTruthTf>(getNodeHandle(), managerContext(), robot_id, RobotFrames::read(pnh).world, getName());
    });
  }
  std::unique_ptr<GroundTruthTf> impl_;
  ResetRegistration reset_;  // after impl_: goes first
};

}  // namespace romeo

PLUGINLIB_EXPORT_CLASS(romeo::GroundTruthTfNodelet, nodelet::Nodelet)
