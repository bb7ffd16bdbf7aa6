// romeo/JointTf: the robot's link frames from joint_states, in the manager (joint_tf.h).
#include <memory>
#include <stdexcept>
#include <string>

#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include "romeo/nodelets/start_resettable.h"
#include "romeo/ros/common/manager_context.h"
#include "romeo/ros/common/joint_tf.h"

namespace romeo
{

class JointTfNodelet : public nodelet::Nodelet
{
  void onInit() override
  {
    reset_ = startResettable(getName(), impl_, managerContext(), [this] {
      const ros::NodeHandle& pnh = getPrivateNodeHandle();
      std::string key, xml;
      if (!pnh.searchParam("robot_description", key) || !pnh.getParam(key, xml))
        throw std::runtime_error("no robot_description parameter above " + pnh.getNamespace());
      return std::make_unique<JointTf>(getNodeHandle(), xml, RobotFrames::read(pnh));
    });
  }
  std::unique_ptr<JointTf> impl_;
  ResetRegistration reset_;  // after impl_: goes first
};

}  // namespace romeo

PLUGINLIB_EXPORT_CLASS(romeo::JointTfNodelet, nodelet::Nodelet)
