#include "romeo/ros/control/set_pose_service.h"

namespace romeo
{

SetPoseService::SetPoseService(ros::NodeHandle nh, PendingTeleport& pending, const std::string& log_name)
  : pending_(pending), log_name_(log_name), srv_(TakenOverService::advertise(nh, "set_pose", &SetPoseService::setPoseCb, this))
{
}

bool SetPoseService::setPoseCb(SetPose::Request& req, SetPose::Response& res)
{
  const TeleportRequest r{ req.x, req.y, req.yaw };
  const std::string problem = teleportProblem(r);
  if (!problem.empty())
  {
    res.message = problem + ": the vehicle stays where it is";
    ROS_WARN("[%s] set_pose: %s", log_name_.c_str(), res.message.c_str());
    return true;
  }
  pending_.ask(r);
  res.success = true;
  res.message = "taken by the next step";
  ROS_INFO("[%s] set_pose: x %.3f m, y %.3f m, yaw %.4f rad, at rest, from the next step", log_name_.c_str(), req.x,
           req.y, req.yaw);
  return true;
}

}  // namespace romeo
