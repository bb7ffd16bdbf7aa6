// The service set_pose (romeo/SetPose) of a simulated vehicle, in its namespace (docs/topics.md#run-time-control):
// a teleport to a pose in `map`, at rest, taken by the vehicle's next step. Simulation only.
#ifndef ROMEO_ROS_CONTROL_SET_POSE_SERVICE_H
#define ROMEO_ROS_CONTROL_SET_POSE_SERVICE_H

#include <string>

#include <ros/ros.h>

#include "romeo/SetPose.h"
#include "romeo/core/control/teleport.h"
#include "romeo/ros/common/taken_over_service.h"

namespace romeo
{

class SetPoseService
{
public:
  /// nh: the vehicle's namespace (its callbacks on the vehicle's queue); pending: the vehicle's (outlives this).
  SetPoseService(ros::NodeHandle nh, PendingTeleport& pending, const std::string& log_name);

private:
  bool setPoseCb(SetPose::Request& req, SetPose::Response& res);

  PendingTeleport& pending_;
  std::string log_name_;
  TakenOverService srv_;
};

}  // namespace romeo

#endif  // ROMEO_ROS_CONTROL_SET_POSE_SERVICE_H
