#include "romeo/ros/display/teleop.h"

#include "romeo/DriveCommand.h"
#include "romeo/core/common/config_check.h"
#include "romeo/core/vehicle/vehicle_config.h"
#include "romeo/ros/common/params.h"

namespace romeo
{

std::string teleopRobotNamespace(const ros::NodeHandle& pnh)
{
  if (pnh.hasParam("robot_id"))
  {
    int id = -1;
    readParam(pnh, "robot_id", id);
    if (id < 0)
      throw ConfigError(pnh.resolveName("robot_id"), "must be a non-negative integer");
    return "/romeo" + std::to_string(id);
  }
  const std::string ns = ros::this_node::getNamespace();
  // Run from a plain shell (`rosrun romeo teleop`) the node sits in "/": drive the default vehicle.
  return ns == "/" || ns.empty() ? "/romeo1" : ns;
}

TeleopConfig readTeleopConfig(const ros::NodeHandle& robot_nh, const ros::NodeHandle& pnh)
{
  std::string motion_ns = "motion";
  readParam(pnh, "motion_ns", motion_ns);
  const ros::NodeHandle motion(robot_nh, motion_ns);
  // The vehicle clamps references to its own limits anyway; reading them keeps the keys honest.
  VehicleConfig vehicle;
  readParam(motion, "min_speed", vehicle.min_speed);
  readParam(motion, "max_speed", vehicle.max_speed);
  readParam(motion, "max_steering_angle", vehicle.max_steering_angle);
  readParam(motion, "wheelbase", vehicle.wheelbase);
  vehicle.validate();
  TeleopConfig c;
  c.min_speed = vehicle.min_speed;
  c.max_speed = vehicle.max_speed;
  c.max_curvature = vehicle.maxCurvature();
  readParam(pnh, "speed_step", c.speed_step);
  readParam(pnh, "curvature_step", c.curvature_step);
  readParam(pnh, "rate", c.rate);
  c.validate();
  return c;
}

TeleopPublisher::TeleopPublisher(ros::NodeHandle robot_nh, double rate)
{
  pub_ = robot_nh.advertise<romeo::DriveCommand>("cmd", 10);
  timer_ = robot_nh.createTimer(ros::Duration(1.0 / rate), &TeleopPublisher::timerCb, this);
}

void TeleopPublisher::set(const TeleopCommand& command)
{
  std::lock_guard<std::mutex> lock(mutex_);
  command_ = command;
}

void TeleopPublisher::publishNow()
{
  romeo::DriveCommand::Ptr msg(new romeo::DriveCommand);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    msg->speed = command_.speed;
    msg->curvature = command_.curvature;
  }
  msg->header.stamp = ros::Time::now();
  pub_.publish(msg);
}

void TeleopPublisher::timerCb(const ros::TimerEvent&)
{
  publishNow();
}

}  // namespace romeo
