// Top-down construction of pruned OcTrees from a classifier of key-aligned cubes. Used by the
// scene builder and the occupancy-map extrusion; it creates coarse leaves directly, so a solid
// building costs nodes in proportion to its surface, not its volume.
#ifndef ROMEO_CORE_WORLD_OCTREE_BUILDER_H
#define ROMEO_CORE_WORLD_OCTREE_BUILDER_H

#include <array>
#include <memory>
#include <string>

#include <Eigen/Core>

namespace octomap
{
class OcTree;
}

namespace romeo
{

/// What a cube of voxels holds.
enum class CubeClass
{
  Unknown,   ///< no voxel of the cube is stored
  Free,      ///< every voxel is free
  Occupied,  ///< every voxel is occupied
  Mixed      ///< anything else: the builder subdivides
};

/// A cube of OcTree keys: [min[a], min[a] + size) on each axis; size = 2^(16 - depth).
struct KeyCube
{
  std::array<int, 3> min;
  int size;
  unsigned depth;
};

/// An inclusive box of OcTree voxel keys.
struct KeyBox
{
  std::array<int, 3> min;
  std::array<int, 3> max;
};

/// Decides what a cube holds (its voxels are occupied when their centres are inside the shape).
class CubeClassifier
{
public:
  virtual ~CubeClassifier() = default;
  /// Called depth-first: a cube is always classified after its parent and before any cube outside
  /// that parent, so an implementation may keep per-depth state (e.g. candidate lists). The root
  /// (depth 0) comes first. Cubes of size 1 must not be Mixed. The builder may still subdivide a
  /// cube classified Free or Occupied (when it reaches outside the build box), so such state must
  /// be complete for every classified cube.
  virtual CubeClass classify(const KeyCube& cube) = 0;
};

/// Builds a pruned OcTree of the given resolution (m) whose voxels inside `box` are as classified;
/// voxels outside `box` stay unknown. Occupied voxels get the clamping maximum log-odds and free
/// ones the minimum, as when a .bt file is read.
std::unique_ptr<octomap::OcTree> buildOcTreeFromCubes(double resolution, const KeyBox& box,
                                                      CubeClassifier& classifier);

/// Keys of the voxels whose centres lie within [lo, hi] (world frame, m) at `resolution`.
/// Throws ConfigError(param) if the box is empty or leaves the OcTree's addressable space.
KeyBox keyBoxFromBounds(const std::string& param, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                        double resolution);

/// Centre of the voxel with key k along one axis (m), as octomap's keyToCoord.
inline double keyCenter(int k, double resolution)
{
  return (static_cast<double>(k - 32768) + 0.5) * resolution;
}

}  // namespace romeo

#endif  // ROMEO_CORE_WORLD_OCTREE_BUILDER_H
