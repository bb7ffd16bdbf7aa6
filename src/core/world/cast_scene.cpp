#include "romeo/core/world/cast_scene.h"

#include <cmath>

namespace romeo
{

SurfaceHit castBox(const PlacedBox& box, const Eigen::Vector3d& origin, const Eigen::Vector3d& unit_dir,
                   double max_range)
{
  // Slab test in the box's own frame, where the box is axis-aligned.
  const Eigen::Isometry3d body_from_world = box.world_from_body.inverse();
  const Eigen::Vector3d o = body_from_world * origin;
  const Eigen::Vector3d d = body_from_world.linear() * unit_dir;
  double t_near = 0.0, t_far = max_range;
  int axis = -1;
  double sign = 0.0;
  for (int i = 0; i < 3; ++i)
  {
    if (std::fabs(d[i]) < 1e-15)
    {
      if (o[i] < box.min[i] || o[i] > box.max[i])
        return SurfaceHit{};
      continue;
    }
    double t0 = (box.min[i] - o[i]) / d[i], t1 = (box.max[i] - o[i]) / d[i];
    double s = -1.0;  // entering through the min face: outward normal points to -axis
    if (t0 > t1)
    {
      std::swap(t0, t1);
      s = 1.0;
    }
    if (t0 > t_near)
    {
      t_near = t0;
      axis = i;
      sign = s;
    }
    t_far = std::min(t_far, t1);
    if (t_near > t_far)
      return SurfaceHit{};
  }
  SurfaceHit h;
  h.hit = true;
  h.range = t_near;
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  if (axis >= 0)
    n[axis] = sign;
  else
    n = -d;  // origin inside the box
  h.normal = (box.world_from_body.linear() * n).normalized();
  return h;
}

CastScene::CastScene(const RayCaster* world, std::vector<PlacedBox> bodies)
  : world_(world), bodies_(std::move(bodies))
{
}

SurfaceHit CastScene::cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& unit_dir, double max_range,
                           int skip_owner) const
{
  SurfaceHit best;
  if (world_)
  {
    const RayHit r = world_->cast(origin, unit_dir, max_range);
    if (r.hit)
    {
      best.hit = true;
      best.range = r.range;
      // The face the ray entered through is the one the entry point lies on: the axis where the
      // entry point is furthest from the voxel centre (half a voxel); its normal faces the ray.
      const Eigen::Vector3d p = origin + r.range * unit_dir;
      const Eigen::Vector3d rel = p - r.voxel_center;
      int axis = 0;
      rel.cwiseAbs().maxCoeff(&axis);
      best.normal = Eigen::Vector3d::Zero();
      best.normal[axis] = unit_dir[axis] > 0.0 ? -1.0 : 1.0;
      if (r.range == 0.0)
        best.normal = -unit_dir;
    }
  }
  for (const PlacedBox& b : bodies_)
  {
    if (b.owner == skip_owner && skip_owner >= 0)
      continue;
    const SurfaceHit h = castBox(b, origin, unit_dir, std::min(max_range, best.range));
    if (h.hit && h.range < best.range)
      best = h;
  }
  return best;
}

}  // namespace romeo
