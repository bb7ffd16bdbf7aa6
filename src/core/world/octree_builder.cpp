#include "romeo/core/world/octree_builder.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include <octomap/OcTree.h>

#include "romeo/core/common/config_check.h"

namespace romeo
{
namespace
{
constexpr int kKeySpace = 65536;  // keys per axis of octomap's fixed 16-level trees

// Top-down construction: octomap offers no public way to create a root without a leaf under it, so a
// thin subclass reaches the protected root; coarse leaves are then ordinary childless nodes created
// with createNodeChild. The result is copied into a plain OcTree so callers get exactly that type.
class TreeUnderConstruction : public octomap::OcTree
{
public:
  explicit TreeUnderConstruction(double resolution) : octomap::OcTree(resolution) {}
  octomap::OcTreeNode* makeRoot()
  {
    root = new octomap::OcTreeNode();
    ++tree_size;
    size_changed = true;
    return root;
  }
  // A node whose children were all created and deleted again keeps an empty child array, which
  // octomap's node destructor refuses (it asserts). Expanding and pruning is the public way to
  // free it.
  void releaseChildArray(octomap::OcTreeNode* node)
  {
    expandNode(node);
    pruneNode(node);
  }
  void dropRoot()
  {
    releaseChildArray(root);
    delete root;
    root = nullptr;
    tree_size = 0;
    size_changed = true;
  }
};

bool disjoint(const KeyCube& c, const KeyBox& b)
{
  for (int a = 0; a < 3; ++a)
    if (c.min[a] > b.max[a] || c.min[a] + c.size - 1 < b.min[a])
      return true;
  return false;
}

bool within(const KeyCube& c, const KeyBox& b)
{
  for (int a = 0; a < 3; ++a)
    if (c.min[a] < b.min[a] || c.min[a] + c.size - 1 > b.max[a])
      return false;
  return true;
}

class Builder
{
public:
  Builder(TreeUnderConstruction& tree, const KeyBox& box, CubeClassifier& classifier)
    : tree_(tree), box_(box), classifier_(classifier)
  {
  }

  // What the cube becomes once clipped to the box (a cube reaching outside cannot be uniform).
  CubeClass classify(const KeyCube& c)
  {
    CubeClass k = classifier_.classify(c);
    if (c.size == 1 && k == CubeClass::Mixed)
      throw std::logic_error("CubeClassifier returned Mixed for a single voxel");
    if ((k == CubeClass::Free || k == CubeClass::Occupied) && !within(c, box_))
      k = CubeClass::Mixed;
    return k;
  }

  // Fills the children of `node` (cube `c`, classified Mixed).
  void fill(octomap::OcTreeNode* node, const KeyCube& c)
  {
    const int half = c.size / 2;
    for (unsigned i = 0; i < 8; ++i)
    {
      // octomap's child index: bit 0 -> x, bit 1 -> y, bit 2 -> z (upper half when set).
      const KeyCube child{ { c.min[0] + ((i & 1) ? half : 0), c.min[1] + ((i & 2) ? half : 0),
                             c.min[2] + ((i & 4) ? half : 0) },
                           half, c.depth + 1 };
      if (disjoint(child, box_))
        continue;
      const CubeClass k = classify(child);
      if (k == CubeClass::Unknown)
        continue;
      octomap::OcTreeNode* n = tree_.createNodeChild(node, i);
      if (k == CubeClass::Occupied)
        n->setLogOdds(tree_.getClampingThresMaxLog());
      else if (k == CubeClass::Free)
        n->setLogOdds(tree_.getClampingThresMinLog());
      else
      {
        fill(n, child);
        if (!tree_.nodeHasChildren(n))
        {
          tree_.releaseChildArray(n);
          tree_.deleteNodeChild(node, i);
        }
        else
          n->setLogOdds(n->getMaxChildLogOdds());
      }
    }
  }

private:
  TreeUnderConstruction& tree_;
  const KeyBox& box_;
  CubeClassifier& classifier_;
};
}  // namespace

std::unique_ptr<octomap::OcTree> buildOcTreeFromCubes(double resolution, const KeyBox& box,
                                                      CubeClassifier& classifier)
{
  requirePositive("resolution", resolution);
  TreeUnderConstruction tree(resolution);
  const KeyCube root{ { 0, 0, 0 }, kKeySpace, 0 };
  Builder builder(tree, box, classifier);
  bool empty_box = false;
  for (int a = 0; a < 3; ++a)
    empty_box = empty_box || box.min[a] > box.max[a];
  if (!empty_box)
  {
    const CubeClass k = builder.classify(root);
    if (k != CubeClass::Unknown)
    {
      octomap::OcTreeNode* r = tree.makeRoot();
      builder.fill(r, root);  // the root always counts as Mixed: it cannot lie within any box we accept
      if (tree.nodeHasChildren(r))
        r->setLogOdds(r->getMaxChildLogOdds());
      else
        tree.dropRoot();
    }
  }
  // Merge siblings that ended up identical (e.g. a cube covered by two overlapping shapes).
  tree.prune();
  return std::make_unique<octomap::OcTree>(static_cast<const octomap::OcTree&>(tree));
}

KeyBox keyBoxFromBounds(const std::string& param, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                        double resolution)
{
  requirePositive("resolution", resolution);
  KeyBox box;
  for (int a = 0; a < 3; ++a)
  {
    requireFinite(param, lo[a]);
    requireFinite(param, hi[a]);
    // Voxel k has its centre at (k - 32768 + 0.5) * res; keep the centres inside [lo, hi].
    const double kmin = std::ceil(lo[a] / resolution - 0.5) + 32768.0;
    const double kmax = std::floor(hi[a] / resolution - 0.5) + 32768.0;
    if (kmin < 0.0 || kmax > kKeySpace - 1.0)
    {
      std::ostringstream os;
      os << "exceeds what an OcTree at " << resolution << " m can address (+-" << 32768 * resolution << " m)";
      throw ConfigError(param, os.str());
    }
    if (kmin > kmax)
      throw ConfigError(param, "holds no voxel centre (max must exceed min by at least one voxel)");
    box.min[a] = static_cast<int>(kmin);
    box.max[a] = static_cast<int>(kmax);
  }
  return box;
}

}  // namespace romeo
