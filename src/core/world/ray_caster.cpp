// RayCaster queries: argument checks, the start voxel (as octomap's coordToKey computes it) and
// clipping to the grid. The traversal itself is in ray_caster_march.cpp, construction in
// ray_caster_build.cpp.
#include "romeo/core/world/ray_caster.h"

#include <algorithm>
#include <cmath>

namespace romeo
{
namespace
{
constexpr int kTreeMaxVal = 32768;
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

bool RayCaster::voxel(int ix, int iy, int iz) const
{
  const std::size_t si = static_cast<std::size_t>(ix >> 4) +
                         static_cast<std::size_t>(ns_[0]) * ((iy >> 4) + static_cast<std::size_t>(ns_[1]) * (iz >> 4));
  const unsigned b = ((ix >> 2) & 3) | (((iy >> 2) & 3) << 2) | (((iz >> 2) & 3) << 4);
  if (!((masks_[si] >> b) & 1))
    return false;
  const unsigned bit = (ix & 3) | ((iy & 3) << 2) | ((iz & 3) << 4);
  return (bricks_[bases_[si] + b] >> bit) & 1;
}

double RayCaster::trace(const Eigen::Vector3d& origin, const Eigen::Vector3d& unit_dir, double max_range,
                        int idx[3]) const
{
  if (!(max_range >= 0.0) || !origin.allFinite() || !unit_dir.allFinite())
    return -1.0;
  double d[3] = { unit_dir.x(), unit_dir.y(), unit_dir.z() };
  const double n2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
  const bool zero_length = n2 == 0.0 || max_range == 0.0;
  // Leave nearly-unit vectors alone: renormalising a float-normalised direction in double would
  // move it by ~1e-7 and break ties differently from castRay.
  if (n2 != 0.0 && std::abs(n2 - 1.0) > 2e-6)
  {
    const double inv = 1.0 / std::sqrt(n2);
    for (double& c : d)
      c *= inv;
  }

  bool inside = true;
  for (int a = 0; a < 3; ++a)
  {
    // floor(coord * resolution_factor), as octomap's coordToKey; clamped first so that absurd
    // coordinates cannot overflow the int conversion, and without a libm call.
    const double v = std::max(-1e9, std::min(1e9, origin[a] * resolution_factor_));
    int k = static_cast<int>(v);
    k -= k > v;
    idx[a] = k + (kTreeMaxVal - key_min_[a]);
    inside = inside && static_cast<unsigned>(idx[a]) < static_cast<unsigned>(n_[a]);
  }
  if (inside)
  {
    if (voxel(idx[0], idx[1], idx[2]))
      return 0.0;
    if (zero_length)
      return -1.0;
    return march(origin, d, 0.0, max_range, idx);
  }
  if (config_.unknown_space == UnknownSpace::Occupied)
    return 0.0;  // the origin is in unknown space, which counts as occupied
  if (zero_length)
    return -1.0;
  return traceOutside(origin, d, max_range, idx);
}

double RayCaster::traceOutside(const Eigen::Vector3d& origin, const double d[3], double max_range, int idx[3]) const
{
  // Slab clipping to the grid box: outside it everything is free, so start where the ray enters.
  double t0 = 0.0;
  double t1 = max_range;
  int entry_axis = -1;
  for (int a = 0; a < 3; ++a)
  {
    const double lo = grid_min_[a];
    const double hi = grid_min_[a] + n_[a] * resolution_;
    if (d[a] == 0.0)
    {
      if (origin[a] < lo || origin[a] > hi)
        return -1.0;
      continue;
    }
    double ta = (lo - origin[a]) / d[a];
    double tb = (hi - origin[a]) / d[a];
    if (ta > tb)
      std::swap(ta, tb);
    if (ta > t0)
    {
      t0 = ta;
      entry_axis = a;
    }
    t1 = std::min(t1, tb);
  }
  if (!(t0 <= t1) || n_[0] == 0 || t0 > kMaxRange)
    return -1.0;
  for (int a = 0; a < 3; ++a)
  {
    if (a == entry_axis)
    {
      idx[a] = d[a] > 0.0 ? 0 : n_[a] - 1;
      continue;
    }
    const double g = std::floor((origin[a] + t0 * d[a] - grid_min_[a]) * resolution_factor_);
    idx[a] = static_cast<int>(std::max(0.0, std::min(static_cast<double>(n_[a] - 1), g)));
  }
  if (voxel(idx[0], idx[1], idx[2]))
    return t0;
  return march(origin, d, t0, max_range, idx);
}

RayHit RayCaster::makeHit(double t, const int idx[3]) const
{
  RayHit h;
  h.hit = true;
  h.range = t;
  for (int a = 0; a < 3; ++a)
  {
    const int k = std::min(65535, std::max(0, idx[a] + key_min_[a]));
    h.key[a] = static_cast<octomap::key_type>(k);
    h.voxel_center[a] = (static_cast<double>(k - kTreeMaxVal) + 0.5) * resolution_;
  }
  return h;
}

RayHit RayCaster::cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& unit_dir, double max_range) const
{
  int idx[3];
  const double t = trace(origin, unit_dir, max_range, idx);
  return t >= 0.0 ? makeHit(t, idx) : RayHit();
}

double RayCaster::castRange(const Eigen::Vector3d& origin, const Eigen::Vector3d& unit_dir, double max_range) const
{
  int idx[3];
  const double t = trace(origin, unit_dir, max_range, idx);
  return t >= 0.0 ? t : kInf;
}

void RayCaster::castMany(const Eigen::Vector3d& origin, const Eigen::Vector3d* dirs, std::size_t count,
                         double max_range, RayHit* out) const
{
  for (std::size_t i = 0; i < count; ++i)
    out[i] = cast(origin, dirs[i], max_range);
}

void RayCaster::castRanges(const Eigen::Vector3d& origin, const Eigen::Vector3d* dirs, std::size_t count,
                           double max_range, double* ranges) const
{
  for (std::size_t i = 0; i < count; ++i)
    ranges[i] = castRange(origin, dirs[i], max_range);
}

void RayCaster::castRanges(const Eigen::Vector3d& origin, const std::vector<Eigen::Vector3d>& dirs,
                           double max_range, std::vector<double>& ranges) const
{
  ranges.resize(dirs.size());
  castRanges(origin, dirs.data(), dirs.size(), max_range, ranges.data());
}

bool RayCaster::isOccupied(const Eigen::Vector3d& point) const
{
  if (!point.allFinite())
    return false;
  int g[3];
  bool inside = true;
  for (int a = 0; a < 3; ++a)
  {
    const double k = std::floor(point[a] * resolution_factor_) + (kTreeMaxVal - key_min_[a]);
    inside = inside && k >= 0.0 && k < n_[a];
    g[a] = inside ? static_cast<int>(k) : 0;
  }
  return inside ? voxel(g[0], g[1], g[2]) : config_.unknown_space == UnknownSpace::Occupied;
}

bool RayCaster::isOccupied(const octomap::OcTreeKey& key) const
{
  const int g[3] = { key[0] - key_min_[0], key[1] - key_min_[1], key[2] - key_min_[2] };
  return inGrid(g[0], g[1], g[2]) ? voxel(g[0], g[1], g[2]) : config_.unknown_space == UnknownSpace::Occupied;
}

Eigen::Vector3d RayCaster::gridMin() const
{
  return Eigen::Vector3d(grid_min_[0], grid_min_[1], grid_min_[2]);
}

Eigen::Vector3d RayCaster::gridMax() const
{
  return gridMin() + resolution_ * Eigen::Vector3d(n_[0], n_[1], n_[2]);
}

}  // namespace romeo
