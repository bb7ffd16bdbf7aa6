// Vehicle parameters of the seed's dynamic model. Defaults are ROMEO-4R-class assumptions (docs/reference.md,
// "Vehicle": published figures were not found). SI units; angles in radians.
#ifndef ROMEO_CORE_VEHICLE_CONFIG_H
#define ROMEO_CORE_VEHICLE_CONFIG_H

#include <cmath>

namespace romeo
{

/// Geometry, limits and actuator lags of one vehicle.
struct VehicleConfig
{
  double wheelbase = 1.65;                      ///< D (m): gamma = tan(alpha) / D
  double track = 1.20;                          ///< distance between left and right wheels (m)
  double wheel_radius = 0.28;                   ///< m
  double min_speed = -1.0;                      ///< speed reference lower limit (m/s, negative = reverse)
  double max_speed = 5.0;                       ///< speed reference upper limit (m/s)
  double max_steering_angle = 30.0 * M_PI / 180.0;  ///< alpha_max (rad); |gamma| <= tan(alpha_max)/D
  double speed_time_constant = 1.0;             ///< T_v (s)
  double curvature_time_constant = 0.4;         ///< T_gamma (s)
  bool rate_limits = false;                     ///< apply the three limits below to the references
  double max_acceleration = 1.0;                ///< m/s^2, while |speed reference| grows
  double max_deceleration = 2.0;                ///< m/s^2, while |speed reference| shrinks
  double max_steering_rate = 0.35;              ///< rad/s of the steering-angle reference

  /// gamma_max = tan(alpha_max) / D (1/m).
  double maxCurvature() const { return std::tan(max_steering_angle) / wheelbase; }
  /// Throws ConfigError naming the first parameter that makes no sense.
  void validate() const;
};

}  // namespace romeo

#endif  // ROMEO_CORE_VEHICLE_CONFIG_H
