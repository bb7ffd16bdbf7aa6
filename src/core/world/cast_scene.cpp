#include "romeo/core/world/cast_scene.h"

#include <algorithm>
#include <cmath>

namespace romeo
{
namespace
{
// Below this many bodies, testing each one (behind a bounding-sphere check) beats walking a grid.
constexpr std::size_t kGridFrom = 8;
// Grid cells: a few vehicle lengths; at most this many per axis (wider spreads get bigger cells).
constexpr double kCell = 4.0;
constexpr int kMaxCells = 256;
// Slack for comparisons of ranges computed along different paths (m).
constexpr double kSlack = 1e-6;
constexpr std::size_t kNone = static_cast<std::size_t>(-1);

// Ray entry into the vertical cylinder inscribed in the box, in the body frame (o, d): the interval of
// the lateral surface (a quadratic in the range) intersected with the slab of its heights.
SurfaceHit castCylinder(const PlacedBox& box, const Eigen::Vector3d& o, const Eigen::Vector3d& d, double max_range)
{
  const double r = 0.5 * (box.max.x() - box.min.x());
  const double fx = o.x() - 0.5 * (box.min.x() + box.max.x()), fy = o.y() - 0.5 * (box.min.y() + box.max.y());
  const double a = d.x() * d.x() + d.y() * d.y();
  const double c = fx * fx + fy * fy - r * r;
  double t_near = 0.0, t_far = max_range;
  bool lateral = false;  // the entry is through the side (else through a cap, or the origin is inside)
  if (a < 1e-30)
  {
    if (c > 0.0)
      return SurfaceHit{};  // a vertical ray beside the cylinder
  }
  else
  {
    const double hb = fx * d.x() + fy * d.y();  // half the linear coefficient
    const double disc = hb * hb - a * c;
    if (disc < 0.0)
      return SurfaceHit{};
    // The roots without cancellation: q carries the sign of hb, t0 t1 = c / a.
    const double q = -(hb + std::copysign(std::sqrt(disc), hb));
    double t0 = q / a, t1 = q != 0.0 ? c / q : -t0;
    if (t0 > t1)
      std::swap(t0, t1);
    if (t0 > t_near)
    {
      t_near = t0;
      lateral = true;
    }
    t_far = std::min(t_far, t1);
  }
  double sign = 0.0;  // of the cap's normal entered through
  if (std::fabs(d.z()) < 1e-15)
  {
    if (o.z() < box.min.z() || o.z() > box.max.z())
      return SurfaceHit{};
  }
  else
  {
    double z0 = (box.min.z() - o.z()) / d.z(), z1 = (box.max.z() - o.z()) / d.z();
    double s = -1.0;
    if (z0 > z1)
    {
      std::swap(z0, z1);
      s = 1.0;
    }
    if (z0 > t_near)
    {
      t_near = z0;
      lateral = false;
      sign = s;
    }
    t_far = std::min(t_far, z1);
  }
  if (t_near > t_far)
    return SurfaceHit{};
  SurfaceHit h;
  h.hit = true;
  h.range = t_near;
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  if (lateral)
    n = Eigen::Vector3d(fx + t_near * d.x(), fy + t_near * d.y(), 0.0);
  else if (sign != 0.0)
    n.z() = sign;
  else
    n = -d;  // origin inside the cylinder
  h.normal = (box.world_from_body.linear() * n).normalized();
  return h;
}

SurfaceHit castBoxFrom(const PlacedBox& box, const Eigen::Isometry3d& body_from_world, const Eigen::Vector3d& origin,
                       const Eigen::Vector3d& unit_dir, double max_range)
{
  // Slab test in the box's own frame, where the box is axis-aligned.
  const Eigen::Vector3d o = body_from_world * origin;
  const Eigen::Vector3d d = body_from_world.linear() * unit_dir;
  if (box.cylinder)
    return castCylinder(box, o, d, max_range);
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
}  // namespace

SurfaceHit castBox(const PlacedBox& box, const Eigen::Vector3d& origin, const Eigen::Vector3d& unit_dir,
                   double max_range)
{
  return castBoxFrom(box, box.world_from_body.inverse(), origin, unit_dir, max_range);
}

CastScene::CastScene(const RayCaster* world, std::vector<PlacedBox> bodies)
  : world_(world), bodies_(std::move(bodies))
{
  prepare();
  buildGrid();
}

CastScene::CastScene(const RayCaster* world, std::vector<PlacedBox> bodies, const Viewpoint& view)
  : world_(world), bodies_(std::move(bodies))
{
  // No grid: the sensor's rays start at the viewpoint; any other ray tests every body (the same answer).
  prepare();
  if (bodies_.size() < kGridFrom)
    return;
  std::vector<Eigen::Vector2d> centres;
  std::vector<double> radii;
  centres.reserve(bounds_.size());
  radii.reserve(bounds_.size());
  for (const Bound& p : bounds_)
  {
    centres.push_back(p.centre.head<2>());
    radii.push_back(p.disc);
  }
  view_ = ViewIndex(view.point.head<2>(), view.slack, centres, radii);
}

void CastScene::prepare()
{
  bounds_.reserve(bodies_.size());
  inverse_.reserve(bodies_.size());
  for (const PlacedBox& b : bodies_)
  {
    Bound p;
    inverse_.push_back(b.world_from_body.inverse());
    p.centre = b.world_from_body * (0.5 * (b.min + b.max));
    p.radius = 0.5 * (b.max - b.min).norm() * (1.0 + 1e-9) + kSlack;
    // The disc: a cylinder's radius plus how far its tilted axis leans out; a box's farthest corner
    // (the corners come in opposite pairs, so four of them).
    const Eigen::Vector3d half = 0.5 * (b.max - b.min);
    const Eigen::Matrix3d& r = b.world_from_body.linear();
    double disc = 0.0;
    if (b.cylinder)
      disc = half.x() + std::sqrt(r(0, 2) * r(0, 2) + r(1, 2) * r(1, 2)) * half.z();
    else
    {
      double far2 = 0.0;
      for (const double sy : { -1.0, 1.0 })
        for (const double sz : { -1.0, 1.0 })
        {
          const Eigen::Vector3d c = r * Eigen::Vector3d(half.x(), sy * half.y(), sz * half.z());
          far2 = std::max(far2, c.x() * c.x() + c.y() * c.y());
        }
      disc = std::sqrt(far2);
    }
    p.disc = disc * (1.0 + 1e-9) + kSlack;
    p.owner = b.owner;
    bounds_.push_back(p);
  }
}

void CastScene::buildGrid()
{
  double x0 = 0.0, x1 = 0.0, y0 = 0.0, y1 = 0.0;
  for (std::size_t i = 0; i < bounds_.size(); ++i)
  {
    const Bound& p = bounds_[i];
    x0 = i ? std::min(x0, p.centre.x() - p.disc) : p.centre.x() - p.disc;
    x1 = i ? std::max(x1, p.centre.x() + p.disc) : p.centre.x() + p.disc;
    y0 = i ? std::min(y0, p.centre.y() - p.disc) : p.centre.y() - p.disc;
    y1 = i ? std::max(y1, p.centre.y() + p.disc) : p.centre.y() + p.disc;
  }
  if (bodies_.size() < kGridFrom || !std::isfinite(x0 + x1 + y0 + y1))
    return;
  cell_ = std::max({ kCell, (x1 - x0) / kMaxCells, (y1 - y0) / kMaxCells });
  gx_ = x0;
  gy_ = y0;
  nx_ = std::max(1, static_cast<int>(std::ceil((x1 - x0) / cell_)));
  ny_ = std::max(1, static_cast<int>(std::ceil((y1 - y0) / cell_)));
  // Each body in every cell its disc's bounding square touches: count, then fill (CSR).
  auto cellRange = [&](const Bound& p, int& ix0, int& ix1, int& iy0, int& iy1) {
    auto clampX = [&](double v) { return std::max(0, std::min(nx_ - 1, static_cast<int>(std::floor(v)))); };
    auto clampY = [&](double v) { return std::max(0, std::min(ny_ - 1, static_cast<int>(std::floor(v)))); };
    ix0 = clampX((p.centre.x() - p.disc - gx_) / cell_);
    ix1 = clampX((p.centre.x() + p.disc - gx_) / cell_);
    iy0 = clampY((p.centre.y() - p.disc - gy_) / cell_);
    iy1 = clampY((p.centre.y() + p.disc - gy_) / cell_);
  };
  cell_start_.assign(static_cast<std::size_t>(nx_) * ny_ + 1, 0);
  int ix0, ix1, iy0, iy1;
  for (const Bound& p : bounds_)
  {
    cellRange(p, ix0, ix1, iy0, iy1);
    for (int iy = iy0; iy <= iy1; ++iy)
      for (int ix = ix0; ix <= ix1; ++ix)
        ++cell_start_[ix + nx_ * iy + 1];
  }
  for (std::size_t c = 1; c < cell_start_.size(); ++c)
    cell_start_[c] += cell_start_[c - 1];
  cell_items_.resize(cell_start_.back());
  std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t i = 0; i < bounds_.size(); ++i)
  {
    cellRange(bounds_[i], ix0, ix1, iy0, iy1);
    for (int iy = iy0; iy <= iy1; ++iy)
      for (int ix = ix0; ix <= ix1; ++ix)
        cell_items_[fill[ix + nx_ * iy]++] = static_cast<std::uint32_t>(i);
  }
}

void CastScene::castBody(std::size_t i, const Eigen::Vector3d& origin, const Eigen::Vector3d& unit_dir,
                         double max_range, SurfaceHit& best, std::size_t& best_index) const
{
  const SurfaceHit h = castBoxFrom(bodies_[i], inverse_[i], origin, unit_dir, max_range);
  if (h.hit && (h.range < best.range || (h.range == best.range && i < best_index)))
  {
    best = h;
    best_index = i;
  }
}

SurfaceHit CastScene::cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& unit_dir, double max_range,
                           int skip_owner) const
{
  // The nearest body first (ties: the earlier body), ...
  SurfaceHit body;
  std::size_t body_index = kNone;
  // Body i's bounds first (inline: most candidates end here), then its shape.
  const double dxy2 = unit_dir.x() * unit_dir.x() + unit_dir.y() * unit_dir.y();
  const auto consider = [&](std::size_t i) {
    const Bound& p = bounds_[i];
    if (p.owner == skip_owner && skip_owner >= 0)
      return;
    // In x-y the ray's line passes farther than the disc from its centre (a horizontal beam beside a
    // person, within the sphere's 0.9 m): without a square root, |v x d|^2 > disc^2 |d_xy|^2.
    const Eigen::Vector3d v = p.centre - origin;
    const double cross = v.x() * unit_dir.y() - v.y() * unit_dir.x();
    if (cross * cross > p.disc * p.disc * dxy2)
      return;
    // The body lies inside its bounding sphere: a ray that misses the sphere, or meets it only beyond the
    // nearest hit so far, cannot hit it first.
    const double along = v.dot(unit_dir);
    const double off2 = v.squaredNorm() - along * along;
    if (off2 > p.radius * p.radius || along - p.radius > std::min(max_range, body.range) + kSlack)
      return;
    if (along + p.radius < 0.0 && v.squaredNorm() > p.radius * p.radius)
      return;  // behind the origin
    castBody(i, origin, unit_dir, max_range, body, body_index);
  };
  const std::uint32_t *first = nullptr, *last = nullptr;
  if (view_.candidates(origin, unit_dir, &first, &last))
  {
    for (const std::uint32_t* k = first; k != last; ++k)
      consider(*k);
  }
  else if (nx_ == 0)
  {
    for (std::size_t i = 0; i < bodies_.size(); ++i)
      consider(i);
  }
  else if (max_range >= 0.0 && origin.allFinite() && unit_dir.allFinite())
  {
    // The ray's path in x-y over the grid: clip to it, then step cell by cell, nearest first.
    const double o[2] = { origin.x() - gx_, origin.y() - gy_ };
    const double d[2] = { unit_dir.x(), unit_dir.y() };
    const double size[2] = { nx_ * cell_, ny_ * cell_ };
    double t0 = 0.0, t1 = max_range;
    bool inside = true;
    for (int a = 0; a < 2 && inside; ++a)
    {
      if (std::fabs(d[a]) < 1e-300)
      {
        inside = o[a] >= 0.0 && o[a] <= size[a];
        continue;
      }
      double ta = -o[a] / d[a], tb = (size[a] - o[a]) / d[a];
      if (ta > tb)
        std::swap(ta, tb);
      t0 = std::max(t0, ta);
      t1 = std::min(t1, tb);
    }
    if (inside && t0 <= t1)
    {
      const int n[2] = { nx_, ny_ };
      int c[2], step[2];
      double next[2], delta[2];
      for (int a = 0; a < 2; ++a)
      {
        c[a] = std::max(0, std::min(n[a] - 1, static_cast<int>(std::floor((o[a] + t0 * d[a]) / cell_))));
        step[a] = d[a] > 0.0 ? 1 : (d[a] < 0.0 ? -1 : 0);
        next[a] = step[a] == 0 ? HUGE_VAL : ((c[a] + (step[a] > 0 ? 1 : 0)) * cell_ - o[a]) / d[a];
        delta[a] = step[a] == 0 ? HUGE_VAL : cell_ / std::fabs(d[a]);
      }
      double entry = t0;
      for (;;)
      {
        const std::size_t cell = static_cast<std::size_t>(c[0]) + static_cast<std::size_t>(nx_) * c[1];
        for (std::uint32_t k = cell_start_[cell]; k < cell_start_[cell + 1]; ++k)
          consider(cell_items_[k]);
        const int a = next[0] < next[1] ? 0 : 1;
        entry = next[a];
        // A body hit lies in a cell the ray enters at or before the hit: once the next cell starts
        // beyond the nearest hit so far (or the range), nothing nearer can follow.
        if (entry > t1 + kSlack || entry > body.range + kSlack)
          break;
        c[a] += step[a];
        next[a] += delta[a];
        if (c[a] < 0 || c[a] >= n[a])
          break;
      }
    }
  }
  // ... then the world, only as far as that body: on a tie the world wins, as it is tested first.
  if (world_)
  {
    const double reach = body_index == kNone ? max_range : std::min(max_range, body.range + kSlack);
    const RayHit r = world_->cast(origin, unit_dir, reach);
    if (r.hit && (body_index == kNone || r.range <= body.range))
    {
      SurfaceHit best;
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
      return best;
    }
  }
  return body;
}

}  // namespace romeo
