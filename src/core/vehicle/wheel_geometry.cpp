#include "romeo/core/vehicle/wheel_geometry.h"

#include <cmath>

#include "romeo/core/vehicle/kinematics.h"

namespace romeo
{

SteeringAngles wheelSteeringAngles(const VehicleConfig& vehicle, double curvature)
{
  const double half = 0.5 * vehicle.track * curvature;
  const double dg = vehicle.wheelbase * curvature;
  // atan2 keeps the sign right when the centre of rotation falls between the wheels.
  return SteeringAngles{ std::atan2(dg, 1.0 - half), std::atan2(dg, 1.0 + half) };
}

void WheelSpin::advance(const VehicleConfig& vehicle, double ds, double curvature)
{
  // Each wheel's path length is the reference point's scaled by its distance to the centre of
  // rotation over 1/gamma.
  const double half = 0.5 * vehicle.track * curvature;
  const double dg = vehicle.wheelbase * curvature;
  const double k = ds / vehicle.wheel_radius;
  rear_left = wrapAngle(rear_left + k * (1.0 - half));
  rear_right = wrapAngle(rear_right + k * (1.0 + half));
  front_left = wrapAngle(front_left + k * std::hypot(1.0 - half, dg));
  front_right = wrapAngle(front_right + k * std::hypot(1.0 + half, dg));
}

}  // namespace romeo
