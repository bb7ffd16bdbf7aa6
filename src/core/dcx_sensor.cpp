#include "romeo/core/dcx_sensor.h"

#include <cmath>

#include "romeo/core/config_check.h"

namespace romeo
{

void DcxConfig::validate() const
{
  requireNonNegative("speed_noise", speed_noise);
  requireNonNegative("steering_noise", steering_noise);
  requirePositive("traction_ticks_per_meter", traction_ticks_per_meter);
  requirePositive("steering_ticks_per_radian", steering_ticks_per_radian);
}

DcxSensor::DcxSensor(const DcxConfig& config, const VehicleConfig& vehicle, std::uint64_t seed)
  : config_(config), wheelbase_(vehicle.wheelbase), rng_(seed)
{
}

DcxMeasurement DcxSensor::measure(const VehicleState& state, double dt)
{
  DcxMeasurement m;
  // The controller counts encoder edges; speed is the count difference over the period, so it is the
  // exact mean speed up to one count of quantisation, plus the electrical noise of the reading.
  m.traction_ticks = std::llround(state.distance * config_.traction_ticks_per_meter);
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
