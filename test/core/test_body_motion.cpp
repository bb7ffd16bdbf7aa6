// The collision check's cheap ruling-out of far neighbours: the bound from two registry states alone never
// exceeds the distance of their placed footprint centres (so a neighbour it skips is one the exact test
// skips too), and it is not idle (within twice how far the centres can move of that distance).
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "romeo/core/collision/body_motion.h"
#include "romeo/core/collision/footprint.h"

namespace romeo
{
namespace
{
BodyState randomState(std::mt19937& rng, double t0)
{
  std::uniform_real_distribution<double> pos(-8.0, 8.0), yaw(-M_PI, M_PI), speed(-12.0, 12.0), rate(-3.0, 3.0),
      age(0.0, 0.05);
  BodyState s;
  s.t = t0 - age(rng);
  s.world_from_base = Eigen::Isometry3d::Identity();
  s.world_from_base.translate(Eigen::Vector3d(pos(rng), pos(rng), 0.0));
  s.world_from_base.rotate(Eigen::AngleAxisd(yaw(rng), Eigen::Vector3d::UnitZ()));
  s.speed = speed(rng);
  s.yaw_rate = rate(rng);
  return s;
}

CollisionShape randomBox(std::mt19937& rng)
{
  std::uniform_real_distribution<double> lo(-1.5, 0.5), size(0.3, 3.0);
  const Eigen::Vector3d min(lo(rng), lo(rng), 0.2);
  const Eigen::Vector3d max = min + Eigen::Vector3d(size(rng), size(rng), 1.5);
  return CollisionShape::fromBox(min, max, 0.05);
}

TEST(BodyMotion, CentreDistanceBoundNeverExceedsThePlacedCentresAndIsNotIdle)
{
  std::mt19937 rng(7);
  const double t0 = 12.34;
  for (int i = 0; i < 20000; ++i)
  {
    const BodyState a = randomState(rng, t0), b = randomState(rng, t0);
    const CollisionShape sa = randomBox(rng), sb = randomBox(rng);
    BodyTrack ta, tb;
    ta.state = a;
    tb.state = b;
    const double exact = (place(sa, bodyPose(ta, t0)).centre - place(sb, bodyPose(tb, t0)).centre).norm();
    const double bound = centreDistanceAtLeast(a, sa, b, sb, t0);
    ASSERT_LE(bound, exact + 1e-12) << "pair " << i;
    // How far each footprint centre can move from its state's time to t0.
    const double slack = (std::abs(a.speed) + std::abs(a.yaw_rate) * (0.5 * (sa.min + sa.max)).norm()) * (t0 - a.t) +
                         (std::abs(b.speed) + std::abs(b.yaw_rate) * (0.5 * (sb.min + sb.max)).norm()) * (t0 - b.t);
    ASSERT_GE(bound, exact - 2.0 * slack - 1e-12) << "pair " << i;
  }
}

TEST(BodyMotion, CentreDistanceBoundOfStatesAtT0IsTheDistanceOfTheCentres)
{
  BodyState a, b;
  a.t = b.t = 3.0;
  a.speed = 5.0;
  b.speed = -2.0;
  b.world_from_base.translate(Eigen::Vector3d(3.0, 4.0, 0.0));
  // b turned a quarter to the left: its box's centre, 1 m ahead of the base, is 1 m further up.
  b.world_from_base.rotate(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()));
  const CollisionShape s = CollisionShape::fromBox(Eigen::Vector3d(0, -0.5, 0), Eigen::Vector3d(2, 0.5, 1), 0.0);
  const double centres = std::hypot(3.0 - 1.0, 5.0);
  EXPECT_NEAR(centreDistanceAtLeast(a, s, b, s, 3.0), centres, 1e-12);
  // A second later each base may have moved its speed's distance, and b's centre turned 1 m at 1 rad/s.
  b.yaw_rate = 1.0;
  EXPECT_NEAR(centreDistanceAtLeast(a, s, b, s, 4.0), centres - 5.0 - 2.0 - 1.0, 1e-12);
}

}  // namespace
}  // namespace romeo
