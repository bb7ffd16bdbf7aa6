// The bodies a ray can meet when every ray of a sensor starts near one point (a laser's sweep, a sonar
// ring): each body's bounding disc, seen from anywhere within `slack` of the viewpoint, covers an interval
// of directions in x-y, and the bodies are binned by direction. A ray then tests only the bodies of its
// direction's bin, instead of walking a grid over all of them. World frame (ENU), metres.
#ifndef ROMEO_CORE_WORLD_VIEW_INDEX_H
#define ROMEO_CORE_WORLD_VIEW_INDEX_H

#include <algorithm>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace romeo
{

/// Bodies binned by the direction (in x-y) under which rays from near a viewpoint can meet them.
class ViewIndex
{
public:
  /// Covers no ray.
  ViewIndex() = default;
  /// viewpoint (x-y, m); slack (m, >= 0): how far from it the rays may start; body i's bounding disc in
  /// x-y: centres[i] (m), radii[i] (m).
  ViewIndex(const Eigen::Vector2d& viewpoint, double slack, const std::vector<Eigen::Vector2d>& centres,
            const std::vector<double>& radii);

  /// The bodies (indices, ascending) a ray from origin along dir can meet: [*begin, *end). False when the
  /// index does not answer for this ray (no index, origin beyond the slack, a vertical ray). Inline: it is
  /// asked once per ray.
  bool candidates(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir, const std::uint32_t** begin,
                  const std::uint32_t** end) const
  {
    if (!built_ || !(dir.x() * dir.x() + dir.y() * dir.y() > 1e-24) || !dir.allFinite())
      return false;
    if (!((origin.head<2>() - viewpoint_).squaredNorm() <= slack2_))
      return false;
    const std::size_t k = bin(dir.x(), dir.y());
    *begin = items_.data() + start_[k];
    *end = items_.data() + start_[k + 1];
    return true;
  }


private:
  static constexpr std::size_t kBins = 512;
  /// A monotonic stand-in for the direction's angle, in [0, 4) counter-clockwise from +x (a quarter per
  /// quadrant): one division where atan2 would cost a few times more per ray. (x, y) must not be (0, 0).
  static double pseudoAngle(double x, double y)
  {
    if (y >= 0.0)
      return x >= 0.0 ? y / (x + y) : 1.0 + (-x) / (y - x);
    return x < 0.0 ? 2.0 + (-y) / (-x - y) : 3.0 + x / (x - y);
  }
  static std::size_t bin(double x, double y)
  {
    const double p = pseudoAngle(x, y);
    return std::min(kBins - 1, static_cast<std::size_t>(p * (kBins / 4.0)));
  }

  bool built_ = false;
  Eigen::Vector2d viewpoint_ = Eigen::Vector2d::Zero();
  double slack_ = 0.0;
  double slack2_ = 0.0;  ///< slack_ squared
  std::vector<std::uint32_t> start_, items_;  ///< bin k holds items_[start_[k] .. start_[k + 1])
};

}  // namespace romeo

#endif  // ROMEO_CORE_WORLD_VIEW_INDEX_H
