#include "romeo/core/twist_command.h"

#include <algorithm>
#include <cmath>

#include "romeo/core/config_check.h"

namespace romeo
{

TwistAngular twistAngularFromName(const std::string& name, const std::string& param)
{
  if (name == "yaw_rate")
    return TwistAngular::YawRate;
  if (name == "steering_angle")
    return TwistAngular::SteeringAngle;
  throw ConfigError(param, "must be 'yaw_rate' or 'steering_angle' (got '" + name + "')");
}

std::string twistAngularName(TwistAngular angular)
{
  return angular == TwistAngular::SteeringAngle ? "steering_angle" : "yaw_rate";
}

std::string twistFieldNames(unsigned mask)
{
  static const struct
  {
    unsigned bit;
    const char* name;
  } kFields[] = { { kTwistLinearY, "linear.y" },
                  { kTwistLinearZ, "linear.z" },
                  { kTwistAngularX, "angular.x" },
                  { kTwistAngularY, "angular.y" } };
  std::string names;
  for (const auto& f : kFields)
    if (mask & f.bit)
      names += (names.empty() ? "" : ", ") + std::string(f.name);
  return names;
}

TwistCommand twistToDrive(const Twist& t, TwistAngular angular, const VehicleConfig& vehicle, double held_curvature)
{
  TwistCommand c;
  // One garbage field makes the whole message garbage: a sender that fills linear.y with NaN cannot be
  // trusted with linear.x either. Like a NaN DriveCommand, it must not feed the watchdog.
  for (const double v : { t.linear_x, t.linear_y, t.linear_z, t.angular_x, t.angular_y, t.angular_z })
    if (!std::isfinite(v))
    {
      c.finite = false;
      return c;
    }
  // Sideways, vertical, roll and pitch rates: nothing on an Ackermann vehicle can follow them. They are
  // dropped rather than the message: the planar part is still the sender's intent.
  c.ignored = (std::fabs(t.linear_y) > kTwistDust ? kTwistLinearY : 0u) |
              (std::fabs(t.linear_z) > kTwistDust ? kTwistLinearZ : 0u) |
              (std::fabs(t.angular_x) > kTwistDust ? kTwistAngularX : 0u) |
              (std::fabs(t.angular_y) > kTwistDust ? kTwistAngularY : 0u);

  const double v = t.linear_x, w = t.angular_z;
  const double gamma_max = vehicle.maxCurvature();
  c.reference.speed = v;
  if (angular == TwistAngular::SteeringAngle)
  {
    // teb_local_planner sends the angle itself (0 at standstill): a steering angle means something at
    // any speed, so it applies as it comes, within the linkage's range.
    const double a_max = vehicle.max_steering_angle;
    const double a = std::clamp(w, -a_max, a_max);
    c.curvature_limited = a != w;
    c.asked_curvature = std::fabs(w) < 0.5 * M_PI ? std::tan(w) / vehicle.wheelbase : std::copysign(HUGE_VAL, w);
    c.reference.curvature = std::tan(a) / vehicle.wheelbase;  // at a_max exactly gamma_max, as the guard computes it
    return c;
  }
  if (v == 0.0)
  {
    // gamma = w / v has no value here: from v -> 0+ it tends to full lock one way, from v -> 0- the other.
    // Keep the steering in force, as a stop does (teleop's space, the watchdog): a planner that stops
    // at its goal sends (0, 0) and the wheels do not swing back and forth at every stop.
    c.curvature_held = true;
    c.turn_in_place = std::fabs(w) > kTwistDust;
    c.reference.curvature = held_curvature;
    return c;
  }
  // Compared before dividing, so a tiny v gives full lock, never Inf (which the guard would reject).
  c.asked_curvature = w / v;
  if (std::fabs(w) > gamma_max * std::fabs(v))
  {
    c.curvature_limited = true;
    c.reference.curvature = (w > 0.0) == (v > 0.0) ? gamma_max : -gamma_max;
  }
  else
    c.reference.curvature = w / v;
  return c;
}

}  // namespace romeo
