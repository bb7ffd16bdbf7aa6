// Scene validation (bad configs named by field) and voxelisation (voxels where expected, a pruned
// tree with only occupied voxels, agreement with a brute-force voxel-by-voxel reference).
#include <gtest/gtest.h>

#include <cmath>

#include <octomap/OcTree.h>

#include "romeo/core/common/config_check.h"
#include "romeo/core/common/random.h"
#include "romeo/core/world/scene.h"

namespace romeo
{
namespace
{
class SceneTest : public ::testing::Test
{
protected:
  void SetUp() override
  {
    scene_.resolution = 0.1;
    scene_.bounds_min = Eigen::Vector3d(-10, -10, -1);
    scene_.bounds_max = Eigen::Vector3d(10, 10, 5);
    scene_.ground.enabled = false;
  }

  // Expects validate() to throw a ConfigError for exactly this parameter.
  void expectBad(const std::string& param) const
  {
    try
    {
      scene_.validate();
      ADD_FAILURE() << "accepted, expected an error for " << param;
    }
    catch (const ConfigError& e)
    {
      EXPECT_EQ(e.param(), param) << e.what();
      EXPECT_NE(std::string(e.what()).find(param), std::string::npos);
    }
  }

  bool occupied(const octomap::OcTree& tree, double x, double y, double z) const
  {
    const octomap::OcTreeNode* n = tree.search(x, y, z);
    return n && tree.isNodeOccupied(n);
  }

  Scene scene_;
};

TEST_F(SceneTest, ValidSceneValidates)
{
  scene_.boxes.push_back(BoxPrimitive());
  scene_.cylinders.push_back(CylinderPrimitive());
  scene_.walls.push_back(WallPrimitive());
  scene_.ramps.push_back(RampPrimitive());
  scene_.trees.push_back(TreePrimitive());
  EXPECT_NO_THROW(scene_.validate());
}

TEST_F(SceneTest, BadGlobalsAreNamed)
{
  scene_.resolution = 0.0;
  expectBad("resolution");
  scene_.resolution = 0.1;
  scene_.bounds_max.z() = -2.0;
  expectBad("bounds_max");
  scene_.bounds_max = Eigen::Vector3d(5000, 10, 5);  // beyond what a 0.1 m OcTree can address
  expectBad("bounds_max");
  scene_.bounds_max = Eigen::Vector3d(10, 10, 5);
  scene_.ground.enabled = true;
  scene_.ground.thickness = -0.8;
  expectBad("ground.thickness");
}

TEST_F(SceneTest, BadPrimitivesAreNamedByListIndex)
{
  scene_.boxes.resize(2);
  scene_.boxes[1].size.y() = -1.0;
  expectBad("boxes[1].size");
  scene_.boxes[1].size.y() = 1.0;
  scene_.boxes[0].yaw = std::nan("");
  expectBad("boxes[0].yaw");
  scene_.boxes[0].yaw = 0.0;

  scene_.cylinders.resize(1);
  scene_.cylinders[0].radius = 0.0;
  expectBad("cylinders[0].radius");
  scene_.cylinders[0].radius = 0.1;

  scene_.walls.resize(1);
  scene_.walls[0].end = scene_.walls[0].start;
  expectBad("walls[0].end");
  scene_.walls[0].end = Eigen::Vector2d(1, 0);
  scene_.walls[0].thickness = -0.2;
  expectBad("walls[0].thickness");
  scene_.walls[0].thickness = 0.2;

  scene_.ramps.resize(1);
  scene_.ramps[0].end = scene_.ramps[0].start + Eigen::Vector3d(0, 0, 1);
  expectBad("ramps[0].end");
  scene_.ramps[0].end = Eigen::Vector3d(3, 0, 1);
  scene_.ramps[0].width = -2.0;
  expectBad("ramps[0].width");
  scene_.ramps[0].width = 2.0;

  scene_.trees.resize(1);
  scene_.trees[0].crown_radius = -1.0;
  expectBad("trees[0].crown_radius");
  scene_.trees[0].crown_radius = 1.0;
  scene_.trees[0].label = "trees[7]";  // tools label entries with their index in the file
  scene_.trees[0].trunk_height = 0.0;
  expectBad("trees[7].trunk_height");
}

TEST_F(SceneTest, BuildValidatesFirst)
{
  scene_.boxes.resize(1);
  scene_.boxes[0].size.x() = -3.0;
  EXPECT_THROW(buildOcTree(scene_), ConfigError);
}

TEST_F(SceneTest, BoxFacesFallOnVoxelBoundaries)
{
  BoxPrimitive b;
  b.center = Eigen::Vector2d(0.0, 6.0);  // x in [-10, 10], y in [0, 12], z in [0, 3]
  b.size = Eigen::Vector3d(20.0, 12.0, 3.0);
  scene_.boxes.push_back(b);
  const auto tree = buildOcTree(scene_);
  EXPECT_TRUE(occupied(*tree, 0.05, 0.05, 0.05));
  EXPECT_FALSE(occupied(*tree, 0.05, -0.05, 0.05));  // near face exactly at y = 0
  EXPECT_TRUE(occupied(*tree, 9.95, 9.95, 2.95));
  EXPECT_FALSE(occupied(*tree, 0.05, 10.05, 1.0));  // beyond the scene bounds (y <= 10)
  EXPECT_FALSE(occupied(*tree, 10.05, 5.0, 1.0));
  EXPECT_FALSE(occupied(*tree, 0.0, 5.0, 3.05));
  EXPECT_FALSE(occupied(*tree, 0.0, 5.0, -0.05));
}

TEST_F(SceneTest, OnlyOccupiedVoxelsAreStoredAndTheTreeIsPruned)
{
  BoxPrimitive b;
  b.center = Eigen::Vector2d(1.6, 1.6);  // x, y in [0, 3.2): key-aligned, so coarse leaves fit
  b.size = Eigen::Vector3d(3.2, 3.2, 3.2);
  scene_.boxes.push_back(b);
  const auto tree = buildOcTree(scene_);
  std::size_t voxels = 0;
  for (auto it = tree->begin_leafs(), end = tree->end_leafs(); it != end; ++it)
  {
    EXPECT_TRUE(tree->isNodeOccupied(*it));
    const double edge = it.getSize() / 0.1;
    voxels += static_cast<std::size_t>(std::lround(edge * edge * edge));
  }
  EXPECT_EQ(voxels, 32u * 32u * 32u);
  EXPECT_LT(tree->getNumLeafNodes(), 100u);  // 32^3 voxels in a handful of coarse leaves
}

TEST_F(SceneTest, GroundTopIsAtItsHeightAndClippedToTheBounds)
{
  scene_.ground.enabled = true;
  scene_.ground.top = 0.0;
  scene_.ground.thickness = 0.8;
  const auto tree = buildOcTree(scene_);
  EXPECT_TRUE(occupied(*tree, 3.0, -4.0, -0.05));
  EXPECT_TRUE(occupied(*tree, 9.95, 9.95, -0.75));
  EXPECT_FALSE(occupied(*tree, 3.0, -4.0, 0.05));
  EXPECT_FALSE(occupied(*tree, 3.0, -4.0, -0.85));
  EXPECT_FALSE(occupied(*tree, 10.05, 0.0, -0.05));  // outside the bounds
  double x0, y0, z0, x1, y1, z1;
  tree->getMetricMin(x0, y0, z0);
  tree->getMetricMax(x1, y1, z1);
  EXPECT_NEAR(x0, -10.0, 1e-6);
  EXPECT_NEAR(x1, 10.0, 1e-6);
  EXPECT_NEAR(z0, -0.8, 1e-6);
  EXPECT_NEAR(z1, 0.0, 1e-6);
}

TEST_F(SceneTest, YawedBoxCylinderWallRampAndTree)
{
  BoxPrimitive b;
  b.center = Eigen::Vector2d(5.0, 5.0);
  b.size = Eigen::Vector3d(4.0, 1.0, 2.0);
  b.yaw = M_PI / 4.0;
  scene_.boxes.push_back(b);
  CylinderPrimitive c;
  c.center = Eigen::Vector2d(-5.0, 5.0);
  c.radius = 0.5;
  c.height = 3.0;
  scene_.cylinders.push_back(c);
  WallPrimitive w;
  w.start = Eigen::Vector2d(-8.0, -8.0);
  w.end = Eigen::Vector2d(-2.0, -2.0);
  w.thickness = 0.3;
  w.height = 2.0;
  scene_.walls.push_back(w);
  RampPrimitive r;
  r.start = Eigen::Vector3d(2.0, -5.0, 0.0);
  r.end = Eigen::Vector3d(8.0, -5.0, 1.5);
  r.width = 2.0;
  r.thickness = 0.3;
  scene_.ramps.push_back(r);
  TreePrimitive t;
  t.position = Eigen::Vector2d(0.0, -8.0);
  t.trunk_radius = 0.2;
  t.trunk_height = 2.0;
  t.crown_radius = 1.0;
  scene_.trees.push_back(t);
  const auto tree = buildOcTree(scene_);

  // Yawed box: along its diagonal long axis yes, at the AABB corner no.
  EXPECT_TRUE(occupied(*tree, 5.0 + 1.3, 5.0 + 1.3, 1.0));
  EXPECT_FALSE(occupied(*tree, 5.0 + 1.3, 5.0 - 1.3, 1.0));
  EXPECT_FALSE(occupied(*tree, 5.0, 5.0, 2.15));
  // Cylinder: axis and inside the radius yes, just outside no.
  EXPECT_TRUE(occupied(*tree, -5.0 + 0.05, 5.05, 2.95));
  EXPECT_TRUE(occupied(*tree, -5.0 + 0.35, 5.0 + 0.25, 0.05));
  EXPECT_FALSE(occupied(*tree, -5.0 + 0.45, 5.0 + 0.45, 1.0));
  EXPECT_FALSE(occupied(*tree, -5.0, 5.0, 3.05));
  // Diagonal wall.
  EXPECT_TRUE(occupied(*tree, -5.05, -4.95, 1.0));
  EXPECT_FALSE(occupied(*tree, -5.05, -4.65, 1.0));
  EXPECT_FALSE(occupied(*tree, -1.5, -1.5, 1.0));
  // Ramp: on its mid line the top is at 0.75 m; just below solid, above free.
  EXPECT_TRUE(occupied(*tree, 5.05, -5.05, 0.65));
  EXPECT_FALSE(occupied(*tree, 5.05, -5.05, 0.85));
  EXPECT_FALSE(occupied(*tree, 5.05, -6.15, 0.65));
  // Tree: trunk, gap between trunk edge and the crown's underside, crown.
  EXPECT_TRUE(occupied(*tree, 0.05, -7.95, 1.0));
  EXPECT_FALSE(occupied(*tree, 0.55, -7.95, 1.0));
  EXPECT_TRUE(occupied(*tree, 0.55, -7.95, 3.05));
  EXPECT_FALSE(occupied(*tree, 0.05, -7.95, 4.15));
}

// The top-down builder must give exactly the voxels of a brute-force centre test.
TEST_F(SceneTest, MatchesBruteForceOnRandomScene)
{
  scene_.bounds_min = Eigen::Vector3d(-3.0, -3.0, -0.5);
  scene_.bounds_max = Eigen::Vector3d(3.0, 3.0, 2.5);
  scene_.ground.enabled = true;
  scene_.ground.top = 0.0;
  scene_.ground.thickness = 0.3;
  Rng rng(17);
  auto u = [&](double lo, double hi) { return lo + (hi - lo) * uniform01(rng); };
  for (int i = 0; i < 6; ++i)
  {
    BoxPrimitive b;
    b.center = Eigen::Vector2d(u(-3, 3), u(-3, 3));
    b.base = u(-0.2, 1.0);
    b.size = Eigen::Vector3d(u(0.2, 2.0), u(0.2, 2.0), u(0.2, 1.5));
    b.yaw = u(-M_PI, M_PI);
    scene_.boxes.push_back(b);
    CylinderPrimitive c;
    c.center = Eigen::Vector2d(u(-3, 3), u(-3, 3));
    c.radius = u(0.05, 0.6);
    c.height = u(0.3, 2.0);
    scene_.cylinders.push_back(c);
  }
  const auto tree = buildOcTree(scene_);

  // Reference: the same containment rules, evaluated independently voxel by voxel.
  auto inside = [&](const Eigen::Vector3d& p) {
    const double eps = 1e-9;
    if (p.z() <= scene_.ground.top + eps && p.z() >= scene_.ground.top - scene_.ground.thickness - eps)
      return true;
    for (const BoxPrimitive& b : scene_.boxes)
    {
      const double dx = p.x() - b.center.x(), dy = p.y() - b.center.y();
      const double lx = std::cos(b.yaw) * dx + std::sin(b.yaw) * dy, ly = -std::sin(b.yaw) * dx + std::cos(b.yaw) * dy;
      if (std::abs(lx) <= b.size.x() / 2 + eps && std::abs(ly) <= b.size.y() / 2 + eps &&
          p.z() >= b.base - eps && p.z() <= b.base + b.size.z() + eps)
        return true;
    }
    for (const CylinderPrimitive& c : scene_.cylinders)
      if (std::hypot(p.x() - c.center.x(), p.y() - c.center.y()) <= c.radius + eps && p.z() >= c.base - eps &&
          p.z() <= c.base + c.height + eps)
        return true;
    return false;
  };
  std::size_t mismatches = 0, solid = 0;
  for (int i = -30; i < 30; ++i)
    for (int j = -30; j < 30; ++j)
      for (int k = -5; k < 25; ++k)
      {
        const Eigen::Vector3d p((i + 0.5) * 0.1, (j + 0.5) * 0.1, (k + 0.5) * 0.1);
        const bool want = inside(p);
        solid += want;
        mismatches += want != occupied(*tree, p.x(), p.y(), p.z());
      }
  EXPECT_GT(solid, 10000u);
  // Centres within ~1e-12 m of a slanted surface may round either way; allow a handful.
  EXPECT_LE(mismatches, 3u) << "of " << solid << " solid voxels";
}

}  // namespace
}  // namespace romeo
