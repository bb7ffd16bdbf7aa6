// The casting scene's spatial index changes nothing: on random fleets of boxes and cylinders (some
// overlapping, some tilted, some duplicated so that ties occur) in a small world, every ray gives bit for
// bit the surface that testing the world and then every body in list order gives (the scene as it was
// before the index), with the grid and with the index by direction from a viewpoint (rays from within its
// slack and from elsewhere).
#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include "romeo/core/world/cast_scene.h"
#include "romeo/core/world/scene.h"
#include "romeo/core/world/world.h"

namespace romeo
{
namespace
{

// The scene before the index: the world first, then each box in order, a box replacing the best only
// when strictly nearer.
SurfaceHit reference(const RayCaster* world, const std::vector<PlacedBox>& bodies, const Eigen::Vector3d& origin,
                     const Eigen::Vector3d& dir, double max_range, int skip_owner)
{
  SurfaceHit best;
  if (world)
  {
    const RayHit r = world->cast(origin, dir, max_range);
    if (r.hit)
    {
      best.hit = true;
      best.range = r.range;
      const Eigen::Vector3d p = origin + r.range * dir;
      const Eigen::Vector3d rel = p - r.voxel_center;
      int axis = 0;
      rel.cwiseAbs().maxCoeff(&axis);
      best.normal = Eigen::Vector3d::Zero();
      best.normal[axis] = dir[axis] > 0.0 ? -1.0 : 1.0;
      if (r.range == 0.0)
        best.normal = -dir;
    }
  }
  for (const PlacedBox& b : bodies)
  {
    if (b.owner == skip_owner && skip_owner >= 0)
      continue;
    const SurfaceHit h = castBox(b, origin, dir, std::min(max_range, best.range));
    if (h.hit && h.range < best.range)
      best = h;
  }
  return best;
}

class CastIndexTest : public ::testing::Test
{
protected:
  static void SetUpTestSuite()
  {
    // Ground and a few walls, so that rays end on the world, on boxes, or on nothing.
    Scene s;
    s.bounds_min = Eigen::Vector3d(-30, -30, -0.8);
    s.bounds_max = Eigen::Vector3d(30, 30, 6);
    for (int i = 0; i < 4; ++i)
    {
      BoxPrimitive wall;
      wall.center = Eigen::Vector2d(-20.0 + 13.0 * i, (i % 2 ? 9.0 : -11.0));
      wall.size = Eigen::Vector3d(1.0 + i, 6.0, 3.0);
      s.boxes.push_back(wall);
    }
    world_ = new World(std::shared_ptr<const octomap::OcTree>(buildOcTree(s)), RayCasterConfig());
  }
  static void TearDownTestSuite()
  {
    delete world_;
    world_ = nullptr;
  }
  static World* world_;
};
World* CastIndexTest::world_ = nullptr;

std::vector<PlacedBox> randomFleet(std::mt19937_64& rng, int n, double spread)
{
  std::uniform_real_distribution<double> pos(-spread, spread), yaw(-M_PI, M_PI), tilt(-0.3, 0.3), size(0.3, 2.5);
  std::vector<PlacedBox> out;
  for (int i = 0; i < n; ++i)
  {
    PlacedBox b;
    if (i > 0 && i % 7 == 0)
    {
      b = out[static_cast<std::size_t>(i) / 2];  // an exact duplicate of an earlier box: ties
      b.owner = 1000 + i;
      out.push_back(b);
      continue;
    }
    b.world_from_body = Eigen::Translation3d(pos(rng), pos(rng), i % 5 == 0 ? tilt(rng) : 0.0) *
                        Eigen::AngleAxisd(yaw(rng), Eigen::Vector3d::UnitZ()) *
                        Eigen::AngleAxisd(i % 3 == 0 ? tilt(rng) : 0.0, Eigen::Vector3d::UnitX());
    b.min = Eigen::Vector3d(-size(rng), -size(rng), 0.0);
    b.max = Eigen::Vector3d(size(rng), size(rng), size(rng));
    b.owner = i % 11;  // several boxes per owner
    // Some upright or tilted cylinders (the radius half the x extent; wider than the box in y when the y
    // extent is the smaller), as actors are cast.
    b.cylinder = i % 4 == 1;
    out.push_back(b);
  }
  return out;
}

void expectSame(const SurfaceHit& a, const SurfaceHit& b, int ray)
{
  ASSERT_EQ(a.hit, b.hit) << "ray " << ray;
  ASSERT_EQ(a.range, b.range) << "ray " << ray;
  ASSERT_EQ(a.normal, b.normal) << "ray " << ray;
}

TEST_F(CastIndexTest, EveryRayHitsWhatTestingEveryBodyHits)
{
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-1.0, 1.0), range(0.0, 45.0);
  std::size_t rays = 0, on_bodies = 0, on_world = 0;
  for (int fleet = 0; fleet < 40; ++fleet)
  {
    const int n = fleet % 4 == 0 ? 3 + fleet % 5 : 10 + 13 * fleet % 160;  // below and above the grid's threshold
    const std::vector<PlacedBox> bodies = randomFleet(rng, n, fleet % 3 == 0 ? 8.0 : 35.0);
    const RayCaster* world = fleet % 5 == 4 ? nullptr : &world_->caster();
    const CastScene scene(world, bodies);
    // The same scene indexed by direction from a viewpoint, as a sensor builds it: rays starting within
    // the slack use the index, the others the grid; either way the answer must not change.
    const CastScene::Viewpoint view{ Eigen::Vector3d(20.0 * u(rng), 20.0 * u(rng), 0.5), fleet % 2 ? 0.0 : 3.0 * std::fabs(u(rng)) };
    const CastScene viewed(world, bodies, view);
    for (int k = 0; k < 2500; ++k, ++rays)
    {
      Eigen::Vector3d origin(30.0 * u(rng), 30.0 * u(rng), 0.5 + 1.5 * std::fabs(u(rng)));
      if (k % 50 == 0)
        origin = bodies[static_cast<std::size_t>(k) % bodies.size()].world_from_body.translation();  // inside one
      else if (k % 3 != 2)
      {
        // From within the viewpoint's slack, out to its edge.
        const double a = M_PI * u(rng), r = k % 5 == 0 ? view.slack : view.slack * std::fabs(u(rng));
        origin = view.point + Eigen::Vector3d(r * std::cos(a), r * std::sin(a), 1.5 * std::fabs(u(rng)));
      }
      Eigen::Vector3d dir(u(rng), u(rng), k % 3 == 0 ? u(rng) : 0.0);  // planar (a laser) and 3-D (sonar cones)
      if (k % 97 == 0)
        dir = Eigen::Vector3d(0.0, 0.0, -1.0);  // straight down: no x-y path at all
      if (k % 89 == 0)
        dir = Eigen::Vector3d(1.0, 0.0, 0.0);  // along a grid axis
      if (dir.norm() < 1e-3)
        continue;
      dir.normalize();
      const double max_range = k % 41 == 0 ? 0.0 : range(rng);
      const int skip = k % 4 == 0 ? -1 : static_cast<int>(k % 11);
      const SurfaceHit want = reference(world, bodies, origin, dir, max_range, skip);
      const SurfaceHit got = scene.cast(origin, dir, max_range, skip);
      expectSame(got, want, static_cast<int>(rays));
      expectSame(viewed.cast(origin, dir, max_range, skip), want, static_cast<int>(rays));
      if (want.hit && world)
      {
        const RayHit w = world->cast(origin, dir, max_range);
        (w.hit && w.range == want.range ? on_world : on_bodies) += 1;
      }
    }
  }
  // The comparison covered rays ending on bodies and on the world alike.
  EXPECT_GT(on_bodies, rays / 10);
  EXPECT_GT(on_world, rays / 10);
}

TEST_F(CastIndexTest, ABodyInFrontOfTheWallHidesItAndTiesGoToTheWorld)
{
  // A box standing on the ground (top at z = 0): a ray along the ground's top face meets both at once.
  PlacedBox b;
  b.world_from_body = Eigen::Isometry3d(Eigen::Translation3d(5.0, 0.0, 0.0));
  b.min = Eigen::Vector3d(0.0, -1.0, -0.5);
  b.max = Eigen::Vector3d(1.0, 1.0, 1.0);
  b.owner = 2;
  std::vector<PlacedBox> many(12, b);  // enough for the grid
  for (std::size_t i = 0; i < many.size(); ++i)
  {
    many[i].owner = static_cast<int>(i);
    many[i].world_from_body.translation().y() += 5.0 * static_cast<double>(i);
  }
  const CastScene scene(&world_->caster(), many);
  const SurfaceHit h = scene.cast(Eigen::Vector3d(0.0, 0.0, 0.5), Eigen::Vector3d::UnitX(), 40.0);
  ASSERT_TRUE(h.hit);
  EXPECT_NEAR(h.range, 5.0, 1e-12);
  EXPECT_NEAR(h.normal.x(), -1.0, 1e-12);
  // Skipping that body, the ray goes on to the wall at x = 20.5 - 1 = 19.5 ... or whatever the world has.
  const SurfaceHit past = scene.cast(Eigen::Vector3d(0.0, 0.0, 0.5), Eigen::Vector3d::UnitX(), 40.0, 0);
  const SurfaceHit want = reference(&world_->caster(), many, Eigen::Vector3d(0.0, 0.0, 0.5), Eigen::Vector3d::UnitX(),
                                    40.0, 0);
  expectSame(past, want, 0);
  EXPECT_GT(past.range, 5.0);
}

}  // namespace
}  // namespace romeo
