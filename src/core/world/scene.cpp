// Scene validation and voxelisation. Every primitive becomes one or two convex solids (oriented
// box, vertical cylinder, sphere); a cube of voxels is Occupied when one solid contains all its
// voxel centres (for a convex solid: the 8 corner centres), Unknown when no solid's bounding box
// reaches its centres, Mixed otherwise. Candidate lists per depth keep the cost near the surface.
#include "romeo/core/world/scene.h"

#include <cmath>

#include <Eigen/Geometry>
#include <octomap/OcTree.h>

#include "romeo/core/common/config_check.h"
#include "romeo/core/world/octree_builder.h"

namespace romeo
{
namespace
{
// Centres exactly on a surface count as inside; this keeps voxel-aligned faces (e.g. a façade at
// y = 20.0 m with 0.1 m voxels) away from rounding trouble.
constexpr double kEps = 1e-9;

struct Solid
{
  enum class Kind
  {
    Box,
    Cylinder,
    Sphere
  };
  Kind kind = Kind::Box;
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();  // box: columns are its unit axes (world)
  Eigen::Vector3d half = Eigen::Vector3d::Zero();      // box: half extents; cylinder: (r, r, h/2); sphere: (r, r, r)
  Eigen::Vector3d lo, hi;                              // world bounding box

  bool contains(const Eigen::Vector3d& p) const
  {
    const Eigen::Vector3d q = p - center;
    switch (kind)
    {
      case Kind::Box:
      {
        const Eigen::Vector3d l = axes.transpose() * q;
        return std::abs(l.x()) <= half.x() + kEps && std::abs(l.y()) <= half.y() + kEps &&
               std::abs(l.z()) <= half.z() + kEps;
      }
      case Kind::Cylinder:
        return q.x() * q.x() + q.y() * q.y() <= (half.x() + kEps) * (half.x() + kEps) &&
               std::abs(q.z()) <= half.z() + kEps;
      case Kind::Sphere:
        return q.squaredNorm() <= (half.x() + kEps) * (half.x() + kEps);
    }
    return false;
  }

  bool containsBox(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const
  {
    for (int i = 0; i < 8; ++i)
      if (!contains(Eigen::Vector3d((i & 1) ? b.x() : a.x(), (i & 2) ? b.y() : a.y(), (i & 4) ? b.z() : a.z())))
        return false;
    return true;
  }

  bool misses(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const
  {
    return (hi.array() + kEps < a.array()).any() || (lo.array() - kEps > b.array()).any();
  }

  void finish()
  {
    Eigen::Vector3d extent;
    if (kind == Kind::Box)
      extent = axes.cwiseAbs() * half;
    else
      extent = half;
    lo = center - extent;
    hi = center + extent;
  }
};

Solid orientedBox(const Eigen::Vector3d& center, const Eigen::Matrix3d& axes, const Eigen::Vector3d& half)
{
  Solid s;
  s.kind = Solid::Kind::Box;
  s.center = center;
  s.axes = axes;
  s.half = half;
  s.finish();
  return s;
}

Solid cylinder(const Eigen::Vector2d& c, double base, double radius, double height)
{
  Solid s;
  s.kind = Solid::Kind::Cylinder;
  s.center = Eigen::Vector3d(c.x(), c.y(), base + 0.5 * height);
  s.half = Eigen::Vector3d(radius, radius, 0.5 * height);
  s.finish();
  return s;
}

Solid sphere(const Eigen::Vector3d& c, double radius)
{
  Solid s;
  s.kind = Solid::Kind::Sphere;
  s.center = c;
  s.half = Eigen::Vector3d::Constant(radius);
  s.finish();
  return s;
}

Eigen::Matrix3d yawAxes(double yaw)
{
  return Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

std::vector<Solid> solidsOf(const Scene& scene)
{
  std::vector<Solid> out;
  if (scene.ground.enabled)
  {
    // Wider than the bounds on purpose: the builder clips to them.
    const Eigen::Vector3d c(0.5 * (scene.bounds_min.x() + scene.bounds_max.x()),
                            0.5 * (scene.bounds_min.y() + scene.bounds_max.y()),
                            scene.ground.top - 0.5 * scene.ground.thickness);
    const Eigen::Vector3d half(0.5 * (scene.bounds_max.x() - scene.bounds_min.x()) + 1.0,
                               0.5 * (scene.bounds_max.y() - scene.bounds_min.y()) + 1.0, 0.5 * scene.ground.thickness);
    out.push_back(orientedBox(c, Eigen::Matrix3d::Identity(), half));
  }
  for (const BoxPrimitive& b : scene.boxes)
    out.push_back(orientedBox(Eigen::Vector3d(b.center.x(), b.center.y(), b.base + 0.5 * b.size.z()), yawAxes(b.yaw),
                              0.5 * b.size));
  for (const CylinderPrimitive& c : scene.cylinders)
    out.push_back(cylinder(c.center, c.base, c.radius, c.height));
  for (const WallPrimitive& w : scene.walls)
  {
    const Eigen::Vector2d d = w.end - w.start;
    const Eigen::Vector2d m = 0.5 * (w.start + w.end);
    out.push_back(orientedBox(Eigen::Vector3d(m.x(), m.y(), w.base + 0.5 * w.height),
                              yawAxes(std::atan2(d.y(), d.x())),
                              Eigen::Vector3d(0.5 * d.norm(), 0.5 * w.thickness, 0.5 * w.height)));
  }
  for (const RampPrimitive& r : scene.ramps)
  {
    const Eigen::Vector3d u = (r.end - r.start).normalized();
    const Eigen::Vector3d w = Eigen::Vector3d(-u.y(), u.x(), 0.0).normalized();  // horizontal, to the left
    const Eigen::Vector3d n = u.cross(w);                                        // up, normal to the top
    Eigen::Matrix3d axes;
    axes << u, w, n;
    out.push_back(orientedBox(0.5 * (r.start + r.end) - 0.5 * r.thickness * n, axes,
                              Eigen::Vector3d(0.5 * (r.end - r.start).norm(), 0.5 * r.width, 0.5 * r.thickness)));
  }
  for (const TreePrimitive& t : scene.trees)
  {
    out.push_back(cylinder(t.position, t.base, t.trunk_radius, t.trunk_height));
    out.push_back(sphere(Eigen::Vector3d(t.position.x(), t.position.y(), t.base + t.trunk_height + t.crown_radius),
                         t.crown_radius));
  }
  return out;
}

class SceneClassifier : public CubeClassifier
{
public:
  SceneClassifier(std::vector<Solid> solids, double resolution)
    : solids_(std::move(solids)), resolution_(resolution), candidates_(17)
  {
  }

  CubeClass classify(const KeyCube& cube) override
  {
    const Eigen::Vector3d a(keyCenter(cube.min[0], resolution_), keyCenter(cube.min[1], resolution_),
                            keyCenter(cube.min[2], resolution_));
    const Eigen::Vector3d b = a + Eigen::Vector3d::Constant((cube.size - 1) * resolution_);
    std::vector<int>& mine = candidates_[cube.depth];
    mine.clear();
    const std::size_t parent_count = cube.depth == 0 ? solids_.size() : candidates_[cube.depth - 1].size();
    bool full = false;
    for (std::size_t j = 0; j < parent_count; ++j)
    {
      const int i = cube.depth == 0 ? static_cast<int>(j) : candidates_[cube.depth - 1][j];
      const Solid& s = solids_[i];
      if (s.misses(a, b))
        continue;
      if (cube.size == 1)
      {
        if (s.contains(a))
          return CubeClass::Occupied;
        continue;
      }
      // No early return: the builder subdivides a full cube that sticks out of the scene bounds,
      // and its children then need this depth's complete candidate list.
      full = full || s.containsBox(a, b);
      mine.push_back(i);
    }
    if (full)
      return CubeClass::Occupied;
    return cube.size == 1 || mine.empty() ? CubeClass::Unknown : CubeClass::Mixed;
  }

private:
  std::vector<Solid> solids_;
  double resolution_;
  std::vector<std::vector<int>> candidates_;  // per depth: solids that may reach into the cube
};

std::string name(const std::string& label, const char* list, std::size_t i)
{
  return label.empty() ? std::string(list) + "[" + std::to_string(i) + "]" : label;
}

void requireFinite2(const std::string& param, const Eigen::Vector2d& v)
{
  requireFinite(param, v.x());
  requireFinite(param, v.y());
}

void requireFinite3(const std::string& param, const Eigen::Vector3d& v)
{
  for (int a = 0; a < 3; ++a)
    requireFinite(param, v[a]);
}
}  // namespace

void Scene::validate() const
{
  requirePositive("resolution", resolution);
  requireFinite3("bounds_min", bounds_min);
  requireFinite3("bounds_max", bounds_max);
  for (int a = 0; a < 3; ++a)
    if (!(bounds_max[a] > bounds_min[a]))
      throw ConfigError("bounds_max", "must exceed bounds_min on every axis");
  keyBoxFromBounds("bounds_max", bounds_min, bounds_max, resolution);
  if (ground.enabled)
  {
    requireFinite("ground.top", ground.top);
    requirePositive("ground.thickness", ground.thickness);
  }
  for (std::size_t i = 0; i < boxes.size(); ++i)
  {
    const BoxPrimitive& b = boxes[i];
    const std::string n = name(b.label, "boxes", i);
    requireFinite2(n + ".center", b.center);
    requireFinite(n + ".base", b.base);
    for (int a = 0; a < 3; ++a)
      requirePositive(n + ".size", b.size[a]);
    requireFinite(n + ".yaw", b.yaw);
  }
  for (std::size_t i = 0; i < cylinders.size(); ++i)
  {
    const CylinderPrimitive& c = cylinders[i];
    const std::string n = name(c.label, "cylinders", i);
    requireFinite2(n + ".center", c.center);
    requireFinite(n + ".base", c.base);
    requirePositive(n + ".radius", c.radius);
    requirePositive(n + ".height", c.height);
  }
  for (std::size_t i = 0; i < walls.size(); ++i)
  {
    const WallPrimitive& w = walls[i];
    const std::string n = name(w.label, "walls", i);
    requireFinite2(n + ".start", w.start);
    requireFinite2(n + ".end", w.end);
    if (!((w.end - w.start).norm() > 0.0))
      throw ConfigError(n + ".end", "must differ from start");
    requirePositive(n + ".thickness", w.thickness);
    requireFinite(n + ".base", w.base);
    requirePositive(n + ".height", w.height);
  }
  for (std::size_t i = 0; i < ramps.size(); ++i)
  {
    const RampPrimitive& r = ramps[i];
    const std::string n = name(r.label, "ramps", i);
    requireFinite3(n + ".start", r.start);
    requireFinite3(n + ".end", r.end);
    if (!((r.end - r.start).head<2>().norm() > 0.0))
      throw ConfigError(n + ".end", "must differ from start horizontally (a ramp cannot be vertical)");
    requirePositive(n + ".width", r.width);
    requirePositive(n + ".thickness", r.thickness);
  }
  for (std::size_t i = 0; i < trees.size(); ++i)
  {
    const TreePrimitive& t = trees[i];
    const std::string n = name(t.label, "trees", i);
    requireFinite2(n + ".position", t.position);
    requireFinite(n + ".base", t.base);
    requirePositive(n + ".trunk_radius", t.trunk_radius);
    requirePositive(n + ".trunk_height", t.trunk_height);
    requirePositive(n + ".crown_radius", t.crown_radius);
  }
}

std::unique_ptr<octomap::OcTree> buildOcTree(const Scene& scene)
{
  scene.validate();
  const KeyBox box = keyBoxFromBounds("bounds_max", scene.bounds_min, scene.bounds_max, scene.resolution);
  SceneClassifier classifier(solidsOf(scene), scene.resolution);
  return buildOcTreeFromCubes(scene.resolution, box, classifier);
}

}  // namespace romeo
