// The command inputs of whatever drives the vehicle's actuators, the simulator's physics or the real DCX
// controller: romeo/DriveCommand on `cmd` and geometry_msgs/Twist on `cmd_vel` (converted by the core's
// twistToDrive), both through one core CommandGuard (non-finite rejection, clamping to the vehicle's
// limits, the cmd_timeout watchdog) with per-instance throttled logs. One path, so the simulated and the
// real vehicle refuse and limit commands identically, and one guard, so the newest valid command from
// either topic is the one in force. A DriveCommand stamped in the future (at most kMaxScheduleAhead)
// takes effect at its stamp, the first time reference() is asked for a time at or after it, so a
// scripted sequence applies at exactly the same steps in every run; other commands (and every Twist,
// which has no stamp) take effect when they arrive.
#ifndef ROMEO_ROS_COMMAND_INPUT_H
#define ROMEO_ROS_COMMAND_INPUT_H

#include <deque>
#include <string>

#include <geometry_msgs/Twist.h>
#include <ros/ros.h>

#include "romeo/DriveCommand.h"
#include "romeo/core/command_guard.h"
#include "romeo/core/log_throttle.h"
#include "romeo/core/motion_config.h"

namespace romeo
{

/// Subscribes `cmd` (romeo/DriveCommand: speed m/s, curvature 1/m) and `cmd_vel` (geometry_msgs/Twist:
/// linear.x m/s, angular.z rad/s or rad per motion.cmd_vel_angular) on nh.
class CommandInput
{
public:
  /// motion validated (limits, cmd_timeout >= 0, cmd_vel_angular); log_name prefixes the log lines.
  CommandInput(ros::NodeHandle nh, const MotionConfig& motion, const std::string& log_name);

  /// The guarded reference at time t (s of ROS time); warns once each time the watchdog trips.
  DriveReference reference(double t);
  bool timedOut(double t) const { return guard_.timedOut(t); }

private:
  void cmdCb(const DriveCommand::ConstPtr& msg);
  void cmdVelCb(const geometry_msgs::Twist::ConstPtr& msg);
  /// Now in ROS time: the in-process clock's exact time when there is one.
  ros::Time now() const;
  /// Offers (speed, curvature) to the guard at time t; `source` names the topic in the logs.
  void apply(double t, double speed, double curvature, const char* source);

  VehicleConfig vehicle_;
  CommandGuard guard_;
  double cmd_timeout_;
  TwistAngular cmd_vel_angular_;
  std::string log_name_;
  bool was_timed_out_ = true;
  unsigned logged_ignored_ = 0;  ///< TwistField bits named in the current throttle period
  LogThrottle rejected_log_{ 1.0 }, clamped_log_{ 1.0 }, refused_log_{ 1.0 };
  LogThrottle twist_rejected_log_{ 1.0 }, twist_ignored_log_{ 5.0 }, twist_spin_log_{ 5.0 }, twist_limited_log_{ 1.0 };
  std::deque<DriveCommand::ConstPtr> scheduled_;  ///< future-stamped commands, by stamp
  ros::Subscriber sub_, twist_sub_;
};

}  // namespace romeo

#endif  // ROMEO_ROS_COMMAND_INPUT_H
