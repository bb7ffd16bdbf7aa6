#include "romeo/core/noise/gps_model.h"

#include "romeo/core/common/config_check.h"

#include <cmath>
#include <stdexcept>

namespace romeo
{
namespace
{
// Independent streams from the one `seed`, so enabling random outages does not change the noise.
constexpr std::uint64_t kNoiseStream = 0;
constexpr std::uint64_t kOutageStream = 1;

const GpsConfig& validated(const GpsConfig& config)
{
  config.validate();
  return config;
}

void checkOverride(const std::string& param, const std::optional<double>& value, bool positive)
{
  if (!value)
    return;
  if (positive)
    requirePositive(param, *value);
  else
    requireNonNegative(param, *value);
}

GaussMarkovStart startOf(const GpsConfig& config)
{
  return config.gm_start_steady_state ? GaussMarkovStart::kSteadyState : GaussMarkovStart::kZero;
}
}  // namespace

void GpsConfig::validate() const
{
  datum.validate("datum_");
  requirePositive("rate_hz", rate_hz);
  requireNonNegative("latency_s", latency_s);
  checkOverride("white_sigma_h", white_sigma_h, false);
  checkOverride("white_sigma_v", white_sigma_v, false);
  checkOverride("gm_sigma_h", gm_sigma_h, false);
  checkOverride("gm_sigma_v", gm_sigma_v, false);
  checkOverride("gm_tau_h", gm_tau_h, true);
  checkOverride("gm_tau_v", gm_tau_v, true);
  requireNonNegative("vel_sigma_h", vel_sigma_h);
  requireNonNegative("vel_sigma_v", vel_sigma_v);
  for (std::size_t i = 0; i < outages.size(); ++i)
  {
    const std::string name = "outages[" + std::to_string(i) + "]";
    requireFinite(name + ".start_s", outages[i].start_s);
    requireFinite(name + ".end_s", outages[i].end_s);
    if (!(outages[i].end_s > outages[i].start_s))
      throw ConfigError(name + ".end_s", "must be > start_s (got [" + std::to_string(outages[i].start_s) + ", " +
                                             std::to_string(outages[i].end_s) + "))");
  }
  requireNonNegative("random_outage_interval_s", random_outage_interval_s);
  if (random_outage_interval_s > 0.0)
    requirePositive("random_outage_duration_s", random_outage_duration_s);
}

GpsErrorParams GpsConfig::errorParams() const
{
  GpsErrorParams p = gpsProfileParams(profile);
  p.white_sigma_h = white_sigma_h.value_or(p.white_sigma_h);
  p.white_sigma_v = white_sigma_v.value_or(p.white_sigma_v);
  p.gm_sigma_h = gm_sigma_h.value_or(p.gm_sigma_h);
  p.gm_sigma_v = gm_sigma_v.value_or(p.gm_sigma_v);
  p.gm_tau_h = gm_tau_h.value_or(p.gm_tau_h);
  p.gm_tau_v = gm_tau_v.value_or(p.gm_tau_v);
  return p;
}

GpsModel::GpsModel(const GpsConfig& config)
  : config_(validated(config))
  , params_(config_.errorParams())
  , geodesy_(config_.datum)
  , clock_(config_.rate_hz)
  , noise_rng_(deriveSeed(config_.seed, kNoiseStream))
  , outage_rng_(deriveSeed(config_.seed, kOutageStream))
  , bias_e_(params_.gm_sigma_h, params_.gm_tau_h, startOf(config_), noise_rng_)
  , bias_n_(params_.gm_sigma_h, params_.gm_tau_h, startOf(config_), noise_rng_)
  , bias_u_(params_.gm_sigma_v, params_.gm_tau_v, startOf(config_), noise_rng_)
{
}

std::vector<GpsFix> GpsModel::update(double stamp, const Eigen::Vector3d& pos_enu, const Eigen::Vector3d& vel_enu)
{
  if (!pos_enu.allFinite() || !vel_enu.allFinite())
    throw std::invalid_argument("GpsModel::update: position and velocity must be finite");
  const bool first = !clock_.started();
  const double prev_stamp = first ? stamp : clock_.lastStamp();
  if (first)
  {
    last_pos_ = pos_enu;
    last_vel_ = vel_enu;
  }
  due_.clear();
  clock_.advance(stamp, due_);
  for (double t : due_)
  {
    // The epoch generally falls between two simulator steps; linear interpolation of the truth
    // keeps the time of validity honest (exact for straight-line motion at constant speed).
    const double w = SampleClock::weight(t, prev_stamp, stamp);
    const Eigen::Vector3d pos = w == 1.0 ? pos_enu : Eigen::Vector3d(last_pos_ + w * (pos_enu - last_pos_));
    const Eigen::Vector3d vel = w == 1.0 ? vel_enu : Eigen::Vector3d(last_vel_ + w * (vel_enu - last_vel_));
    pending_.push_back(measure(t, pos, vel));
  }
  last_pos_ = pos_enu;
  last_vel_ = vel_enu;

  std::vector<GpsFix> released;
  while (!pending_.empty() && pending_.front().release_time <= stamp + SampleClock::kTolerance)
  {
    released.push_back(pending_.front());
    pending_.pop_front();
  }
  return released;
}

GpsFix GpsModel::measure(double t, const Eigen::Vector3d& pos, const Eigen::Vector3d& vel)
{
  // The biases keep evolving through outages (they are physical: atmosphere, multipath), so they are
  // stepped at every epoch, and the draws happen in a fixed order whether or not a fix results:
  // 3 bias steps (e, n, u), 3 white position draws, 3 white velocity draws.
  bool random_outage = random_outage_;
  if (have_epoch_)
  {
    const double dt = t - last_epoch_;
    bias_e_.step(dt, noise_rng_);
    bias_n_.step(dt, noise_rng_);
    bias_u_.step(dt, noise_rng_);
    random_outage = stepRandomOutage(dt);
  }
  have_epoch_ = true;
  last_epoch_ = t;
  const Eigen::Vector3d white(params_.white_sigma_h * standardNormal(noise_rng_),
                              params_.white_sigma_h * standardNormal(noise_rng_),
                              params_.white_sigma_v * standardNormal(noise_rng_));
  const Eigen::Vector3d vel_noise(config_.vel_sigma_h * standardNormal(noise_rng_),
                                  config_.vel_sigma_h * standardNormal(noise_rng_),
                                  config_.vel_sigma_v * standardNormal(noise_rng_));

  GpsFix fix;
  fix.stamp = t;
  fix.release_time = t + config_.latency_s;
  if (random_outage || inScriptedOutage(t))
    return fix;  // kNoFix, every field zero

  fix.fix_type = params_.fix_type;
  fix.position_enu = pos + white + bias();
  const GeodeticPoint geo = geodesy_.toGeodetic(fix.position_enu);
  fix.lat_deg = geo.lat_deg;
  fix.lon_deg = geo.lon_deg;
  fix.alt_m = geo.alt_m;
  fix.position_sigma = Eigen::Vector3d(params_.totalSigmaH(), params_.totalSigmaH(), params_.totalSigmaV());
  fix.velocity_enu = vel + vel_noise;
  fix.velocity_sigma = Eigen::Vector3d(config_.vel_sigma_h, config_.vel_sigma_h, config_.vel_sigma_v);
  return fix;
}

bool GpsModel::stepRandomOutage(double dt)
{
  if (config_.random_outage_interval_s <= 0.0)
    return false;
  // Two-state continuous-time Markov chain, fix → outage at rate a = 1/interval, outage → fix at
  // rate b = 1/duration, sampled exactly over dt:
  //   P(fix → outage) = a/(a+b)·(1 − e^{−(a+b)dt}),  P(outage → fix) = b/(a+b)·(1 − e^{−(a+b)dt}).
  // The chain starts with a fix; its long-run outage fraction is duration / (interval + duration).
  const double a = 1.0 / config_.random_outage_interval_s;
  const double b = 1.0 / config_.random_outage_duration_s;
  const double mix = -std::expm1(-(a + b) * dt);
  const double p_switch = random_outage_ ? b / (a + b) * mix : a / (a + b) * mix;
  if (uniform01(outage_rng_) < p_switch)
    random_outage_ = !random_outage_;
  return random_outage_;
}

bool GpsModel::inScriptedOutage(double t) const
{
  for (const GpsOutage& o : config_.outages)
    if (t >= o.start_s && t < o.end_s)
      return true;
  return false;
}

Eigen::Vector3d GpsModel::bias() const
{
  return Eigen::Vector3d(bias_e_.value(), bias_n_.value(), bias_u_.value());
}

}  // namespace romeo
