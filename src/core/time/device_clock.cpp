#include "romeo/core/time/device_clock.h"

#include <algorithm>

namespace romeo
{

double DeviceClock::stamp(double device_time, double sent)
{
  const double observed = sent - device_time;  // the true offset plus this sample's delay (>= 0)
  if (!have_ || device_time <= last_device_)
  {
    have_ = true;
    offset_ = observed;
    last_device_ = device_time;
    return device_time + offset_;
  }
  // The smallest delay seen is the best estimate; let it creep up slowly so a clock running slower
  // than the host's is followed rather than fought. A much less delayed sample lowers it by at most
  // half the sample spacing at a time, so the stamps keep increasing while they converge.
  const double spacing = device_time - last_device_;
  offset_ = std::max(std::min(offset_ + max_drift_ * spacing, observed), offset_ - 0.5 * spacing);
  const double s = device_time + offset_;
  last_device_ = device_time;
  return s;
}

}  // namespace romeo
