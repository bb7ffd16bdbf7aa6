// The random numbers of the core. Nothing seeds from std::random_device or the clock, so the same seed
// replays the same numbers on the same build. Two kinds:
//  - Rng, a stream: for processes whose state is stepped at every epoch whoever listens (the GNSS and
//    gyro Gauss-Markov biases, the DCX reading), so the stream advances the same way in every run;
//  - CounterNoise, counter-based: each sample a pure function of (key, epoch, index, lane), for
//    measurements whose computation is skipped when nobody listens (laser, sonar): a skipped scan
//    leaves no trace, the next one draws exactly what it would have drawn (STYLE.md 11).
#ifndef ROMEO_CORE_RANDOM_H
#define ROMEO_CORE_RANDOM_H

#include <array>
#include <cstdint>
#include <random>

namespace romeo
{

/// 64-bit Mersenne Twister: fixed algorithm, identical sequences on every platform.
using Rng = std::mt19937_64;

/// Derives an independent stream seed from a base seed and a stream index (SplitMix64 finaliser),
/// so components sharing one user-facing `seed` parameter do not draw correlated numbers.
inline std::uint64_t deriveSeed(std::uint64_t base, std::uint64_t stream)
{
  std::uint64_t z = base + 0x9E3779B97F4A7C15ULL * (stream + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

/// Standard normal sample N(0, 1); a fresh distribution per call keeps no hidden cached state,
/// so a model's output depends only on the engine state.
inline double standardNormal(Rng& rng)
{
  std::normal_distribution<double> n(0.0, 1.0);
  return n(rng);
}

/// Uniform sample in [0, 1).
inline double uniform01(Rng& rng)
{
  std::uniform_real_distribution<double> u(0.0, 1.0);
  return u(rng);
}

/// Counter-based noise source: Philox4x32-10 (Salmon et al., SC'11; Random123's implementation), a
/// keyed bijection of a 128-bit counter. Sample (epoch, index, lane) under one key is the same number
/// whatever was drawn before, in whatever order: no state, nothing to advance. Key: one sensor of one
/// robot (romeo::sensorSeed(seed, robot, stream)); epoch: the sample's SampleClock index k (t = k/rate);
/// index: beam or sensor of the ring; lane: which draw of that sample (a sensor's own numbering). A
/// counter gives one number: normal() or uniform(), never both (they share its bits).
class CounterNoise
{
public:
  explicit CounterNoise(std::uint64_t key) : key_(key) {}

  /// The four 32-bit Philox output words of counter (epoch, index, lane).
  std::array<std::uint32_t, 4> bits(std::int64_t epoch, std::uint32_t index, std::uint32_t lane) const;
  /// N(0, 1): Box-Muller of the two 64-bit halves of bits() (exact transform; |z| < 9.5).
  double normal(std::int64_t epoch, std::uint32_t index, std::uint32_t lane) const;
  /// Uniform in [0, 1), 53 bits (the first 64-bit half of bits()).
  double uniform(std::int64_t epoch, std::uint32_t index, std::uint32_t lane) const;

  std::uint64_t key() const { return key_; }

private:
  std::uint64_t key_;
};

}  // namespace romeo

#endif  // ROMEO_CORE_RANDOM_H
