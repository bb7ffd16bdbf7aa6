// The DCX motion controller's measurements as the simulator produces them: quantised encoder counts
// and the speed, steering angle and curvature the controller derives from them, with seeded noise.
#ifndef ROMEO_CORE_DCX_SENSOR_H
#define ROMEO_CORE_DCX_SENSOR_H

#include <cstdint>
#include <string>

#include "romeo/core/random.h"
#include "romeo/core/vehicle_config.h"
#include "romeo/core/vehicle_model.h"

namespace romeo
{

/// Where the traction encoder measures the vehicle's travel. The seed warns that a wheel's speed is
/// not the centre's: on a curve the rear wheels run at v (1 -+ gamma track / 2), left and right.
enum class DcxSpeedPoint
{
  Centre,    ///< the middle of the rear axle (the reference point): the vehicle's own speed v
  RearLeft,  ///< the rear left wheel: v (1 - gamma track / 2)
  RearRight  ///< the rear right wheel: v (1 + gamma track / 2)
};

/// "centre", "rear_left" or "rear_right"; anything else throws ConfigError naming param.
DcxSpeedPoint dcxSpeedPointFromName(const std::string& name, const std::string& param = "dcx_speed_at");
std::string dcxSpeedPointName(DcxSpeedPoint point);

/// Noise and resolution of the DCX measurements. Defaults are assumptions (no DCX data sheet).
struct DcxConfig
{
  double speed_noise = 0.01;                 ///< sigma of the measured speed (m/s)
  double steering_noise = 0.001;             ///< sigma of the steering angle before quantisation (rad)
  double traction_ticks_per_meter = 10000.0; ///< traction encoder counts per metre of rear-axle travel
  double steering_ticks_per_radian = 2000.0; ///< steering encoder counts per radian of steering angle
  DcxSpeedPoint speed_at = DcxSpeedPoint::Centre;  ///< where the traction encoder (speed, ticks) measures

  void validate() const;
};

/// One DCX sample. Speed is the mean over the last sample period, taken from the encoder (at
/// DcxConfig::speed_at).
struct DcxMeasurement
{
  double speed = 0.0;           ///< m/s, + forward
  double curvature = 0.0;       ///< 1/m, + left; tan(steering_angle) / D
  double steering_angle = 0.0;  ///< rad, + left, of the equivalent central front wheel
  std::int64_t traction_ticks = 0;  ///< cumulative, of the travel at DcxConfig::speed_at
  std::int32_t steering_ticks = 0;
};

/// Turns true vehicle states into DCX measurements.
class DcxSensor
{
public:
  /// Both configs must have passed validate(); seed fixes the noise sequence.
  DcxSensor(const DcxConfig& config, const VehicleConfig& vehicle, std::uint64_t seed);

  /// Measures the state reached after a step of dt seconds (dt > 0).
  DcxMeasurement measure(const VehicleState& state, double dt);

private:
  DcxConfig config_;
  double wheelbase_;
  double encoder_offset_;  ///< m to the left of the reference point of what the traction encoder measures
  Rng rng_;
  std::int64_t last_ticks_ = 0;
};

}  // namespace romeo

#endif  // ROMEO_CORE_DCX_SENSOR_H
