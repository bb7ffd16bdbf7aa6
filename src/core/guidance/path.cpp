#include "romeo/core/guidance/path.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace romeo
{

Polyline::Polyline(const std::vector<Eigen::Vector2d>& points)
{
  for (const Eigen::Vector2d& p : points)
  {
    if (!std::isfinite(p.x()) || !std::isfinite(p.y()))
      throw std::invalid_argument("path: a point is not finite");
    if (points_.empty() || (p - points_.back()).norm() > 1e-9)
      points_.push_back(p);
  }
  if (points_.size() < 2)
    throw std::invalid_argument("path: fewer than two distinct points");
  s_.assign(points_.size(), 0.0);
  for (std::size_t i = 1; i < points_.size(); ++i)
    s_[i] = s_[i - 1] + (points_[i] - points_[i - 1]).norm();
  kappa_.assign(points_.size(), 0.0);
  for (std::size_t i = 1; i + 1 < points_.size(); ++i)
  {
    const Eigen::Vector2d a = points_[i] - points_[i - 1], b = points_[i + 1] - points_[i];
    const double turn = std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b));
    kappa_[i] = turn / (0.5 * (a.norm() + b.norm()));
  }
}

Eigen::Vector2d Polyline::pointAt(double s) const
{
  // The segment holding s (the first or last one beyond the ends), then linear along it.
  const std::size_t n = points_.size();
  std::size_t i = std::upper_bound(s_.begin(), s_.end(), s) - s_.begin();
  i = std::min(std::max<std::size_t>(i, 1), n - 1);
  const double len = s_[i] - s_[i - 1];
  return points_[i - 1] + (points_[i] - points_[i - 1]) * ((s - s_[i - 1]) / len);
}

double Polyline::project(const Eigen::Vector2d& p, double from, double window) const
{
  from = std::min(std::max(from, 0.0), length());
  const double to = std::min(from + window, length());
  double best_s = from, best_d = (pointAt(from) - p).squaredNorm();
  for (std::size_t i = 1; i < points_.size(); ++i)
  {
    if (s_[i] < from || s_[i - 1] > to)
      continue;
    const Eigen::Vector2d a = points_[i - 1], d = points_[i] - points_[i - 1];
    const double len = s_[i] - s_[i - 1];
    double u = s_[i - 1] + len * std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
    u = std::clamp(u, from, to);
    const double dist = (pointAt(u) - p).squaredNorm();
    if (dist < best_d)
    {
      best_d = dist;
      best_s = u;
    }
  }
  return best_s;
}

double Polyline::distance(const Eigen::Vector2d& p) const
{
  return (pointAt(project(p, 0.0, length())) - p).norm();
}

}  // namespace romeo
