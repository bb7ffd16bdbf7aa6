// A reference path for a follower: a polyline in the map frame (ENU, m), measured by arc length s (m)
// from its first point. ROS-free; the ROS layer fills it from a nav_msgs/Path.
#ifndef ROMEO_CORE_GUIDANCE_PATH_H
#define ROMEO_CORE_GUIDANCE_PATH_H

#include <cstddef>
#include <vector>

#include <Eigen/Core>

namespace romeo
{

/// A polyline with its arc lengths and the curvature at each vertex.
class Polyline
{
public:
  Polyline() = default;
  /// points: map (m). Consecutive duplicates are dropped; throws std::invalid_argument if fewer than two
  /// distinct points remain or a coordinate is not finite.
  explicit Polyline(const std::vector<Eigen::Vector2d>& points);

  bool empty() const { return points_.size() < 2; }
  double length() const { return s_.empty() ? 0.0 : s_.back(); }
  const std::vector<Eigen::Vector2d>& points() const { return points_; }
  /// Arc length (m) of vertex i.
  double sAt(std::size_t i) const { return s_[i]; }
  /// Curvature (1/m, + left) at vertex i: the turn there (rad) over the mean of the two adjacent
  /// segments' lengths, so a polyline sampled from a circle of radius R gives 1/R; 0 at both ends.
  double curvatureAt(std::size_t i) const { return kappa_[i]; }

  /// The point at arc length s; beyond the ends, on the first or last segment extended (so a lookahead
  /// past the end keeps the last heading).
  Eigen::Vector2d pointAt(double s) const;

  /// The arc length of the point of the path nearest to p among arc lengths in [from, from + window]
  /// (the earliest of equally near ones): a progress that never goes back and does not jump to a later
  /// pass of a path that crosses or returns to itself.
  double project(const Eigen::Vector2d& p, double from, double window) const;

  /// Distance (m) of p to the whole polyline.
  double distance(const Eigen::Vector2d& p) const;

private:
  std::vector<Eigen::Vector2d> points_;
  std::vector<double> s_;      ///< arc length of each vertex
  std::vector<double> kappa_;  ///< curvature at each vertex
};

}  // namespace romeo

#endif  // ROMEO_CORE_GUIDANCE_PATH_H
