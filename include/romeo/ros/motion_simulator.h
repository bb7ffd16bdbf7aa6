// ROS side of the seed's control thread. Every step_period (the simulation's heartbeat) it steps the
// vehicle model with the guarded reference and publishes the true pose; every control_period it
// publishes the DCX data and the joint states. Sensor simulators take their timing from the
// ground_truth stamps, so the whole vehicle follows this one clock.
// Topics (relative to the robot's namespace): cmd (in), dcx, ground_truth, joint_states (out).
// A command stamped in the future (at most kMaxScheduleAhead) takes effect at the first step at or after
// its stamp, so a scripted sequence replays at exactly the same steps; other commands take effect at
// the next step.
#ifndef ROMEO_ROS_MOTION_SIMULATOR_H
#define ROMEO_ROS_MOTION_SIMULATOR_H

#include <deque>
#include <memory>
#include <string>

#include <ros/ros.h>

#include "romeo/DriveCommand.h"
#include "romeo/core/ackermann.h"
#include "romeo/core/command_guard.h"
#include "romeo/core/dcx_sensor.h"
#include "romeo/core/motion_config.h"
#include "romeo/core/vehicle_model.h"
#include "romeo/ros/barrier_member.h"
#include "romeo/ros/params.h"
#include "romeo/ros/urdf_mount.h"

namespace romeo
{

/// Reads every motion parameter (with defaults) from the private node handle; validates it.
MotionConfig readMotionConfig(const ros::NodeHandle& private_nh);

/// Owns the model, the command guard and the DCX sensor of one vehicle.
class MotionSimulator
{
public:
  /// nh: the robot's namespace (topics); config validated; frames from RobotFrames::read.
  /// robot_id and body: how the other vehicles' sensors in this manager see this one.
  MotionSimulator(ros::NodeHandle nh, const MotionConfig& config, const RobotFrames& frames,
                  const std::string& log_name, int robot_id, const BodyBox& body);
  ~MotionSimulator();

private:
  void cmdCb(const DriveCommand::ConstPtr& msg);
  void apply(double t, const DriveCommand& cmd);
  void timerCb(const ros::TimerEvent& event);
  /// One physics step ending at stamp, then the outputs.
  void step(const ros::Time& stamp);
  void publishControl(const ros::Time& stamp, const DcxMeasurement& dcx);
  void publishTruth(const ros::Time& stamp);
  void postTruth(const ros::Time& stamp);

  MotionConfig config_;
  RobotFrames frames_;
  std::string log_name_;
  VehicleModel model_;
  CommandGuard guard_;
  DcxSensor dcx_sensor_;
  WheelSpin wheel_spin_;
  bool was_timed_out_ = true;
  int steps_since_control_ = 0;
  std::deque<DriveCommand::ConstPtr> scheduled_;  ///< future-stamped commands, by stamp
  BarrierMember barrier_;

  ros::Subscriber cmd_sub_;
  ros::Publisher dcx_pub_, truth_pub_, joints_pub_;
  ros::Timer timer_;
  ros::CallbackQueueInterface* queue_;
  int body_;  ///< handle in the FleetRegistry
};

}  // namespace romeo

#endif  // ROMEO_ROS_MOTION_SIMULATOR_H
