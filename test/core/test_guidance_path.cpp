// The follower's polyline: arc lengths, vertex curvature, points beyond the ends, and a projection that
// never goes back.
#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "romeo/core/guidance/path.h"

namespace romeo
{
namespace
{
Polyline circle(double radius, int n)
{
  std::vector<Eigen::Vector2d> p;
  for (int i = 0; i <= n; ++i)
  {
    const double a = M_PI * i / n;  // half a circle, counter-clockwise
    p.emplace_back(radius * std::cos(a), radius * std::sin(a));
  }
  return Polyline(p);
}
}  // namespace

TEST(GuidancePath, LengthAndCurvatureOfASampledCircle)
{
  const Polyline c = circle(5.0, 90);
  const double seg = 2.0 * 5.0 * std::sin(M_PI / 180.0);  // chord of 2 degrees
  EXPECT_NEAR(c.length(), 90 * seg, 1e-9);
  EXPECT_NEAR(c.curvatureAt(45), (M_PI / 90.0) / seg, 1e-9);  // turn over segment length
  EXPECT_NEAR(c.curvatureAt(45), 0.2, 1e-4);                  // 1 / R
  EXPECT_EQ(c.curvatureAt(0), 0.0);
  EXPECT_EQ(c.curvatureAt(90), 0.0);
  // A right turn is negative.
  const Polyline r({ { 0, 0 }, { 1, 0 }, { 1, -1 } });
  EXPECT_NEAR(r.curvatureAt(1), -M_PI / 2.0, 1e-12);
  // Unequal segments: the turn over their mean length, (pi / 2) / 3.
  const Polyline u({ { 0, 0 }, { 2, 0 }, { 2, 4 } });
  EXPECT_NEAR(u.curvatureAt(1), M_PI / 6.0, 1e-12);
}

TEST(GuidancePath, PointsBeyondTheEndsExtendTheEndSegments)
{
  const Polyline p({ { 0, 0 }, { 10, 0 }, { 10, 5 } });
  EXPECT_NEAR((p.pointAt(12.0) - Eigen::Vector2d(10, 2)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((p.pointAt(17.0) - Eigen::Vector2d(10, 7)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((p.pointAt(-1.0) - Eigen::Vector2d(-1, 0)).norm(), 0.0, 1e-12);
}

TEST(GuidancePath, ProjectionStaysOnThePassItIsOn)
{
  // There and back 1 m apart: at (5, 0.6) the way back is nearer, but a progress of 2 on the way out
  // with a 5 m window stays on the way out; from 12 on, it is on the way back.
  const Polyline p({ { 0, 0 }, { 10, 0 }, { 10, 1 }, { 0, 1 } });
  EXPECT_NEAR(p.project({ 5.0, 0.6 }, 2.0, 5.0), 5.0, 1e-12);
  EXPECT_NEAR(p.project({ 5.0, 0.6 }, 12.0, 5.0), 16.0, 1e-12);
  // Never before `from`: a point behind the progress projects onto it.
  EXPECT_NEAR(p.project({ 1.0, 0.0 }, 3.0, 5.0), 3.0, 1e-12);
  EXPECT_NEAR(p.distance({ 5.0, 0.6 }), 0.4, 1e-12);
  // A loop's start is also its end: the earliest of equally near points, so a follower starts, not ends.
  const Polyline loop({ { 0, 0 }, { 10, 0 }, { 10, 10 }, { 0, 10 }, { 0, 0 } });
  EXPECT_EQ(loop.project({ 0.0, -0.5 }, 0.0, loop.length()), 0.0);
}

TEST(GuidancePath, RejectsFewerThanTwoPoints)
{
  EXPECT_THROW(Polyline({ { 1, 1 }, { 1, 1 } }), std::invalid_argument);
  EXPECT_THROW(Polyline({ { 1, 1 }, { NAN, 1 } }), std::invalid_argument);
}

}  // namespace romeo
