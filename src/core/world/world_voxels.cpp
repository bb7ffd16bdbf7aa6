#include "romeo/core/world/world_voxels.h"

#include <map>

#include <octomap/OcTree.h>

namespace romeo
{
namespace
{
std::size_t countAtDepth(const octomap::OcTree& tree, unsigned depth)
{
  std::size_t n = 0;
  for (auto it = tree.begin_leafs(depth), end = tree.end_leafs(); it != end; ++it)
    if (tree.isNodeOccupied(*it))
      ++n;
  return n;
}
}  // namespace

std::vector<CubeGroup> occupiedCubes(const octomap::OcTree& tree, std::size_t max_cubes, unsigned* depth_used)
{
  // Reading at a lower depth makes octomap visit inner nodes as leaves; their occupancy is the max of
  // their children (OcTree keeps inner nodes at the maximum), so obstacles never disappear.
  unsigned depth = tree.getTreeDepth();
  while (depth > 1 && countAtDepth(tree, depth) > max_cubes)
    --depth;
  if (depth_used)
    *depth_used = depth;
  std::map<double, std::vector<Eigen::Vector3d>> by_size;
  for (auto it = tree.begin_leafs(depth), end = tree.end_leafs(); it != end; ++it)
  {
    if (!tree.isNodeOccupied(*it))
      continue;
    const octomap::point3d c = it.getCoordinate();
    by_size[it.getSize()].emplace_back(c.x(), c.y(), c.z());
  }
  std::vector<CubeGroup> out;
  for (auto& kv : by_size)
    out.push_back(CubeGroup{ kv.first, std::move(kv.second) });
  return out;
}

}  // namespace romeo
