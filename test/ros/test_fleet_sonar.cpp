// The sonar truth model (the ROS-side caster behind sonar_simulator and sonar_emulator) sees the other
// vehicles of its manager: their bodies from the fleet registry, nearer than the world behind them,
// never its own body. No master needed.
#include <cmath>
#include <limits>
#include <memory>

#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include "romeo/core/fleet/fleet_registry.h"
#include "romeo/core/world/scene.h"
#include "romeo/ros/sim/sonar_sampler.h"

namespace romeo
{
namespace
{

Eigen::Isometry3d pose(double x, double y, double z, double yaw)
{
  return Eigen::Translation3d(x, y, z) * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ());
}

TEST(SonarSampler, SeesTheOtherVehiclesBodyNotItsOwn)
{
  // Ground and a wall whose near face is x = 7 m.
  Scene s;
  s.bounds_min = Eigen::Vector3d(-12, -12, -0.8);
  s.bounds_max = Eigen::Vector3d(12, 12, 4);
  BoxPrimitive wall;
  wall.center = Eigen::Vector2d(7.5, 0.0);
  wall.size = Eigen::Vector3d(1.0, 20.0, 3.0);
  s.boxes.push_back(wall);
  auto world = std::make_shared<const World>(std::shared_ptr<const octomap::OcTree>(buildOcTree(s)), RayCasterConfig());

  // The URDF body box (base_link), as the fleet spawner registers it.
  const Eigen::Vector3d lo(-0.4, -0.7, 0.0), hi(2.2, 0.7, 2.0);
  FleetRegistry r;
  const int own = r.add(41, lo, hi), other = r.add(42, lo, hi);
  BodyState me, it;
  me.world_from_base = pose(0.0, 0.0, 0.0, 0.0);
  it.world_from_base = pose(4.0, 0.0, 0.0, 0.0);  // rear face at x = 3.6
  r.post(own, me);
  r.post(other, it);

  SonarConfig c;
  c.noise_base = c.noise_fraction = 0.0;
  // Front sonar inside this vehicle's own box (which reaches x = 2.2), rear sonar facing the open street.
  SonarSampler model(c, 5, world, r, { pose(2.1, 0.0, 0.45, 0.0), pose(-0.35, 0.0, 0.45, M_PI) }, 41, "test");
  TruthState truth;
  truth.world_from_base = me.world_from_base;
  std::vector<float> ranges;
  auto fireAt = [&](double t) {
    truth.stamp = t;
    EXPECT_TRUE(model.due(truth)) << "t " << t;
    model.fire(truth, ranges);
  };
  fireAt(0.0);
  fireAt(0.1);
  ASSERT_EQ(ranges.size(), 2u);
  EXPECT_NEAR(ranges[0], 3.6 - 2.1, 1e-4) << "the other vehicle's rear face, in front of the wall";
  EXPECT_EQ(ranges[1], std::numeric_limits<float>::infinity());
  // The other vehicle gone: the wall behind it.
  r.remove(other);
  fireAt(0.2);
  EXPECT_NEAR(ranges[0], 7.0 - 2.1, 1e-4) << "the wall";
  r.remove(own);
}

}  // namespace
}  // namespace romeo
