#include "romeo/core/guidance/pure_pursuit.h"

#include <algorithm>
#include <cmath>

#include "romeo/core/common/config_check.h"

namespace romeo
{

void PurePursuitConfig::validate() const
{
  requirePositive("lookahead_min", lookahead_min);
  requireNonNegative("lookahead_gain", lookahead_gain);
  requireFinite("lookahead_max", lookahead_max);
  if (lookahead_max < lookahead_min)
    throw ConfigError("lookahead_max", "must be >= lookahead_min (" + std::to_string(lookahead_min) + ", got " +
                                           std::to_string(lookahead_max) + ")");
  requirePositive("max_curvature", max_curvature);
  requirePositive("max_speed", max_speed);
  requirePositive("max_lateral_acceleration", max_lateral_acceleration);
  requirePositive("braking_deceleration", braking_deceleration);
  requireNonNegative("goal_tolerance", goal_tolerance);
  requireNonNegative("speed_lag", speed_lag);
  requirePositive("search_window", search_window);
}

PurePursuit::PurePursuit(const PurePursuitConfig& config) : config_(config) { config_.validate(); }

void PurePursuit::setPath(const Polyline& path)
{
  path_ = path;
  reset();
}

double PurePursuit::speedLimit(double s, double gamma, double measured) const
{
  const double a_lat = config_.max_lateral_acceleration, a_b = config_.braking_deceleration;
  double v = config_.max_speed;
  if (std::fabs(gamma) > 0.0)
    v = std::min(v, std::sqrt(a_lat / std::fabs(gamma)));
  const auto& pts = path_.points();
  for (std::size_t i = 1; i + 1 < pts.size(); ++i)
  {
    const double k = std::fabs(path_.curvatureAt(i));
    if (path_.sAt(i) < s || k == 0.0)
      continue;
    const double v_i = std::sqrt(a_lat / k);
    v = std::min(v, std::sqrt(v_i * v_i + 2.0 * a_b * (path_.sAt(i) - s)));
  }
  const double left = path_.length() - config_.goal_tolerance - s - config_.speed_lag * std::fabs(measured);
  return std::min(v, std::sqrt(2.0 * a_b * std::max(0.0, left)));
}

PursuitCommand PurePursuit::command(const Pose2& pose, double speed)
{
  PursuitCommand c;
  if (path_.empty())
    return c;
  const Eigen::Vector2d p(pose.x, pose.y);
  // The first command after a new path or a reset finds the vehicle anywhere on it (the earliest of
  // equally near points: the start of a loop); later ones only within search_window past the progress.
  const double window = located_ ? config_.search_window : path_.length();
  progress_ = std::max(progress_, path_.project(p, progress_, window));
  located_ = true;
  c.progress = progress_;
  c.lookahead = std::clamp(config_.lookahead_min + config_.lookahead_gain * std::fabs(speed), config_.lookahead_min,
                           config_.lookahead_max);
  c.goal = path_.pointAt(progress_ + c.lookahead);
  if (path_.length() - progress_ <= config_.goal_tolerance)
  {
    c.done = true;
    c.curvature = last_curvature_;
    return c;
  }
  // The goal in the vehicle's frame (x forward, y left): sin(alpha) / l = y / l^2.
  const Eigen::Vector2d d = c.goal - p;
  const double cy = std::cos(pose.yaw), sy = std::sin(pose.yaw);
  const double fx = cy * d.x() + sy * d.y(), fy = -sy * d.x() + cy * d.y();
  const double l2 = fx * fx + fy * fy;
  const double gamma = l2 > 0.0 ? 2.0 * fy / l2 : 0.0;
  c.curvature = std::clamp(gamma, -config_.max_curvature, config_.max_curvature);
  c.speed = speedLimit(progress_, c.curvature, speed);
  last_curvature_ = c.curvature;
  return c;
}

}  // namespace romeo
