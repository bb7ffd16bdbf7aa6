// One world per process, and the world as display cubes.
#include <memory>

#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include "romeo/core/world/scene.h"
#include "romeo/core/world/world_cache.h"
#include "romeo/core/world/world_voxels.h"

namespace romeo
{
namespace
{

TEST(WorldCache, SharesOneInstancePerFileAndPolicy)
{
  WorldConfig c;
  c.path = ROMEO_DEFAULT_WORLD;
  const std::shared_ptr<const World> a = acquireWorld(c), b = acquireWorld(c);
  EXPECT_EQ(a.get(), b.get());
  WorldConfig occupied = c;
  occupied.caster.unknown_space = UnknownSpace::Occupied;
  EXPECT_NE(acquireWorld(occupied).get(), a.get());
}

TEST(WorldCache, FailedLoadsAreReportedAndNotCached)
{
  WorldConfig c;
  c.path = "/nonexistent/romeo_world.bt";
  EXPECT_THROW(acquireWorld(c), WorldError);
  EXPECT_THROW(acquireWorld(c), WorldError);
  try
  {
    acquireWorld(c);
  }
  catch (const WorldError& e)
  {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/romeo_world.bt"), std::string::npos);
  }
}

TEST(WorldVoxels, DecimationKeepsEveryObstacleUnderTheCap)
{
  Scene s;
  s.bounds_min = Eigen::Vector3d(-10, -10, -0.8);
  s.bounds_max = Eigen::Vector3d(10, 10, 4);
  s.ground.enabled = false;
  CylinderPrimitive pole;
  pole.center = Eigen::Vector2d(3.05, -2.05);
  pole.radius = 0.1;
  pole.height = 3.0;
  s.cylinders.push_back(pole);
  BoxPrimitive box;
  box.center = Eigen::Vector2d(-5.0, 5.0);
  box.size = Eigen::Vector3d(2.0, 2.0, 2.0);
  s.boxes.push_back(box);
  const std::unique_ptr<octomap::OcTree> tree = buildOcTree(s);

  unsigned full_depth = 0, coarse_depth = 0;
  std::size_t full = 0, coarse = 0;
  for (const CubeGroup& g : occupiedCubes(*tree, 1000000, &full_depth))
    full += g.centers.size();
  const std::vector<CubeGroup> groups = occupiedCubes(*tree, 50, &coarse_depth);
  for (const CubeGroup& g : groups)
    coarse += g.centers.size();
  EXPECT_EQ(full_depth, 16u);
  EXPECT_GT(full, 50u);
  EXPECT_LE(coarse, 50u);
  EXPECT_LT(coarse_depth, 16u);
  // Both obstacles are still covered by some coarse cube.
  for (const Eigen::Vector3d& p : { Eigen::Vector3d(3.05, -2.05, 1.0), Eigen::Vector3d(-5.0, 5.0, 1.0) })
  {
    bool covered = false;
    for (const CubeGroup& g : groups)
      for (const Eigen::Vector3d& c : g.centers)
        covered = covered || ((p - c).cwiseAbs().maxCoeff() <= 0.5 * g.size + 1e-9);
    EXPECT_TRUE(covered) << p.transpose();
  }
}

}  // namespace
}  // namespace romeo
