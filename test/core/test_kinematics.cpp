#include <cmath>

#include <gtest/gtest.h>

#include "romeo/core/vehicle/wheel_geometry.h"
#include "romeo/core/vehicle/kinematics.h"

namespace romeo
{
namespace
{

TEST(Kinematics, Rep103YawIsSeedThetaPlusNinetyDegrees)
{
  EXPECT_NEAR(rep103YawFromHam(0.0), M_PI_2, 1e-15);  // the original HAM's +Y heading is north = yaw 90 deg
  EXPECT_NEAR(rep103YawFromHam(M_PI_2), M_PI, 1e-15);
  EXPECT_NEAR(rep103YawFromHam(-M_PI_2), 0.0, 1e-15);
  for (double th = -7.0; th < 7.0; th += 0.37)
    EXPECT_NEAR(wrapAngle(hamThetaFromRep103(rep103YawFromHam(th)) - th), 0.0, 1e-12);
}

TEST(Kinematics, WrapAngleRange)
{
  EXPECT_NEAR(wrapAngle(3.0 * M_PI), M_PI, 1e-12);
  EXPECT_NEAR(wrapAngle(-M_PI), M_PI, 1e-12);
  EXPECT_NEAR(wrapAngle(0.1 - 4.0 * M_PI), 0.1, 1e-12);
}

TEST(Kinematics, AdvanceArcMatchesTheCircleForLargeAndTinyAngles)
{
  for (double dtheta : { 1.5, 0.2, 1e-3, 1e-6, 0.0, -0.7 })
  {
    const HamPose p0{ 2.0, 1.0, 0.3 };
    const double ds = 2.0;
    const HamPose p = advanceArc(p0, ds, dtheta);
    if (dtheta == 0.0)
    {
      EXPECT_NEAR(p.x, p0.x - ds * std::sin(p0.theta), 1e-14);
      EXPECT_NEAR(p.y, p0.y + ds * std::cos(p0.theta), 1e-14);
      continue;
    }
    const double k = dtheta / ds;
    EXPECT_NEAR(p.x, p0.x + (std::cos(p0.theta + dtheta) - std::cos(p0.theta)) / k, 1e-9) << dtheta;
    EXPECT_NEAR(p.y, p0.y + (std::sin(p0.theta + dtheta) - std::sin(p0.theta)) / k, 1e-9) << dtheta;
    EXPECT_NEAR(p.theta, p0.theta + dtheta, 1e-12);
  }
}

TEST(Ackermann, WheelsShareTheCentreOfRotation)
{
  VehicleConfig v;
  const SteeringAngles zero = wheelSteeringAngles(v, 0.0);
  EXPECT_EQ(zero.left, 0.0);
  EXPECT_EQ(zero.right, 0.0);
  const double gamma = 0.25, r = 1.0 / gamma;
  const SteeringAngles a = wheelSteeringAngles(v, gamma);
  EXPECT_GT(a.left, a.right);  // inner wheel turns more
  EXPECT_NEAR(std::tan(a.left), v.wheelbase / (r - 0.5 * v.track), 1e-12);
  EXPECT_NEAR(std::tan(a.right), v.wheelbase / (r + 0.5 * v.track), 1e-12);
  const SteeringAngles b = wheelSteeringAngles(v, -gamma);
  EXPECT_NEAR(b.left, -a.right, 1e-12);
  EXPECT_NEAR(b.right, -a.left, 1e-12);
}

TEST(Ackermann, WheelSpinFollowsEachWheelsPath)
{
  VehicleConfig v;
  WheelSpin straight;
  straight.advance(v, 0.5, 0.0);
  EXPECT_NEAR(straight.rear_left, 0.5 / v.wheel_radius, 1e-12);
  EXPECT_NEAR(straight.front_right, 0.5 / v.wheel_radius, 1e-12);
  WheelSpin turn;
  turn.advance(v, 0.5, 0.3);
  EXPECT_LT(turn.rear_left, turn.rear_right);    // inner rear wheel rolls less
  EXPECT_GT(turn.front_left, turn.rear_left);    // front wheels are further from the centre
}

}  // namespace
}  // namespace romeo
