// Ackermann geometry for display and joint states: the two front steering angles that share the
// instantaneous centre of rotation of the original HAM's single-track model, and the spin of each wheel.
#ifndef ROMEO_CORE_VEHICLE_WHEEL_GEOMETRY_H
#define ROMEO_CORE_VEHICLE_WHEEL_GEOMETRY_H

#include "romeo/core/vehicle/vehicle_config.h"

namespace romeo
{

/// Front wheel steering angles (rad, + left) for a curvature.
struct SteeringAngles
{
  double left = 0.0;
  double right = 0.0;
};

/// With the centre of rotation at 1/gamma to the left of the rear axle: tan(alpha_left) =
/// D gamma / (1 - gamma W/2) and tan(alpha_right) = D gamma / (1 + gamma W/2).
SteeringAngles wheelSteeringAngles(const VehicleConfig& vehicle, double curvature);

/// Accumulated spin angle of each wheel (rad, + rolling forward).
struct WheelSpin
{
  double front_left = 0.0;
  double front_right = 0.0;
  double rear_left = 0.0;
  double rear_right = 0.0;

  /// Adds the spin for a path length ds (m) of the reference point at curvature gamma (1/m).
  void advance(const VehicleConfig& vehicle, double ds, double curvature);
};

}  // namespace romeo

#endif  // ROMEO_CORE_VEHICLE_WHEEL_GEOMETRY_H
