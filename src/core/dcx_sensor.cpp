#include "romeo/core/dcx_sensor.h"

#include <cmath>

#include "romeo/core/config_check.h"

namespace romeo
{

DcxSpeedPoint dcxSpeedPointFromName(const std::string& name, const std::string& param)
{
  if (name == "centre")
    return DcxSpeedPoint::Centre;
  if (name == "rear_left")
    return DcxSpeedPoint::RearLeft;
  if (name == "rear_right")
    return DcxSpeedPoint::RearRight;
  throw ConfigError(param, "must be 'centre', 'rear_left' or 'rear_right' (got '" + name + "')");
}

std::string dcxSpeedPointName(DcxSpeedPoint point)
{
  switch (point)
  {
    case DcxSpeedPoint::RearLeft: return "rear_left";
    case DcxSpeedPoint::RearRight: return "rear_right";
    case DcxSpeedPoint::Centre: break;
  }
  return "centre";
}

void DcxConfig::validate() const
{
  // Named as the ROS parameters are (dcx_*), so the error points at the line to fix.
  requireNonNegative("dcx_speed_noise", speed_noise);
  requireNonNegative("dcx_steering_noise", steering_noise);
  requirePositive("traction_ticks_per_meter", traction_ticks_per_meter);
  requirePositive("steering_ticks_per_radian", steering_ticks_per_radian);
}

DcxSensor::DcxSensor(const DcxConfig& config, const VehicleConfig& vehicle, std::uint64_t seed)
  : config_(config)
  , wheelbase_(vehicle.wheelbase)
  , encoder_offset_(config.speed_at == DcxSpeedPoint::RearLeft ?
                        0.5 * vehicle.track :
                        (config.speed_at == DcxSpeedPoint::RearRight ? -0.5 * vehicle.track : 0.0))
  , rng_(seed)
{
}

DcxMeasurement DcxSensor::measure(const VehicleState& state, double dt)
{
  DcxMeasurement m;
  // The controller counts encoder edges; speed is the count difference over the period, so it is the
  // exact mean speed up to one count of quantisation, plus the electrical noise of the reading.
  // A wheel at lateral offset y travels ds - y dtheta for every (ds, dtheta) of the reference point (no
  // slip), so its whole travel is distance - y * turned, however the curvature varied: v (1 - gamma y).
  const double travelled = state.distance - encoder_offset_ * state.turned;
  m.traction_ticks = std::llround(travelled * config_.traction_ticks_per_meter);
  const double counted = static_cast<double>(m.traction_ticks - last_ticks_) / config_.traction_ticks_per_meter;
  last_ticks_ = m.traction_ticks;
  m.speed = counted / dt + config_.speed_noise * standardNormal(rng_);

  const double alpha = std::atan(state.curvature * wheelbase_) + config_.steering_noise * standardNormal(rng_);
  m.steering_ticks = static_cast<std::int32_t>(std::lround(alpha * config_.steering_ticks_per_radian));
  m.steering_angle = m.steering_ticks / config_.steering_ticks_per_radian;
  m.curvature = std::tan(m.steering_angle) / wheelbase_;
  return m;
}

}  // namespace romeo
