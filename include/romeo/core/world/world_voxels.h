// The occupied voxels of a world, grouped by size, for display (rviz MarkerArray CUBE_LISTs) without
// octomap plugins. Large maps are decimated by merging voxels into coarser tree levels.
#ifndef ROMEO_CORE_WORLD_WORLD_VOXELS_H
#define ROMEO_CORE_WORLD_WORLD_VOXELS_H

#include <cstddef>
#include <vector>

#include <Eigen/Core>

namespace octomap
{
class OcTree;
}

namespace romeo
{

/// Occupied cubes of one edge length (world frame, metres).
struct CubeGroup
{
  double size = 0.0;
  std::vector<Eigen::Vector3d> centers;
};

/// The occupied leaves of tree, at most max_cubes in total: if there are more, the tree is read at a
/// coarser depth (a coarse cube is shown where any of its children is occupied). Groups are sorted by size.
std::vector<CubeGroup> occupiedCubes(const octomap::OcTree& tree, std::size_t max_cubes, unsigned* depth_used = nullptr);

}  // namespace romeo

#endif  // ROMEO_CORE_WORLD_WORLD_VOXELS_H
