#include "romeo/core/noise/gyro_model.h"

#include "romeo/core/common/config_check.h"

#include <GeographicLib/Constants.hpp>
#include <GeographicLib/Math.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace romeo
{
namespace
{
// Separate streams: switching the white noise off (ARW = 0) must not change the bias sequence,
// which is what the bias-floor test relies on.
constexpr std::uint64_t kBiasStream = 0;
constexpr std::uint64_t kWhiteStream = 1;
constexpr std::uint64_t kTurnOnStream = 2;

const GyroConfig& validated(const GyroConfig& config)
{
  config.validate();
  return config;
}

double degToRad(double deg)
{
  return deg * GeographicLib::Math::pi() / 180.0;
}

double drawTurnOn(const GyroConfig& config)
{
  if (config.turn_on_bias_deg_h)
    return degPerHourToRadPerSec(*config.turn_on_bias_deg_h);
  Rng rng(deriveSeed(config.seed, kTurnOnStream));
  return degPerHourToRadPerSec(config.turn_on_bias_sigma_deg_h) * standardNormal(rng);
}
}  // namespace

double degPerHourToRadPerSec(double deg_h)
{
  return degToRad(deg_h) / 3600.0;
}

double degPerRootHourToRadPerRootSec(double deg_rt_h)
{
  // °/√h → °/√s divides by √3600 = 60.
  return degToRad(deg_rt_h) / 60.0;
}

void GyroConfig::validate() const
{
  requirePositive("rate_hz", rate_hz);
  requireNonNegative("arw_deg_rt_h", arw_deg_rt_h);
  requireNonNegative("bias_instability_deg_h", bias_instability_deg_h);
  requirePositive("bias_tau_s", bias_tau_s);
  requireNonNegative("turn_on_bias_sigma_deg_h", turn_on_bias_sigma_deg_h);
  if (turn_on_bias_deg_h)
    requireFinite("turn_on_bias_deg_h", *turn_on_bias_deg_h);
  // ±10 % is far beyond any real FOG (≤ 1500 ppm); more is a units mistake.
  requireInRange("scale_factor_ppm", scale_factor_ppm, -1.0e5, 1.0e5);
  requireInRange("latitude_deg", latitude_deg, -90.0, 90.0);
  requirePositive("range_dps", range_dps);
}

GyroModel::GyroModel(const GyroConfig& config)
  : config_(validated(config))
  , clock_(config_.rate_hz)
  , bias_rng_(deriveSeed(config_.seed, kBiasStream))
  , white_rng_(deriveSeed(config_.seed, kWhiteStream))
  , bias_(degPerHourToRadPerSec(config_.bias_instability_deg_h) / kGmAllanPeak, config_.bias_tau_s,
          GaussMarkovStart::kSteadyState, bias_rng_)
  // w ~ N(0, N²/dt): N in rad/√s, so σ_w = N·√rate.
  , white_sigma_(degPerRootHourToRadPerRootSec(config_.arw_deg_rt_h) * std::sqrt(config_.rate_hz))
  , turn_on_bias_(drawTurnOn(config_))
  , earth_rate_(config_.earth_rate ?
                    GeographicLib::Constants::WGS84_omega<double>() * std::sin(degToRad(config_.latitude_deg)) :
                    0.0)
  , range_(degToRad(config_.range_dps))
  , scale_(1.0 + config_.scale_factor_ppm * 1e-6)
{
}

std::vector<GyroSample> GyroModel::update(double stamp, double true_rate_z)
{
  if (!std::isfinite(true_rate_z))
    throw std::invalid_argument("GyroModel::update: true_rate_z must be finite");
  const bool first = !clock_.started();
  const double prev_stamp = first ? stamp : clock_.lastStamp();
  if (first)
    last_rate_ = true_rate_z;
  due_.clear();
  clock_.advance(stamp, due_);
  std::vector<GyroSample> samples;
  samples.reserve(due_.size());
  for (double t : due_)
  {
    if (have_epoch_)
      bias_.step(t - last_epoch_, bias_rng_);
    have_epoch_ = true;
    last_epoch_ = t;
    const double w = SampleClock::weight(t, prev_stamp, stamp);
    samples.push_back(measure(t, w == 1.0 ? true_rate_z : last_rate_ + w * (true_rate_z - last_rate_)));
  }
  last_rate_ = true_rate_z;
  return samples;
}

GyroSample GyroModel::measure(double stamp, double true_rate_z)
{
  GyroSample s;
  s.stamp = stamp;
  // ω_meas = sat((1 + s)·ω_true + b_turnon + b_GM + ω_earth·sin(lat) + w). No draw when ARW is off.
  const double white = white_sigma_ > 0.0 ? white_sigma_ * standardNormal(white_rng_) : 0.0;
  const double raw = scale_ * true_rate_z + turn_on_bias_ + bias_.value() + earth_rate_ + white;
  s.rate_z = std::clamp(raw, -range_, range_);
  s.saturated = s.rate_z != raw;
  s.variance = variance();
  return s;
}

double GyroModel::variance() const
{
  return white_sigma_ * white_sigma_ + bias_.sigma() * bias_.sigma();
}

}  // namespace romeo
