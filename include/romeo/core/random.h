// The one random-number engine of the core. Every stochastic model takes a seeded Rng by reference
// (or owns one seeded from a config field); nothing seeds from std::random_device or the clock, so
// the same seed replays the same numbers on the same build.
#ifndef ROMEO_CORE_RANDOM_H
#define ROMEO_CORE_RANDOM_H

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

}  // namespace romeo

#endif  // ROMEO_CORE_RANDOM_H
