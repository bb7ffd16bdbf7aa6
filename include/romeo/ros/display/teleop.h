// The ROS side of the keyboard teleop: which robot it drives, the limits it reads from that robot's
// motion parameters, and a publisher that repeats the current romeo/DriveCommand on `cmd` at a steady
// rate (the vehicle's watchdog stops it when commands stop coming).
#ifndef ROMEO_ROS_DISPLAY_TELEOP_H
#define ROMEO_ROS_DISPLAY_TELEOP_H

#include <mutex>
#include <string>

#include <ros/ros.h>

#include "romeo/core/display/teleop_keys.h"

namespace romeo
{

/// The robot namespace the teleop drives: "/romeo<robot_id>" when the private parameter robot_id is
/// set, else the node's namespace, else (the global namespace) "/romeo1", the default sim.launch
/// vehicle. Throws ConfigError on a negative or non-integer robot_id.
std::string teleopRobotNamespace(const ros::NodeHandle& private_nh);

/// Limits from the robot's motion parameters (<robot ns>/<motion_ns>/min_speed, max_speed,
/// max_steering_angle, wheelbase; each optional, the VehicleConfig defaults otherwise), steps and rate
/// from the private parameters speed_step, curvature_step, rate. Validated; ConfigError names the
/// parameter.
TeleopConfig readTeleopConfig(const ros::NodeHandle& robot_nh, const ros::NodeHandle& private_nh);

/// Publishes the current command on `cmd` every 1/rate s (a ros::Timer on the global queue).
class TeleopPublisher
{
public:
  TeleopPublisher(ros::NodeHandle robot_nh, double rate);
  /// Replaces the command; thread-safe (the timer runs on a spinner thread).
  void set(const TeleopCommand& command);
  /// Publishes the current command now (e.g. a last stop before exiting).
  void publishNow();
  /// Resolved name of the command topic, e.g. /romeo1/cmd.
  std::string topic() const { return pub_.getTopic(); }

private:
  void timerCb(const ros::TimerEvent&);

  std::mutex mutex_;
  TeleopCommand command_;
  ros::Publisher pub_;
  ros::Timer timer_;
};

}  // namespace romeo

#endif  // ROMEO_ROS_DISPLAY_TELEOP_H
