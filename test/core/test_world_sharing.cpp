// One world per manager (its WorldCache), and the world as display cubes.
#include <memory>

#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include "romeo/core/common/manager_context.h"
#include "romeo/core/fleet/scene_at.h"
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
  WorldCache worlds;
  const std::shared_ptr<const World> a = worlds.acquire(c), b = worlds.acquire(c);
  EXPECT_EQ(a.get(), b.get());
  WorldConfig occupied = c;
  occupied.caster.unknown_space = UnknownSpace::Occupied;
  EXPECT_NE(worlds.acquire(occupied).get(), a.get());
  // Another manager's cache loads its own copy.
  WorldCache other;
  EXPECT_NE(other.acquire(c).get(), a.get());
}

TEST(WorldCache, FailedLoadsAreReportedAndNotCached)
{
  WorldConfig c;
  c.path = "/nonexistent/romeo_world.bt";
  WorldCache worlds;
  EXPECT_THROW(worlds.acquire(c), WorldError);
  EXPECT_THROW(worlds.acquire(c), WorldError);
  try
  {
    worlds.acquire(c);
  }
  catch (const WorldError& e)
  {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/romeo_world.bt"), std::string::npos);
  }
}

TEST(ManagerContext, TwoManagersShareNothing)
{
  // A wall at x = 7 and, in manager A, robot 2 parked at x = 4 (its rear face at x = 3.6), facing +x.
  Scene scene;
  scene.bounds_min = Eigen::Vector3d(-10, -10, -0.8);
  scene.bounds_max = Eigen::Vector3d(10, 10, 4);
  scene.ground.enabled = false;
  BoxPrimitive wall;
  wall.center = Eigen::Vector2d(7.5, 0.0);
  wall.size = Eigen::Vector3d(1.0, 20.0, 3.0);
  scene.boxes.push_back(wall);
  const World world(std::shared_ptr<const octomap::OcTree>(buildOcTree(scene)), RayCasterConfig());
  ManagerContext a, b;
  const Eigen::Vector3d lo(-0.4, -0.7, 0.0), hi(2.2, 0.7, 2.0);
  BodyState parked;
  parked.t = 0.0;
  parked.world_from_base = Eigen::Translation3d(4.0, 0.0, 0.0) * Eigen::Isometry3d::Identity();
  a.fleet.post(a.fleet.add(2, lo, hi), parked);

  // Robot 1 at the origin casts along +x at t = 0.1 in each manager: A's scene holds robot 2, B's only
  // the wall; robot 2 itself does not see its own body.
  const Eigen::Vector3d origin(0.0, 0.0, 1.0), ahead = Eigen::Vector3d::UnitX();
  const SurfaceHit in_a = sceneAt(world, a.fleet, 0.1, 1, origin, 20.0).cast(origin, ahead, 20.0);
  const SurfaceHit in_b = sceneAt(world, b.fleet, 0.1, 1, origin, 20.0).cast(origin, ahead, 20.0);
  ASSERT_TRUE(in_a.hit && in_b.hit);
  EXPECT_NEAR(in_a.range, 3.6, 1e-9);
  EXPECT_NEAR(in_b.range, 7.0, world.caster().resolution() + 1e-9);
  EXPECT_EQ(sceneAt(world, a.fleet, 0.1, 2, origin, 20.0).bodies().size(), 0u);
  EXPECT_EQ(b.fleet.size(), 0u);

  // A member of A's barrier does not exist for B's clock.
  a.barrier.join("motion", StepBarrier::Role::Producer, "/romeo2");
  EXPECT_EQ(a.barrier.size(), 1u);
  EXPECT_EQ(b.barrier.size(), 0u);
  EXPECT_FALSE(a.barrier.clear(1.0, 0.1));
  EXPECT_TRUE(b.barrier.clear(1.0, 0.1));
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
