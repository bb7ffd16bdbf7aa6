// geometry_msgs/Twist commands (`cmd_vel`), ROS-free: the rule that turns a body velocity, as move_base,
// teb_local_planner, rqt_robot_steering or teleop_twist_keyboard publish it, into the seed's drive
// reference (speed v in m/s, curvature gamma in 1/m). The result then goes through the same
// CommandGuard as a DriveCommand (limits, watchdog). README, "Use it with your stack", states the rule.
#ifndef ROMEO_CORE_TWIST_COMMAND_H
#define ROMEO_CORE_TWIST_COMMAND_H

#include <string>

#include "romeo/core/vehicle_config.h"
#include "romeo/core/vehicle_model.h"

namespace romeo
{

/// What `cmd_vel`'s angular.z carries.
enum class TwistAngular
{
  YawRate,       ///< rad/s, REP-103 (the ROS convention): gamma = angular.z / linear.x
  SteeringAngle  ///< rad of the equivalent central front wheel (teb_local_planner's
                 ///< cmd_angle_instead_rotvel): gamma = tan(angular.z) / D
};

/// "yaw_rate" or "steering_angle"; anything else throws ConfigError naming param.
TwistAngular twistAngularFromName(const std::string& name, const std::string& param = "cmd_vel_angular");
std::string twistAngularName(TwistAngular angular);

/// The six fields of a geometry_msgs/Twist, in base_link's axes (x forward, y left, z up).
struct Twist
{
  double linear_x = 0.0, linear_y = 0.0, linear_z = 0.0;     ///< m/s
  double angular_x = 0.0, angular_y = 0.0, angular_z = 0.0;  ///< rad/s (angular_z: see TwistAngular)
};

/// Twist fields an Ackermann vehicle on the ground cannot honour (bits of TwistCommand::ignored).
enum TwistField : unsigned
{
  kTwistLinearY = 1u,
  kTwistLinearZ = 2u,
  kTwistAngularX = 4u,
  kTwistAngularY = 8u
};
/// Their names for a log line, e.g. "linear.y, angular.x"; empty for 0.
std::string twistFieldNames(unsigned mask);

/// Magnitude below which a field we cannot honour counts as zero (a planner's rounding dust), and an
/// angular.z at standstill is no request to turn (m/s or rad/s).
constexpr double kTwistDust = 1e-6;

/// A Twist turned into a drive reference, and what was made of its fields.
struct TwistCommand
{
  bool finite = true;               ///< false: a field is NaN or Inf; the Twist is rejected, nothing below applies
  DriveReference reference;         ///< speed = linear.x (the guard limits it); |curvature| <= the vehicle's limit
  bool curvature_held = false;      ///< yaw-rate mode, linear.x exactly 0: the held curvature was kept
  bool turn_in_place = false;       ///< ...and |angular.z| > kTwistDust: a turn in place, which a car cannot do
  bool curvature_limited = false;   ///< the asked curvature (or steering angle) was beyond the vehicle's limit
  double asked_curvature = 0.0;     ///< 1/m before limiting (may be +-Inf when linear.x is tiny); for logs
  unsigned ignored = 0;             ///< TwistField bits of non-zero fields that were left out
};

/// The rule. Yaw-rate mode: speed = linear.x and curvature = angular.z / linear.x, so the vehicle's yaw
/// rate v * gamma is angular.z whatever the direction of travel (reversing with angular.z > 0 steers
/// right: the nose still swings left); |curvature| is limited to tan(max_steering_angle) / D, so a tiny
/// linear.x gives full lock in the asked sense, never an overflow; linear.x exactly 0 keeps
/// held_curvature (the reference in force: a stop holds the steering, and a car cannot turn in place).
/// Steering-angle mode: speed = linear.x, steering angle = angular.z limited to +-max_steering_angle,
/// curvature = tan(angle) / D, also at standstill. Other fields are ignored (flagged above kTwistDust);
/// a non-finite value in any field rejects the Twist. The vehicle config must have passed validate().
TwistCommand twistToDrive(const Twist& twist, TwistAngular angular, const VehicleConfig& vehicle,
                          double held_curvature);

}  // namespace romeo

#endif  // ROMEO_CORE_TWIST_COMMAND_H
