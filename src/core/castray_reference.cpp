#include "romeo/core/castray_reference.h"

#include <algorithm>
#include <cmath>

namespace romeo
{
namespace
{
// GCC 12.2 at -O2 can fold a double -> float -> double round trip into the original double (an SLP
// vectoriser bug seen in exactly this pattern); a volatile float pins the rounded value.
float toFloat(double x)
{
  volatile float f = static_cast<float>(x);
  return f;
}
}  // namespace

ReferenceRay makeReferenceRay(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction)
{
  ReferenceRay r;
  const float ox = toFloat(origin.x()), oy = toFloat(origin.y()), oz = toFloat(origin.z());
  r.origin_f = octomap::point3d(ox, oy, oz);
  r.dir_f = octomap::point3d(toFloat(direction.x()), toFloat(direction.y()), toFloat(direction.z()));
  const octomap::point3d used = r.dir_f.normalized();
  r.origin = Eigen::Vector3d(ox, oy, oz);
  r.dir = Eigen::Vector3d(used.x(), used.y(), used.z());
  return r;
}

double voxelEntryRange(const ReferenceRay& ray, const Eigen::Vector3d& centre, double resolution)
{
  double t0 = 0.0;
  for (int a = 0; a < 3; ++a)
    if (ray.dir[a] != 0.0)
    {
      const double ta = (centre[a] - 0.5 * resolution - ray.origin[a]) / ray.dir[a];
      const double tb = (centre[a] + 0.5 * resolution - ray.origin[a]) / ray.dir[a];
      t0 = std::max(t0, std::min(ta, tb));
    }
  return t0;
}

double voxelExitRange(const ReferenceRay& ray, const Eigen::Vector3d& centre, double resolution)
{
  double t1 = INFINITY;
  for (int a = 0; a < 3; ++a)
    if (ray.dir[a] != 0.0)
    {
      const double ta = (centre[a] - 0.5 * resolution - ray.origin[a]) / ray.dir[a];
      const double tb = (centre[a] + 0.5 * resolution - ray.origin[a]) / ray.dir[a];
      t1 = std::min(t1, std::max(ta, tb));
    }
  return t1;
}

ReferenceHit castRayReference(const octomap::OcTree& tree, const ReferenceRay& ray, double max_range)
{
  const double res = tree.getResolution();
  octomap::point3d end;
  const bool raw = tree.castRay(ray.origin_f, ray.dir_f, end, true, max_range + std::sqrt(3.0) * res);
  ReferenceHit h;
  h.key = tree.coordToKey(end);
  h.end = Eigen::Vector3d(end.x(), end.y(), end.z());
  if (raw)
  {
    // The centre from the key in double (the float end point would add ~1e-6 m of noise).
    const Eigen::Vector3d c(tree.keyToCoord(h.key[0]), tree.keyToCoord(h.key[1]), tree.keyToCoord(h.key[2]));
    h.range = voxelEntryRange(ray, c, res);
  }
  h.hit = raw && h.range <= max_range;
  return h;
}

}  // namespace romeo
