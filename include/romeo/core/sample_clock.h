// Stamp-driven sample schedule shared by every sensor model (GNSS, gyro, laser, sonar): decides, from simulated time
// stamps alone (no timers, no wall clock), which sample epochs k/rate fall due.
#ifndef ROMEO_CORE_SAMPLE_CLOCK_H
#define ROMEO_CORE_SAMPLE_CLOCK_H

#include <cstdint>
#include <vector>

namespace romeo
{

/// Sample epochs aligned to integer multiples of the period: t_k = k / rate_hz (seconds of
/// simulation time). Each advance(stamp) reports the epochs in (previous stamp, stamp]; the first
/// call reports the epoch at the stamp itself if there is one. Stamps within kTolerance of an
/// epoch count as reaching it, so accumulated 0.05 s steps still hit the 0.2 s epochs.
class SampleClock
{
public:
  /// Epoch/stamp coincidence tolerance, s.
  static constexpr double kTolerance = 1e-9;
  /// Most epochs one advance() may report; a bigger jump throws (reconstruct the model instead).
  static constexpr std::int64_t kMaxBurst = 1000000;

  /// rate_hz > 0 (validated by the owning config; throws std::invalid_argument otherwise).
  explicit SampleClock(double rate_hz);

  /// Appends to `epochs` the epoch times due up to `stamp` (s). Stamps must not go backwards
  /// (std::invalid_argument); a repeated stamp reports nothing.
  void advance(double stamp, std::vector<double>& epochs);

  /// Index k of the newest epoch at or before the last stamp (t_k = k / rate_hz; after an advance that
  /// reported epochs, the last of them); -1 before the first advance. Counter-based noise keys its
  /// draws on it, so a sample's noise depends on its epoch, not on how many samples came before.
  std::int64_t lastEpoch() const { return started_ ? next_k_ - 1 : -1; }
  /// Time of epoch k, s.
  double epochTime(std::int64_t k) const { return static_cast<double>(k) / rate_hz_; }
  /// Sample period 1/rate_hz, s.
  double period() const { return 1.0 / rate_hz_; }
  /// True once advance() has seen a stamp.
  bool started() const { return started_; }
  /// The last stamp passed to advance(), s.
  double lastStamp() const { return last_stamp_; }

  /// Linear-interpolation weight of epoch t between stamps t0 <= t <= t1, in [0, 1]; 1 when the
  /// stamps coincide or t is within kTolerance of t1 (so the newest sample is used verbatim).
  static double weight(double t, double t0, double t1);

private:
  double rate_hz_;
  bool started_ = false;
  double last_stamp_ = 0.0;
  std::int64_t next_k_ = 0;
};

}  // namespace romeo

#endif  // ROMEO_CORE_SAMPLE_CLOCK_H
