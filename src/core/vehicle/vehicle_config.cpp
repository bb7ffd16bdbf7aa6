#include "romeo/core/vehicle/vehicle_config.h"

#include "romeo/core/common/config_check.h"

namespace romeo
{

void VehicleConfig::validate() const
{
  requirePositive("wheelbase", wheelbase);
  requirePositive("track", track);
  requirePositive("wheel_radius", wheel_radius);
  requireFinite("min_speed", min_speed);
  requireFinite("max_speed", max_speed);
  if (min_speed > 0.0)
    throw ConfigError("min_speed", "must be <= 0 so the vehicle can stop");
  if (max_speed < 0.0)
    throw ConfigError("max_speed", "must be >= 0 so the vehicle can stop");
  if (!(max_speed > min_speed))
    throw ConfigError("max_speed", "must be greater than min_speed");
  // tan() explodes at 90 degrees; a real steering linkage stops well before.
  requireInRange("max_steering_angle", max_steering_angle, 1e-6, 80.0 * M_PI / 180.0);
  requirePositive("speed_time_constant", speed_time_constant);
  requirePositive("curvature_time_constant", curvature_time_constant);
  requirePositive("max_acceleration", max_acceleration);
  requirePositive("max_deceleration", max_deceleration);
  requirePositive("max_steering_rate", max_steering_rate);
}

}  // namespace romeo
