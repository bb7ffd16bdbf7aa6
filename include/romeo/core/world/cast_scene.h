// What a range sensor sees at the time of a cast: the static world (an exact voxel caster) plus moving
// bodies (other vehicles, as oriented boxes at their true poses). World frame (ENU), metres.
#ifndef ROMEO_CORE_WORLD_CAST_SCENE_H
#define ROMEO_CORE_WORLD_CAST_SCENE_H

#include <limits>
#include <vector>

#include <Eigen/Geometry>

#include "romeo/core/world/ray_caster.h"

namespace romeo
{

/// The first surface along a ray.
struct SurfaceHit
{
  bool hit = false;
  double range = std::numeric_limits<double>::infinity();  ///< m to the surface; +inf without a hit
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();         ///< unit outward normal of the surface hit
};

/// An axis-aligned box in a body frame, placed in the world.
struct PlacedBox
{
  Eigen::Isometry3d world_from_body = Eigen::Isometry3d::Identity();
  Eigen::Vector3d min = Eigen::Vector3d::Zero();  ///< m, body frame
  Eigen::Vector3d max = Eigen::Vector3d::Zero();  ///< m, body frame
  int owner = -1;                                 ///< e.g. robot id; a sensor skips its own body
};

/// Ray entry into a placed box: range along unit_dir (m) and outward normal (world), if within max_range.
SurfaceHit castBox(const PlacedBox& box, const Eigen::Vector3d& origin, const Eigen::Vector3d& unit_dir,
                   double max_range);

/// The static world plus bodies. Cheap to build per scan; read-only afterwards and thread-safe.
class CastScene
{
public:
  /// world may be null (bodies only); it must outlive the scene.
  explicit CastScene(const RayCaster* world, std::vector<PlacedBox> bodies = {});

  /// Nearest surface within max_range (m) along unit_dir from origin, ignoring bodies of skip_owner.
  SurfaceHit cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& unit_dir, double max_range,
                  int skip_owner = -1) const;

  const std::vector<PlacedBox>& bodies() const { return bodies_; }

private:
  const RayCaster* world_;
  std::vector<PlacedBox> bodies_;
};

}  // namespace romeo

#endif  // ROMEO_CORE_WORLD_CAST_SCENE_H
