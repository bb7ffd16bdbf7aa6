// REP 117 (informational distance measurements): how a range-finder reports a beam that measured
// nothing usable. Shared by the simulated scanners (laser, sonar) and the SICK LMS driver. ROS-free.
#ifndef ROMEO_CORE_SENSORS_REP117_H
#define ROMEO_CORE_SENSORS_REP117_H

#include <limits>

namespace romeo
{

/// The REP-117 value of a measured range: -inf below range_min, +inf above range_max or without a hit.
inline float rep117Range(bool hit, double range, double range_min, double range_max)
{
  if (!hit || range > range_max)
    return std::numeric_limits<float>::infinity();
  if (range < range_min)
    return -std::numeric_limits<float>::infinity();
  return static_cast<float>(range);
}

}  // namespace romeo

#endif  // ROMEO_CORE_SENSORS_REP117_H
