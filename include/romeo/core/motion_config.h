// Everything the motion simulator needs, validated in one place.
#ifndef ROMEO_CORE_MOTION_CONFIG_H
#define ROMEO_CORE_MOTION_CONFIG_H

#include <cstdint>

#include "romeo/core/dcx_sensor.h"
#include "romeo/core/kinematics.h"
#include "romeo/core/twist_command.h"
#include "romeo/core/vehicle_config.h"

namespace romeo
{

/// Configuration of one simulated vehicle's motion and motor-controller data.
struct MotionConfig
{
  VehicleConfig vehicle;
  DcxConfig dcx;
  double step_period = 0.01;     ///< physics step (s): the heartbeat; ground_truth is published every step
  double control_period = 0.05;  ///< T_CONTROL (s): dcx and joint_states period, a multiple of step_period
  double cmd_timeout = 0.5;      ///< watchdog (s): speed reference -> 0 after this long without a command;
                                 ///< 0: none, the last reference stands (the seed's HAM)
  TwistAngular cmd_vel_angular = TwistAngular::YawRate;  ///< what cmd_vel's angular.z carries
  SeedPose initial_pose;         ///< seed frame: x, y (m), theta (rad from +Y, CCW)
  std::uint64_t seed = 0;        ///< seed of the DCX noise stream

  void validate() const;
  /// Physics steps per control period (control_period / step_period, an integer after validate()).
  int stepsPerControl() const;
};

}  // namespace romeo

#endif  // ROMEO_CORE_MOTION_CONFIG_H
