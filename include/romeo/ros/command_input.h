// The `cmd` input of whatever drives the vehicle's actuators, the simulator's physics or the real DCX
// controller: DriveCommand messages through the core CommandGuard (non-finite rejection, clamping to
// the vehicle's limits, the cmd_timeout watchdog) with per-instance throttled logs. One path, so the
// simulated and the real vehicle refuse and limit commands identically. A command stamped in the future
// (at most kMaxScheduleAhead) takes effect at its stamp, the first time reference() is asked for a time at
// or after it, so a scripted sequence applies at exactly the same steps in every run; other commands take
// effect when they arrive.
#ifndef ROMEO_ROS_COMMAND_INPUT_H
#define ROMEO_ROS_COMMAND_INPUT_H

#include <deque>
#include <string>

#include <ros/ros.h>

#include "romeo/DriveCommand.h"
#include "romeo/core/command_guard.h"
#include "romeo/core/log_throttle.h"

namespace romeo
{

/// Subscribes `cmd` (romeo/DriveCommand: speed m/s, curvature 1/m) on nh.
class CommandInput
{
public:
  /// vehicle validated; cmd_timeout (s) > 0; log_name prefixes the log lines.
  CommandInput(ros::NodeHandle nh, const VehicleConfig& vehicle, double cmd_timeout, const std::string& log_name);

  /// The guarded reference at time t (s of ROS time); warns once each time the watchdog trips.
  DriveReference reference(double t);
  bool timedOut(double t) const { return guard_.timedOut(t); }

private:
  void cmdCb(const DriveCommand::ConstPtr& msg);
  void apply(double t, const DriveCommand& cmd);

  CommandGuard guard_;
  double cmd_timeout_;
  std::string log_name_;
  bool was_timed_out_ = true;
  LogThrottle rejected_log_{ 1.0 }, clamped_log_{ 1.0 }, refused_log_{ 1.0 };
  std::deque<DriveCommand::ConstPtr> scheduled_;  ///< future-stamped commands, by stamp
  ros::Subscriber sub_;
};

}  // namespace romeo

#endif  // ROMEO_ROS_COMMAND_INPUT_H
