#include "romeo/core/fleet/consumer_tally.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace romeo
{

ConsumedCounts& ConsumedCounts::operator+=(const ConsumedCounts& o)
{
  scans += o.scans;
  scan_ranges += o.scan_ranges;
  sonar_ranges += o.sonar_ranges;
  fixes += o.fixes;
  gyros += o.gyros;
  odoms += o.odoms;
  dcxs += o.dcxs;
  checksum += o.checksum;
  return *this;
}

bool ConsumedCounts::operator==(const ConsumedCounts& o) const
{
  return scans == o.scans && scan_ranges == o.scan_ranges && sonar_ranges == o.sonar_ranges && fixes == o.fixes &&
         gyros == o.gyros && odoms == o.odoms && dcxs == o.dcxs;
}

VehicleTally::VehicleTally(std::size_t channels) : latest_(channels, std::numeric_limits<std::int64_t>::min()) {}

void VehicleTally::begin(std::int64_t first_second)
{
  begun_ = true;
  next_ = first_second;
  open_.erase(open_.begin(), open_.lower_bound(first_second));
}

void VehicleTally::add(std::size_t channel, std::int64_t second, const ConsumedCounts& delta,
                       std::vector<CountedSecond>& completed)
{
  if (channel >= latest_.size())
    return;
  latest_[channel] = std::max(latest_[channel], second);
  if (!begun_ || second < next_)
    return;
  open_[second] += delta;
  // Every channel has passed `done`: nothing stamped before it can still arrive on an ordered stream.
  const std::int64_t done = *std::min_element(latest_.begin(), latest_.end());
  for (; next_ < done; ++next_)
  {
    auto it = open_.find(next_);
    completed.emplace_back(next_, it == open_.end() ? ConsumedCounts() : it->second);
    if (it != open_.end())
      open_.erase(it);
  }
}

FleetTally::FleetTally(std::size_t vehicles) : vehicles_(vehicles) {}

void FleetTally::add(const CountedSecond& s, std::vector<CountedSecond>& completed)
{
  if (vehicles_ == 0 || s.first <= emitted_)
    return;
  auto& slot = open_[s.first];
  slot.first += s.second;
  if (++slot.second < vehicles_)
    return;
  completed.emplace_back(s.first, slot.first);
  emitted_ = s.first;
  // Seconds older than this one can no longer complete (a vehicle began later than the others).
  open_.erase(open_.begin(), open_.upper_bound(s.first));
}

void FleetTally::tick(double now, std::vector<CountedSecond>& completed)
{
  if (vehicles_ != 0 || !std::isfinite(now))
    return;
  const auto current = static_cast<std::int64_t>(std::floor(now));
  if (emitted_ < 0)
    emitted_ = current;  // the first second seen may have started before we listened
  for (; emitted_ + 1 < current;)
    completed.emplace_back(++emitted_, ConsumedCounts());
}

}  // namespace romeo
