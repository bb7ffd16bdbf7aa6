#include "romeo/core/guidance/safety_stop.h"

#include <algorithm>
#include <cmath>

#include "romeo/core/common/config_check.h"

namespace romeo
{

void SafetyStopConfig::validate() const
{
  requirePositive("braking_deceleration", braking_deceleration);
  requireNonNegative("stop_margin", stop_margin);
  requirePositive("half_width", half_width);
  requireNonNegative("corridor_margin", corridor_margin);
  requireNonNegative("front", front);
  requireFinite("laser_x", laser_x);
  requireFinite("laser_y", laser_y);
  requireFinite("laser_yaw", laser_yaw);
}

ArcPosition arcPosition(double x, double y, double gamma)
{
  ArcPosition a;
  if (std::fabs(gamma) < 1e-9)
  {
    a.s = x;
    a.lateral = std::fabs(y);
    return a;
  }
  // Centre of the turn at (0, 1/gamma); the vehicle sits at angle -pi/2 (left turn) or +pi/2 (right
  // turn) around it and moves counter-clockwise (left) or clockwise (right).
  const double r = 1.0 / std::fabs(gamma), sign = gamma > 0.0 ? 1.0 : -1.0;
  const double cx = x, cy = y - 1.0 / gamma;
  a.lateral = std::fabs(std::hypot(cx, cy) - r);
  double phi = std::atan2(cx, -sign * cy);  // swept angle from the vehicle's position
  if (phi < 0.0)
    phi += 2.0 * M_PI;
  a.s = r * phi;
  return a;
}

SafetyStop::SafetyStop(const SafetyStopConfig& config) : config_(config) { config_.validate(); }

double SafetyStop::stoppingDistance(double v) const
{
  return v * v / (2.0 * config_.braking_deceleration) + config_.stop_margin;
}

double SafetyStop::freeDistance(const ScanRanges& scan, double gamma) const
{
  const double width = config_.half_width + config_.corridor_margin;
  const double cl = std::cos(config_.laser_yaw), sl = std::sin(config_.laser_yaw);
  double free = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < scan.ranges.size(); ++i)
  {
    double r = scan.ranges[i];
    if (std::isnan(r) || r == std::numeric_limits<double>::infinity())
      continue;
    if (r == -std::numeric_limits<double>::infinity())
      r = scan.range_min;
    const double b = scan.angle_min + static_cast<double>(i) * scan.angle_increment;
    const double lx = r * std::cos(b), ly = r * std::sin(b);
    const double x = config_.laser_x + cl * lx - sl * ly, y = config_.laser_y + sl * lx + cl * ly;
    const ArcPosition a = arcPosition(x, y, gamma);
    if (a.lateral > width || a.s < 0.0)
      continue;
    free = std::min(free, std::max(0.0, a.s - config_.front));
  }
  return free;
}

double SafetyStop::limit(const ScanRanges& scan, double gamma, double speed) const
{
  return freeDistance(scan, gamma) <= stoppingDistance(speed) ? 0.0 : speed;
}

}  // namespace romeo
