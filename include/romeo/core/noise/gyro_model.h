// Single-axis (yaw, z up) fibre-optic gyro error model, KVH DSP-3000 class. ROS-free and
// deterministic: samples fall due from the caller's simulated stamps; randomness from one seed.
//
// Model (rates in rad/s, REP-103: positive counter-clockwise about z up):
//   ω_meas = sat((1 + s)·ω_true + b_turnon + b_GM(t) + ω_earth·sin(lat) + w),  w ~ N(0, N²/dt)
// with N the angle random walk in rad/√s, dt the sample period, s the scale-factor error and sat()
// a clamp to ±range.
//
// Bias instability. b_GM is a first-order Gauss-Markov process with correlation time τ_c
// (bias_tau_s, default 100 s) and steady-state σ_GM = B / 0.6174, B = bias_instability_deg_h.
// The Allan deviation of such a process peaks at 0.6174·σ_GM at an averaging time of 1.8926·τ_c, so
// the "bias-instability floor" of this model is: the Allan deviation of the rate with white noise
// off, at T = 1.8926·τ_c (its maximum), equals B. With the default ARW added, the full Allan curve
// stays within ±5 % of B from about 30 s to 300 s, which is the flat floor a datasheet quotes. (If
// your B follows IEEE Std 952's flicker convention, floor = 0.664·B, configure 0.664·B.)
#ifndef ROMEO_CORE_NOISE_GYRO_MODEL_H
#define ROMEO_CORE_NOISE_GYRO_MODEL_H

#include "romeo/core/noise/gauss_markov.h"
#include "romeo/core/time/sample_clock.h"
#include "romeo/core/common/random.h"

#include <cstdint>
#include <optional>
#include <vector>

namespace romeo
{

/// Every parameter of the gyro model; field names are the ROS parameter names. Datasheet units.
struct GyroConfig
{
  double rate_hz = 50.0;                  ///< output rate, Hz (the DSP-3000 runs at up to ~100 Hz)
  double arw_deg_rt_h = 0.0667;           ///< angle random walk N, °/√h; 0 turns white noise off
  double bias_instability_deg_h = 1.0;    ///< Allan-deviation floor B, °/h (see above); 0 = off
  double bias_tau_s = 100.0;              ///< Gauss-Markov correlation time τ_c of the bias, s
  /// Turn-on bias 1σ, °/h, drawn once at construction. Default: the ±20 °/h spec read as 3σ.
  double turn_on_bias_sigma_deg_h = 20.0 / 3.0;
  std::optional<double> turn_on_bias_deg_h;  ///< fixed turn-on bias, °/h; overrides the draw
  double scale_factor_ppm = 500.0;        ///< scale-factor error s, ppm (parts per million)
  bool earth_rate = true;                 ///< add ω_earth·sin(lat) as a real gyro at rest reads it
  double latitude_deg = 37.41;            ///< latitude for the Earth rate, degrees (the datum's)
  double range_dps = 375.0;               ///< input range, °/s: outputs saturate at ±range_dps
  std::uint64_t seed = 0;                 ///< base seed of every random stream of this model

  /// Throws ConfigError naming the first offending parameter.
  void validate() const;
};

/// One gyro output sample.
struct GyroSample
{
  double stamp = 0.0;      ///< sample epoch, s of simulation time
  double rate_z = 0.0;     ///< measured yaw rate, rad/s
  double variance = 0.0;   ///< angular_velocity.z covariance to publish, (rad/s)², see variance()
  bool saturated = false;  ///< the output was clamped at ±range
};

/// The gyro. Construct, then call update() at every simulator step.
class GyroModel
{
public:
  /// Max of the Gauss-Markov Allan deviation over averaging time, as a fraction of σ_GM.
  static constexpr double kGmAllanPeak = 0.6173643;
  /// Averaging time of that maximum, in units of τ_c.
  static constexpr double kGmAllanPeakTau = 1.8926;

  /// Validates the config (ConfigError) and draws the turn-on bias unless it is fixed.
  explicit GyroModel(const GyroConfig& config);

  /// Feeds the true yaw rate (rad/s, finite) at sim time `stamp` (s, non-decreasing, any dt;
  /// std::invalid_argument otherwise). Returns the
  /// samples whose epochs k/rate_hz fall in (previous stamp, stamp], oldest first; the truth at
  /// each epoch is interpolated linearly between calls. A sim step longer than the gyro period
  /// gives several samples per call.
  std::vector<GyroSample> update(double stamp, double true_rate_z);

  /// Published variance, (rad/s)²: N²/dt + σ_GM², the per-sample random error about the slowly
  /// known terms. The turn-on bias (constant per run, zeroed by the `Z` command on the real unit)
  /// and the deterministic Earth rate are left out.
  double variance() const;
  /// White noise 1σ per sample, N/√dt, rad/s.
  double whiteSigma() const { return white_sigma_; }
  /// Steady-state σ_GM of the bias instability, rad/s.
  double biasSigma() const { return bias_.sigma(); }
  /// Current Gauss-Markov bias b_GM, rad/s.
  double bias() const { return bias_.value(); }
  /// Turn-on bias of this run, rad/s.
  double turnOnBias() const { return turn_on_bias_; }
  /// Earth-rate term ω_earth·sin(lat), rad/s (0 when disabled).
  double earthRate() const { return earth_rate_; }
  /// Saturation limit, rad/s.
  double range() const { return range_; }
  /// Sample period, s.
  double period() const { return clock_.period(); }
  /// The validated configuration.
  const GyroConfig& config() const { return config_; }

private:
  // The model equation at one epoch with the current bias and a fresh white-noise draw.
  GyroSample measure(double stamp, double true_rate_z);

  GyroConfig config_;
  SampleClock clock_;
  Rng bias_rng_;
  Rng white_rng_;
  GaussMarkov bias_;
  double white_sigma_;
  double turn_on_bias_;
  double earth_rate_;
  double range_;
  double scale_;
  double last_rate_ = 0.0;
  bool have_epoch_ = false;
  double last_epoch_ = 0.0;
  std::vector<double> due_;  // scratch
};

/// Degrees per hour → rad/s.
double degPerHourToRadPerSec(double deg_h);
/// °/√h → rad/√s (an angle random walk).
double degPerRootHourToRadPerRootSec(double deg_rt_h);

}  // namespace romeo

#endif  // ROMEO_CORE_NOISE_GYRO_MODEL_H
