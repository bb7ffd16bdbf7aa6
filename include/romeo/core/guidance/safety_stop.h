// A laser safety stop for a follower: brake to 0 when an obstacle is on the path ahead within the stopping
// distance. The path ahead is the arc of the planned curvature gamma from the reference point (the middle of
// the rear axle, base_link: x forward, y left, m); the corridor around it is half_width + corridor_margin
// wide on each side. A return at arc length s (m, along that arc from base_link) and lateral distance w
// stops the vehicle when w <= half_width + corridor_margin and 0 <= s - front <= v^2 / (2 a_b) + stop_margin,
// v the speed about to be commanded. Returns per REP-117: +Inf none, -Inf too close (an obstacle at the
// laser), NaN invalid (ignored). ROS-free: the ranges come as a plain array.
#ifndef ROMEO_CORE_GUIDANCE_SAFETY_STOP_H
#define ROMEO_CORE_GUIDANCE_SAFETY_STOP_H

#include <limits>
#include <vector>

namespace romeo
{

struct SafetyStopConfig
{
  double braking_deceleration = 0.8;  ///< m/s^2, a_b
  double stop_margin = 1.5;           ///< m added to the stopping distance (latency, the speed's lag)
  double half_width = 0.65;           ///< m, half the body's width (urdf/romeo.urdf: y +-0.65)
  double corridor_margin = 0.3;       ///< m beyond half_width on each side
  double front = 2.195;               ///< m, the body's front ahead of base_link (urdf/romeo.urdf)
  double laser_x = 2.12, laser_y = 0.0, laser_yaw = 0.0;  ///< laser mount in base_link (m, rad)

  /// Throws ConfigError naming the parameter.
  void validate() const;
};

/// One scan as plain data: beam i at angle angle_min + i * angle_increment in the laser's frame (rad).
struct ScanRanges
{
  double angle_min = 0.0, angle_increment = 0.0;
  double range_min = 0.0;  ///< m: -Inf beams are taken as an obstacle at this range
  std::vector<float> ranges;
};

/// Where a point lies relative to the arc of curvature gamma from the origin heading +x.
struct ArcPosition
{
  double s = 0.0;        ///< m along the arc (for gamma != 0 in [0, 2 pi / |gamma|))
  double lateral = 0.0;  ///< m from the arc (>= 0)
};

/// (x, y) in base_link (m) against the arc of curvature gamma (1/m, + left).
ArcPosition arcPosition(double x, double y, double gamma);

class SafetyStop
{
public:
  explicit SafetyStop(const SafetyStopConfig& config);  ///< validates

  /// v^2 / (2 a_b) + stop_margin (m) for speed v (m/s).
  double stoppingDistance(double v) const;

  /// The free distance (m) ahead of the body's front along the arc of gamma: the least s - front of the
  /// returns inside the corridor (0 if one is beside or inside the body), +Inf if none.
  double freeDistance(const ScanRanges& scan, double gamma) const;

  /// speed (m/s, the follower's) or 0 if an obstacle is within stoppingDistance(speed) on the arc of gamma.
  double limit(const ScanRanges& scan, double gamma, double speed) const;

private:
  SafetyStopConfig config_;
};

}  // namespace romeo

#endif  // ROMEO_CORE_GUIDANCE_SAFETY_STOP_H
