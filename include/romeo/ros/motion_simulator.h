// ROS side of the seed's control thread: every control_period it takes the guarded reference, steps
// the vehicle model, and publishes the DCX data, the true pose and the joint states.
// Topics (relative to the robot's namespace): cmd (in), dcx, ground_truth, joint_states (out).
#ifndef ROMEO_ROS_MOTION_SIMULATOR_H
#define ROMEO_ROS_MOTION_SIMULATOR_H

#include <memory>
#include <string>

#include <ros/ros.h>

#include "romeo/DriveCommand.h"
#include "romeo/core/ackermann.h"
#include "romeo/core/command_guard.h"
#include "romeo/core/dcx_sensor.h"
#include "romeo/core/motion_config.h"
#include "romeo/core/vehicle_model.h"
#include "romeo/ros/params.h"

namespace romeo
{

/// Reads every motion parameter (with defaults) from the private node handle; validates it.
MotionConfig readMotionConfig(const ros::NodeHandle& private_nh);

/// Owns the model, the command guard and the DCX sensor of one vehicle.
class MotionSimulator
{
public:
  /// nh: the robot's namespace (topics); config validated; frames from RobotFrames::read.
  MotionSimulator(ros::NodeHandle nh, const MotionConfig& config, const RobotFrames& frames,
                  const std::string& log_name);

private:
  void cmdCb(const DriveCommand::ConstPtr& msg);
  void timerCb(const ros::TimerEvent& event);
  void publish(const ros::Time& stamp, const DcxMeasurement& dcx);

  MotionConfig config_;
  RobotFrames frames_;
  std::string log_name_;
  VehicleModel model_;
  CommandGuard guard_;
  DcxSensor dcx_sensor_;
  WheelSpin wheel_spin_;
  bool was_timed_out_ = true;

  ros::Subscriber cmd_sub_;
  ros::Publisher dcx_pub_, truth_pub_, joints_pub_;
  ros::Timer timer_;
};

}  // namespace romeo

#endif  // ROMEO_ROS_MOTION_SIMULATOR_H
