// What a range sensor sees at the time of a cast: the static world (an exact voxel caster) plus moving
// bodies (other vehicles as oriented boxes, actors as boxes or vertical cylinders, at their true poses).
// World frame (ENU), metres.
#ifndef ROMEO_CORE_WORLD_CAST_SCENE_H
#define ROMEO_CORE_WORLD_CAST_SCENE_H

#include <cstdint>
#include <limits>
#include <vector>

#include <Eigen/Geometry>

#include "romeo/core/world/ray_caster.h"
#include "romeo/core/world/view_index.h"

namespace romeo
{

/// The first surface along a ray.
struct SurfaceHit
{
  bool hit = false;
  double range = std::numeric_limits<double>::infinity();  ///< m to the surface; +inf without a hit
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();         ///< unit outward normal of the surface hit
};

/// An axis-aligned box in a body frame, placed in the world; or the cylinder inscribed in it.
struct PlacedBox
{
  Eigen::Isometry3d world_from_body = Eigen::Isometry3d::Identity();
  Eigen::Vector3d min = Eigen::Vector3d::Zero();  ///< m, body frame
  Eigen::Vector3d max = Eigen::Vector3d::Zero();  ///< m, body frame
  int owner = -1;                                 ///< e.g. robot id; a sensor skips its own body
  /// A cylinder along the body's z from min.z to max.z, its axis through the centre of the box's x-y
  /// extent, radius half the x extent (the box its bounding box): cast exactly as a cylinder.
  bool cylinder = false;
};

/// Ray entry into a placed box (or its cylinder): range along unit_dir (m) and outward normal (world), if
/// within max_range.
SurfaceHit castBox(const PlacedBox& box, const Eigen::Vector3d& origin, const Eigen::Vector3d& unit_dir,
                   double max_range);

/// The static world plus bodies. Cheap to build per scan; read-only afterwards and thread-safe.
///
/// A ray meets only the bodies near it: the bodies' bounding discs (in x-y) are binned on a uniform grid
/// and the ray walks the cells it crosses (a 2-D DDA), nearest first, until the nearest body hit so far
/// is closer than the next cell. The world is then cast only up to that body, so a vehicle in front of
/// a wall also shortens the voxel march. The answer is the one testing every body in list order gives:
/// the nearest surface, a tie between bodies going to the earlier one, between a body and the world to
/// the world. A scene built for a viewpoint (every ray of one sensor's cast starting within `slack` of
/// it) also bins the bodies by the direction they are seen under (ViewIndex): a ray from there tests only
/// the bodies of its direction, the same answer for a fraction of the work among many bodies.
class CastScene
{
public:
  /// Where a sensor's rays start: within slack (m, x-y) of point (world).
  struct Viewpoint
  {
    Eigen::Vector3d point = Eigen::Vector3d::Zero();
    double slack = 0.0;
  };

  /// world may be null (bodies only); it must outlive the scene.
  explicit CastScene(const RayCaster* world, std::vector<PlacedBox> bodies = {});
  /// The same, with the bodies also indexed by direction from the viewpoint.
  CastScene(const RayCaster* world, std::vector<PlacedBox> bodies, const Viewpoint& view);

  /// Nearest surface within max_range (m) along unit_dir from origin, ignoring bodies of skip_owner.
  SurfaceHit cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& unit_dir, double max_range,
                  int skip_owner = -1) const;

  const std::vector<PlacedBox>& bodies() const { return bodies_; }

private:
  /// What a ray needs of body i to pass it by: a bounding sphere and a bounding disc in x-y (the sphere's
  /// centre; for an upright body much narrower than the sphere: a person's cylinder is 0.25 m wide, its
  /// sphere 0.9 m) and the owner, kept together apart from the poses.
  struct Bound
  {
    Eigen::Vector3d centre;  ///< world frame
    double radius;           ///< m, bounds the body
    double disc;             ///< m, bounds the body's x-y projection about centre
    int owner;
  };
  void prepare();    ///< bounds_ and inverse_ from bodies_
  void buildGrid();  ///< the grid over bounds_ (from kGridFrom bodies on)
  /// Tests body i (its bounds passed) against the ray; keeps the nearest (then earliest) hit in best /
  /// best_index.
  void castBody(std::size_t i, const Eigen::Vector3d& origin, const Eigen::Vector3d& unit_dir, double max_range,
                SurfaceHit& best, std::size_t& best_index) const;

  const RayCaster* world_;
  std::vector<PlacedBox> bodies_;
  std::vector<Bound> bounds_;
  std::vector<Eigen::Isometry3d> inverse_;  ///< body_from_world of each body
  // Grid over the bodies' discs (used from kGridFrom bodies on): cell (ix, iy) holds
  // cell_items_[cell_start_[ix + nx_ * iy] .. cell_start_[ix + nx_ * iy + 1]).
  double cell_ = 0.0, gx_ = 0.0, gy_ = 0.0;
  int nx_ = 0, ny_ = 0;
  std::vector<std::uint32_t> cell_start_, cell_items_;
  ViewIndex view_;  ///< empty unless built for a viewpoint (then no grid), from kGridFrom bodies on
};

}  // namespace romeo

#endif  // ROMEO_CORE_WORLD_CAST_SCENE_H
