// Combines the sentences a receiver sends for one epoch (GGA, plus GST, RMC and VTG when present)
// into one fix record with a position covariance, as a GPS driver publishes it. ROS-free.
//
// Covariance convention (docs/reference.md): from GST sigmas when the epoch has a GST with sigma_latitude,
// sigma_longitude and sigma_altitude, as diag(σ_lon², σ_lat², σ_alt²) in ENU (east, north, up), m²;
// otherwise from HDOP: σ_h = HDOP · σ_quality, diag(σ_h², σ_h², (vertical_factor · σ_h)²), with the
// documented σ_quality of FixCombinerConfig; otherwise unknown (all zero).
#ifndef ROMEO_CORE_NMEA_FIX_H
#define ROMEO_CORE_NMEA_FIX_H

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "romeo/core/nmea.h"

namespace romeo
{
namespace nmea
{

/// How the covariance of a Fix was obtained (values match sensor_msgs/NavSatFix COVARIANCE_TYPE_*).
enum class CovarianceSource
{
  Unknown = 0,      ///< no GST, no usable HDOP
  FromHdop = 1,     ///< APPROXIMATED: HDOP times the per-quality sigma
  FromGst = 2       ///< DIAGONAL_KNOWN: the receiver's own sigmas
};

/// NavSatStatus-style status for a GGA quality: -1 no fix, 0 fix, 1 SBAS, 2 ground-based
/// augmentation (DGPS, RTK fixed, RTK float).
int navSatStatus(int quality);

/// Sigmas per GGA quality for the HDOP fallback. All are assumptions, chosen from docs/reference.md's
/// GPS profiles (a 1-sigma horizontal error per axis at HDOP 1).
struct FixCombinerConfig
{
  double sigma_gps = 1.2;            ///< m, quality 1 (standalone); also 3 (PPS)
  double sigma_dgps = 0.5;           ///< m, quality 2 (code DGPS: 0.3..0.6 m)
  double sigma_rtk_fixed = 0.02;     ///< m, quality 4
  double sigma_rtk_float = 0.2;      ///< m, quality 5 (assumption: between DGPS and RTK fixed)
  double sigma_sbas = 0.6;           ///< m, quality 9
  double sigma_other = 10.0;         ///< m, qualities 6 (dead reckoning), 7 (manual), 8 (simulator)
  double vertical_factor = 2.0;      ///< σ_up / σ_horizontal ("vertical ≈ 2× horizontal")
  double epoch_tolerance = 0.0005;   ///< s; sentences whose times differ by less share an epoch

  /// Throws ConfigError unless every sigma and the factor are > 0 and the tolerance is >= 0.
  void validate() const;
  /// σ_quality for a GGA quality; 0 for quality 0 (no fix).
  double sigmaForQuality(int quality) const;
};

/// One epoch's merged fix.
struct Fix
{
  std::optional<double> time;                  ///< s since UTC midnight
  std::optional<Date> date;                    ///< from RMC
  bool has_gga = false, has_rmc = false, has_vtg = false, has_gst = false;
  int quality = 0;                             ///< GGA quality; RMC-only epochs: 1 if valid, else 0
  int status = -1;                             ///< navSatStatus(quality)
  std::optional<double> latitude;              ///< deg, + north (GGA, else RMC)
  std::optional<double> longitude;             ///< deg, + east
  std::optional<double> altitude_msl;          ///< m above mean sea level (GGA)
  std::optional<double> geoid_separation;      ///< m (GGA)
  std::optional<double> altitude_ellipsoid;    ///< m above WGS-84 = MSL + separation (NavSatFix altitude)
  std::optional<int> satellites;
  std::optional<double> hdop;
  std::optional<double> speed;                 ///< m/s over ground (VTG, else RMC)
  std::optional<double> course;                ///< deg true (VTG, else RMC)
  std::array<double, 9> position_covariance{}; ///< ENU, row-major, m²
  CovarianceSource covariance_source = CovarianceSource::Unknown;
};

/// What the combiner did with the sentences it was given (none of these are errors).
struct FixCombinerStats
{
  std::uint64_t epochs = 0;      ///< epochs closed, with or without a position
  std::uint64_t fixes = 0;       ///< fixes returned (epochs with GGA or RMC)
  std::uint64_t early = 0;       ///< epochs closed as soon as every expected type was in
  std::uint64_t late = 0;        ///< sentences of an epoch already returned (dropped; their type is learnt)
  std::uint64_t duplicates = 0;  ///< a type the epoch holds, again, from another talker (dropped)
  std::uint64_t unplaced = 0;    ///< VTGs before the first timed sentence of the stream (dropped)
};

/// Groups sentences into epochs and emits one Fix per epoch.
///
/// Epochs are keyed by the UTC time of GGA, RMC and GST (times within epoch_tolerance are equal);
/// VTG has no time and joins the open epoch. The order of sentences within an epoch is free: GST
/// comes after GGA (u-blox, SkyTraq, Quectel, ST), before it (Septentrio), or not at all (Garmin).
/// An epoch closes when
///   - a sentence carries another time, or repeats a type from the same talker (a receiver printing
///     whole seconds at more than 1 Hz, or no time at all): a full epoch has been observed;
///   - every type of the expected set has arrived (early close, so a fix does not wait a period);
///   - flush() is called.
/// The expected set is learnt from fully observed epochs: every type seen in one joins it, and a
/// type leaves it after kForgetEpochs fully observed epochs in a row without it. One lost or rejected
/// sentence therefore costs only its own epoch: that epoch closes when the next one starts (GST
/// missing: HDOP covariance) and the next epoch is complete again.
/// The same type from another talker within an epoch (SiRF's $GPGGA and $GLGGA) is a duplicate: the
/// first is kept. A sentence of the epoch just closed early (same time, or a VTG, of a type it did not
/// hold) arrives late: it is dropped and its type learnt, so only the first epoch of a type the
/// receiver starts sending after the set was learnt misses it. Epochs without GGA or RMC carry no
/// position: not emitted. Covariance only for epochs with a position (status >= 0).
class FixCombiner
{
public:
  /// Fully observed epochs in a row without a type after which it is no longer expected.
  static constexpr int kForgetEpochs = 3;

  /// config must have passed validate().
  explicit FixCombiner(const FixCombinerConfig& config = FixCombinerConfig());

  /// Adds one sentence; returns the fixes it completed (zero, one, or two when it closes one epoch
  /// and completes the next).
  std::vector<Fix> add(const Sentence& sentence);
  /// Closes the open epoch, if any.
  std::optional<Fix> flush();

  const FixCombinerStats& stats() const { return stats_; }

private:
  enum Type { kGga = 0, kRmc = 1, kVtg = 2, kGst = 3, kTypes = 4 };
  struct Epoch
  {
    std::optional<double> time;
    int seen = 0;                               ///< bit (1 << Type) per type held
    std::array<std::string, kTypes> talker;     ///< talker of each type held
    std::optional<Gga> gga;
    std::optional<Rmc> rmc;
    std::optional<Vtg> vtg;
    std::optional<Gst> gst;
  };

  bool sameTime(const std::optional<double>& a, const std::optional<double>& b) const;
  std::optional<Fix> close(bool early, bool observed);
  void hold(Type type, const std::optional<double>& time, const std::string& talker, const Sentence& sentence);
  Fix build() const;

  FixCombinerConfig config_;
  FixCombinerStats stats_;
  bool open_ = false;
  bool any_time_ = false;            ///< a timed sentence has been seen
  Epoch epoch_;                      ///< the open epoch, or the last closed one while none is open
  bool last_early_ = false;          ///< the last epoch closed early (epoch_ still describes it)
  int expected_ = 0;                 ///< bits of the types expected each epoch
  std::array<int, kTypes> misses_{}; ///< epochs in a row without each type (counted when fully observed)
};

}  // namespace nmea
}  // namespace romeo

#endif  // ROMEO_CORE_NMEA_FIX_H
