#include "romeo/core/random.h"

// Random123 (D. E. Shaw Research, BSD licence; Debian librandom123-dev): header-only.
#include <Random123/boxmuller.hpp>
#include <Random123/philox.h>

namespace romeo
{
namespace
{
std::uint64_t high(const std::array<std::uint32_t, 4>& w)
{
  return (static_cast<std::uint64_t>(w[1]) << 32) | w[0];
}
std::uint64_t low(const std::array<std::uint32_t, 4>& w)
{
  return (static_cast<std::uint64_t>(w[3]) << 32) | w[2];
}
}  // namespace

std::array<std::uint32_t, 4> CounterNoise::bits(std::int64_t epoch, std::uint32_t index, std::uint32_t lane) const
{
  const std::uint64_t e = static_cast<std::uint64_t>(epoch);
  const r123::Philox4x32::ctr_type ctr = { { static_cast<std::uint32_t>(e), static_cast<std::uint32_t>(e >> 32),
                                             index, lane } };
  const r123::Philox4x32::key_type key = { { static_cast<std::uint32_t>(key_),
                                             static_cast<std::uint32_t>(key_ >> 32) } };
  const r123::Philox4x32::ctr_type out = r123::Philox4x32()(ctr, key);
  return { out[0], out[1], out[2], out[3] };
}

double CounterNoise::normal(std::int64_t epoch, std::uint32_t index, std::uint32_t lane) const
{
  const std::array<std::uint32_t, 4> w = bits(epoch, index, lane);
  // z = sqrt(-2 ln u1) * sin(pi * v), u1 in (0, 1], v in (-1, 1): one of Box-Muller's pair (the other,
  // the cosine, is left unused so that every sample has its own counter).
  return r123::boxmuller(high(w), low(w)).x;
}

double CounterNoise::uniform(std::int64_t epoch, std::uint32_t index, std::uint32_t lane) const
{
  return static_cast<double>(high(bits(epoch, index, lane)) >> 11) * 0x1.0p-53;
}

}  // namespace romeo
