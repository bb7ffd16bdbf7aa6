// A textual world description (ground, boxes, poles, walls, ramps, trees) and its voxelisation
// into an OcTree. Frames: world frame (ENU), metres; yaw in radians, counter-clockwise about +Z
// from +X. A voxel is occupied when its centre lies inside (or on the surface of) any primitive
// and within the scene bounds; only occupied voxels are stored, and the tree is pruned.
#ifndef ROMEO_CORE_WORLD_SCENE_H
#define ROMEO_CORE_WORLD_SCENE_H

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace octomap
{
class OcTree;
}

namespace romeo
{

/// Solid ground covering the scene bounds in x and y: z in [top - thickness, top].
struct GroundPlane
{
  bool enabled = true;
  /// Height of the ground surface (m); voxels below it are occupied.
  double top = 0.0;
  /// Thickness (m); a multiple of 8 voxels lets the tree store it in coarse leaves.
  double thickness = 0.8;
};

/// A box standing on `base`, yawed about its vertical centre line (buildings, cars, canopies).
struct BoxPrimitive
{
  std::string label;  ///< name used in validation messages (default "boxes[i]")
  Eigen::Vector2d center = Eigen::Vector2d::Zero();  ///< centre of the footprint (m)
  double base = 0.0;                                  ///< bottom face height (m)
  Eigen::Vector3d size = Eigen::Vector3d::Ones();     ///< extents along its own x, y and z (m)
  double yaw = 0.0;                                   ///< rad
};

/// A vertical cylinder: poles, pillars, bollards.
struct CylinderPrimitive
{
  std::string label;  ///< default "cylinders[i]"
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  double base = 0.0;    ///< m
  double radius = 0.1;  ///< m
  double height = 1.0;  ///< m
};

/// A straight wall from `start` to `end` (its centre line), `thickness` wide, standing on `base`.
struct WallPrimitive
{
  std::string label;  ///< default "walls[i]"
  Eigen::Vector2d start = Eigen::Vector2d::Zero();
  Eigen::Vector2d end = Eigen::Vector2d::UnitX();
  double thickness = 0.2;  ///< m
  double base = 0.0;       ///< m
  double height = 2.0;     ///< m
};

/// An inclined slab (ramp): its top surface runs from `start` to `end` (centre points of the two
/// top edges, 3-D, m); `width` across, `thickness` below the top surface.
struct RampPrimitive
{
  std::string label;  ///< default "ramps[i]"
  Eigen::Vector3d start = Eigen::Vector3d::Zero();
  Eigen::Vector3d end = Eigen::Vector3d::UnitX();
  double width = 2.0;      ///< m
  double thickness = 0.2;  ///< m
};

/// A tree: cylindrical trunk from `base` to base + trunk_height, spherical crown resting on it
/// (crown centre at base + trunk_height + crown_radius).
struct TreePrimitive
{
  std::string label;  ///< default "trees[i]"
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  double base = 0.0;           ///< m
  double trunk_radius = 0.15;  ///< m
  double trunk_height = 2.5;   ///< m
  double crown_radius = 1.5;   ///< m
};

/// A whole scene.
struct Scene
{
  /// Voxel edge (m).
  double resolution = 0.1;
  /// Only voxels whose centres lie inside [bounds_min, bounds_max] are stored (m).
  Eigen::Vector3d bounds_min = Eigen::Vector3d(-50.0, -50.0, -1.0);
  Eigen::Vector3d bounds_max = Eigen::Vector3d(50.0, 50.0, 20.0);
  GroundPlane ground;
  std::vector<BoxPrimitive> boxes;
  std::vector<CylinderPrimitive> cylinders;
  std::vector<WallPrimitive> walls;
  std::vector<RampPrimitive> ramps;
  std::vector<TreePrimitive> trees;

  /// Throws ConfigError naming the offending field, e.g. "boxes[3].size" or "resolution".
  void validate() const;
};

/// Voxelises a validated scene (validate() is called first) into a pruned OcTree.
std::unique_ptr<octomap::OcTree> buildOcTree(const Scene& scene);

}  // namespace romeo

#endif  // ROMEO_CORE_WORLD_SCENE_H
