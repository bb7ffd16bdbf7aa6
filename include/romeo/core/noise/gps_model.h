// Simulated GPS receiver: true ENU state in, WGS-84 fixes out, with white + Gauss-Markov position
// error per axis, a fixed latency, and scripted/random outages. ROS-free and deterministic: driven
// only by the stamps the caller passes (seconds of simulation time) and a seed.
#ifndef ROMEO_CORE_NOISE_GPS_MODEL_H
#define ROMEO_CORE_NOISE_GPS_MODEL_H

#include "romeo/core/noise/gauss_markov.h"
#include "romeo/core/world/geodesy.h"
#include "romeo/core/time/sample_clock.h"
#include "romeo/core/noise/gps_profile.h"
#include "romeo/core/common/random.h"

#include <Eigen/Core>

#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <vector>

namespace romeo
{

/// A scripted outage [start_s, end_s), seconds of simulation time, applied to the time of validity.
struct GpsOutage
{
  double start_s = 0.0;
  double end_s = 0.0;
};

/// Every parameter of the GPS model; field names are the ROS parameter names.
struct GpsConfig
{
  GeodeticDatum datum;        ///< `datum_lat` (deg), `datum_lon` (deg), `datum_alt` (m, ellipsoid)
  double rate_hz = 5.0;       ///< fix rate, Hz; epochs at k / rate_hz s
  double latency_s = 0.1;     ///< a fix valid at t is released at t + latency_s, s
  GpsProfile profile = GpsProfile::kDgps;  ///< `profile`: standalone | sbas | dgps | rtk
  // Explicit overrides of the profile's figures (unset = use the profile).
  std::optional<double> white_sigma_h;  ///< m, 1σ per horizontal axis
  std::optional<double> white_sigma_v;  ///< m, 1σ vertical
  std::optional<double> gm_sigma_h;     ///< m, steady-state 1σ per horizontal axis
  std::optional<double> gm_sigma_v;     ///< m, steady-state 1σ vertical
  std::optional<double> gm_tau_h;       ///< s, horizontal correlation time
  std::optional<double> gm_tau_v;       ///< s, vertical correlation time
  /// Bias drawn from N(0, σ²) at start, else 0 (then the first few τ scatter less than published).
  bool gm_start_steady_state = true;
  double vel_sigma_h = 0.05;  ///< velocity white noise 1σ per horizontal axis, m/s (Doppler class)
  double vel_sigma_v = 0.10;  ///< velocity white noise 1σ vertical, m/s
  std::vector<GpsOutage> outages;  ///< `outages`: scripted no-fix intervals
  /// Random outages: a two-state Markov process sampled at the fix epochs. Mean time with a fix
  /// between outages, s; 0 disables random outages (the default).
  double random_outage_interval_s = 0.0;
  double random_outage_duration_s = 10.0;  ///< mean outage length, s (used when enabled)
  std::uint64_t seed = 0;                  ///< base seed of every random stream of this model

  /// Throws ConfigError naming the first offending parameter (e.g. "rate_hz", "outages[1].end_s").
  void validate() const;
  /// The profile's figures with the overrides applied.
  GpsErrorParams errorParams() const;
};

/// How a fix's position_sigma was obtained: sensor_msgs/NavSatFix position_covariance_type.
enum class GpsCovarianceType
{
  kKnown,         ///< DIAGONAL_KNOWN: the model's own σ, or a receiver's GST
  kApproximated,  ///< APPROXIMATED: a driver's estimate from HDOP and the fix quality
  kUnknown        ///< UNKNOWN: published as zeros
};

/// One receiver output epoch.
struct GpsFix
{
  double stamp = 0.0;         ///< time of validity (measurement epoch), s
  double release_time = 0.0;  ///< stamp + latency, s: when the receiver hands it out
  GpsFixType fix_type = GpsFixType::kNoFix;  ///< kNoFix during an outage
  // Position and velocity are all zero when there is no fix (never NaN); test valid() first.
  double lat_deg = 0.0;  ///< WGS-84 latitude, degrees
  double lon_deg = 0.0;  ///< WGS-84 longitude, degrees
  double alt_m = 0.0;    ///< altitude above the WGS-84 ellipsoid, m
  Eigen::Vector3d position_enu = Eigen::Vector3d::Zero();    ///< the same fix in `map` ENU, m
  Eigen::Vector3d position_sigma = Eigen::Vector3d::Zero();  ///< 1σ east, north, up, m
  GpsCovarianceType covariance = GpsCovarianceType::kKnown;        ///< where position_sigma comes from
  Eigen::Vector3d velocity_enu = Eigen::Vector3d::Zero();    ///< velocity in `map` ENU axes, m/s
  Eigen::Vector3d velocity_sigma = Eigen::Vector3d::Zero();  ///< 1σ east, north, up, m/s

  /// True when the fix carries a position.
  bool valid() const { return fix_type != GpsFixType::kNoFix; }
};

/// The receiver. Position error per axis e = w + b with w white N(0, σ_w²) per epoch and b a
/// Gauss-Markov process (exact discretisation) stepped at the epochs; position_sigma is the total
/// stationary σ √(σ_w² + σ_b²) per axis, i.e. the DIAGONAL_KNOWN covariance is (position_sigma)².
class GpsModel
{
public:
  /// Validates the config (ConfigError). Random streams derive from config.seed.
  explicit GpsModel(const GpsConfig& config);

  /// Feeds the truth at sim time `stamp` (s): position (m) and velocity (m/s), map ENU. Call at the
  /// simulator's step, any dt, stamps non-decreasing and inputs finite (std::invalid_argument
  /// otherwise). Truth at each due epoch is interpolated linearly from the previous call. Returns
  /// the fixes whose release time has been reached, oldest first (usually none or one).
  std::vector<GpsFix> update(double stamp, const Eigen::Vector3d& pos_enu, const Eigen::Vector3d& vel_enu);

  /// True when a fix valid at time t (s) falls in a scripted outage.
  bool inScriptedOutage(double t) const;
  /// Fixes measured but not yet released.
  std::size_t pending() const { return pending_.size(); }

  /// The validated configuration.
  const GpsConfig& config() const { return config_; }
  /// The resolved error figures (profile + overrides).
  const GpsErrorParams& errorParams() const { return params_; }
  /// The ENU <-> WGS-84 converter on the configured datum.
  const EnuGeodesy& geodesy() const { return geodesy_; }
  /// Current Gauss-Markov position bias, east/north/up, m (for tests and diagnostics).
  Eigen::Vector3d bias() const;

private:
  GpsFix measure(double t, const Eigen::Vector3d& pos, const Eigen::Vector3d& vel);
  bool stepRandomOutage(double dt);

  GpsConfig config_;
  GpsErrorParams params_;
  EnuGeodesy geodesy_;
  SampleClock clock_;
  Rng noise_rng_;
  Rng outage_rng_;
  GaussMarkov bias_e_;
  GaussMarkov bias_n_;
  GaussMarkov bias_u_;
  Eigen::Vector3d last_pos_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d last_vel_ = Eigen::Vector3d::Zero();
  bool have_epoch_ = false;
  double last_epoch_ = 0.0;
  bool random_outage_ = false;
  std::deque<GpsFix> pending_;
  std::vector<double> due_;  // scratch, kept to avoid a per-call allocation
};

}  // namespace romeo

#endif  // ROMEO_CORE_NOISE_GPS_MODEL_H
