// GNSS receiver error profiles: white noise + first-order Gauss-Markov bias per axis (ENU, metres),
// one documented set per correction mode. Figures and their sources: docs/reference.md; the split of each
// total into white and correlated parts, and the τ values, are assumptions stated below.
//
// | profile    | white σ h / v (m) | GM σ h / v (m) | GM τ h / v (s) | total σ h / v (m) | fix type   |
// |------------|-------------------|----------------|----------------|-------------------|------------|
// | standalone | 0.50 / 1.00       | 1.10 / 2.20    | 300 / 300      | 1.208 / 2.417     | standalone |
// | sbas       | 0.30 / 0.60       | 0.52 / 1.04    | 120 / 120      | 0.600 / 1.201     | sbas       |
// | dgps       | 0.30 / 0.60       | 0.50 / 1.00    |  60 /  60      | 0.583 / 1.166     | dgps       |
// | rtk        | 0.010 / 0.020     | 0.017 / 0.034  |  30 /  30      | 0.0197 / 0.0394   | rtk        |
//
// Horizontal σ is per axis (east, north); vertical ≈ 2× horizontal. Total σ = √(white² + GM²).
#ifndef ROMEO_CORE_GNSS_PROFILE_H
#define ROMEO_CORE_GNSS_PROFILE_H

#include <string>

namespace romeo
{

/// Correction mode of the simulated receiver, selected by the `profile` parameter.
enum class GnssProfile
{
  kStandalone,  ///< "standalone": autonomous code solution
  kSbas,        ///< "sbas": WAAS/EGNOS corrected
  kDgps,        ///< "dgps": code differential (the default)
  kRtk,         ///< "rtk": carrier-phase, fixed ambiguities
};

/// Quality of one fix. The ROS layer maps it to NavSatStatus (NO_FIX −1, FIX 0, SBAS_FIX 1,
/// GBAS_FIX 2 for dgps and rtk) and NMEA GGA quality (0, 1, 9, 2, 4).
enum class GnssFixType
{
  kNoFix,
  kStandalone,
  kSbas,
  kDgps,
  kRtk,
};

/// Position error parameters of one receiver, per axis, metres and seconds.
struct GnssErrorParams
{
  double white_sigma_h = 0.0;  ///< white noise 1σ, east and north each, m
  double white_sigma_v = 0.0;  ///< white noise 1σ, up, m
  double gm_sigma_h = 0.0;     ///< Gauss-Markov steady-state 1σ, east and north each, m
  double gm_sigma_v = 0.0;     ///< Gauss-Markov steady-state 1σ, up, m
  double gm_tau_h = 1.0;       ///< Gauss-Markov correlation time, horizontal, s
  double gm_tau_v = 1.0;       ///< Gauss-Markov correlation time, vertical, s
  GnssFixType fix_type = GnssFixType::kDgps;  ///< reported while a fix is available

  /// Total stationary 1σ per horizontal axis, √(white_h² + gm_h²), m.
  double totalSigmaH() const;
  /// Total stationary 1σ vertical, √(white_v² + gm_v²), m.
  double totalSigmaV() const;
};

/// The table above.
GnssErrorParams gnssProfileParams(GnssProfile profile);
/// "standalone", "sbas", "dgps" or "rtk".
std::string gnssProfileName(GnssProfile profile);
/// Parses a profile name (case-insensitive). Throws ConfigError naming `param` and listing the
/// valid names on anything else.
GnssProfile gnssProfileFromName(const std::string& name, const std::string& param = "profile");
/// The valid names, comma separated, for messages and docs.
std::string gnssProfileNames();

}  // namespace romeo

#endif  // ROMEO_CORE_GNSS_PROFILE_H
