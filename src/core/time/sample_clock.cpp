#include "romeo/core/time/sample_clock.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace romeo
{

SampleClock::SampleClock(double rate_hz) : rate_hz_(rate_hz)
{
  if (!(rate_hz > 0.0) || !std::isfinite(rate_hz))
    throw std::invalid_argument("SampleClock: rate_hz must be finite and > 0");
}

void SampleClock::advance(double stamp, std::vector<double>& epochs)
{
  if (!std::isfinite(stamp))
    throw std::invalid_argument("SampleClock: stamp must be finite");
  if (!started_)
  {
    // First epoch at or after the first stamp. Epochs are counted by index, never by adding
    // periods, so t_k = k / rate stays exact however long the run.
    next_k_ = static_cast<std::int64_t>(std::ceil((stamp - kTolerance) * rate_hz_));
    while (epochTime(next_k_) < stamp - kTolerance)
      ++next_k_;
    started_ = true;
  }
  else if (stamp < last_stamp_ - kTolerance)
  {
    throw std::invalid_argument("SampleClock: stamp went backwards (" + std::to_string(stamp) + " < " +
                                std::to_string(last_stamp_) + "); reconstruct the model after a time reset");
  }
  // Checked before anything is reported, so a rejected jump leaves the clock unchanged.
  if ((stamp + kTolerance) * rate_hz_ - static_cast<double>(next_k_) > static_cast<double>(kMaxBurst))
    throw std::invalid_argument("SampleClock: stamp jumped by more than kMaxBurst periods");
  while (epochTime(next_k_) <= stamp + kTolerance)
  {
    epochs.push_back(epochTime(next_k_));
    ++next_k_;
  }
  last_stamp_ = std::max(stamp, last_stamp_);
}

double SampleClock::weight(double t, double t0, double t1)
{
  if (t1 - t0 <= kTolerance || t >= t1 - kTolerance)
    return 1.0;
  return std::clamp((t - t0) / (t1 - t0), 0.0, 1.0);
}

}  // namespace romeo
