// cmd_vel's rule: geometry_msgs/Twist -> (speed, curvature), near standstill, reversing, garbage.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "romeo/core/command_guard.h"
#include "romeo/core/config_check.h"
#include "romeo/core/twist_command.h"

namespace romeo
{
namespace
{

Twist planar(double v, double w)
{
  Twist t;
  t.linear_x = v;
  t.angular_z = w;
  return t;
}

class TwistCommandTest : public ::testing::Test
{
protected:
  TwistCommand yawRate(double v, double w, double held = 0.0) const
  {
    return twistToDrive(planar(v, w), TwistAngular::YawRate, vehicle_, held);
  }
  VehicleConfig vehicle_;
  const double gamma_max_ = vehicle_.maxCurvature();  // 0.350 1/m
};

TEST_F(TwistCommandTest, CurvatureIsYawRateOverSpeed)
{
  const TwistCommand c = yawRate(2.0, 0.4);
  ASSERT_TRUE(c.finite);
  EXPECT_EQ(c.reference.speed, 2.0);
  EXPECT_DOUBLE_EQ(c.reference.curvature, 0.2);  // a 5 m radius to the left
  EXPECT_FALSE(c.curvature_held || c.turn_in_place || c.curvature_limited);
  EXPECT_EQ(c.ignored, 0u);
  EXPECT_DOUBLE_EQ(yawRate(1.5, -0.15).reference.curvature, -0.1);
  EXPECT_EQ(yawRate(1.0, 0.0).reference.curvature, 0.0);  // straight, whatever was held
}

TEST_F(TwistCommandTest, ReversingKeepsTheYawRate)
{
  // Backing up with angular.z > 0: the nose swings left (counter-clockwise), so the wheels steer right.
  const TwistCommand c = yawRate(-0.5, 0.1);
  EXPECT_DOUBLE_EQ(c.reference.curvature, -0.2);
  EXPECT_DOUBLE_EQ(c.reference.speed * c.reference.curvature, 0.1);  // the seed's theta' = v gamma
  // The model agrees: heading grows while the vehicle moves backwards.
  VehicleModel model(vehicle_, SeedPose{});
  VehicleState s;
  s.speed = -0.5;
  s.curvature = -0.2;
  model.setState(s);
  for (int k = 0; k < 100; ++k)
    model.step(c.reference, 0.01);
  EXPECT_NEAR(model.state().pose.theta, 0.1, 1e-9);
  EXPECT_NEAR(model.state().yaw_rate, 0.1, 1e-12);
  EXPECT_LT(model.state().distance, 0.0);
}

TEST_F(TwistCommandTest, TinySpeedGivesFullLockInTheAskedSenseNeverInfinity)
{
  for (const double v : { 1e-3, 1e-200, 4.9e-324 })
  {
    const TwistCommand fwd_left = yawRate(v, 0.5), rev_left = yawRate(-v, 0.5), fwd_right = yawRate(v, -0.5);
    ASSERT_TRUE(fwd_left.finite) << v;
    EXPECT_EQ(fwd_left.reference.curvature, gamma_max_) << v;
    EXPECT_EQ(rev_left.reference.curvature, -gamma_max_) << v;  // reversing: yaw rate still counter-clockwise
    EXPECT_EQ(fwd_right.reference.curvature, -gamma_max_) << v;
    EXPECT_TRUE(fwd_left.curvature_limited && rev_left.curvature_limited && fwd_right.curvature_limited);
    EXPECT_EQ(fwd_left.reference.speed, v);
  }
  // Small but proportionate: the ratio is kept exactly.
  const TwistCommand c = yawRate(1e-200, 1e-201);
  EXPECT_DOUBLE_EQ(c.reference.curvature, 0.1);
  EXPECT_FALSE(c.curvature_limited);
  // Exactly at the limit is not "limited".
  EXPECT_FALSE(yawRate(1.0, gamma_max_).curvature_limited);
}

TEST_F(TwistCommandTest, ThePathIsKeptWhenTheSpeedIsLimited)
{
  // 10 m/s at 1 rad/s is a 10 m radius; the guard then limits the speed to 5 m/s on that same path.
  const TwistCommand c = yawRate(10.0, 1.0);
  EXPECT_DOUBLE_EQ(c.reference.curvature, 0.1);
  CommandGuard guard(vehicle_, 0.5);
  const CommandResult r = guard.submit(0.0, c.reference.speed, c.reference.curvature);
  EXPECT_EQ(r.verdict, CommandVerdict::Clamped);
  EXPECT_DOUBLE_EQ(guard.reference(0.0).speed, vehicle_.max_speed);
  EXPECT_DOUBLE_EQ(guard.reference(0.0).curvature, 0.1);
}

TEST_F(TwistCommandTest, StandstillHoldsTheSteeringInForce)
{
  CommandGuard guard(vehicle_, 0.5);
  guard.submit(0.0, 1.0, 0.15);
  // A stop (0, 0), as a planner sends at its goal: speed 0, the steering stays where it is.
  const TwistCommand stop = yawRate(0.0, 0.0, guard.reference(0.1).curvature);
  EXPECT_TRUE(stop.curvature_held);
  EXPECT_FALSE(stop.turn_in_place);
  EXPECT_EQ(stop.reference.speed, 0.0);
  EXPECT_DOUBLE_EQ(stop.reference.curvature, 0.15);
  // A turn in place cannot be done: same stop, flagged (and logged by the ROS side); -0 is 0.
  for (const double v : { 0.0, -0.0 })
  {
    const TwistCommand spin = yawRate(v, 0.5, 0.15);
    EXPECT_TRUE(spin.curvature_held && spin.turn_in_place);
    EXPECT_EQ(spin.reference.speed, 0.0);
    EXPECT_DOUBLE_EQ(spin.reference.curvature, 0.15);
    EXPECT_TRUE(spin.finite);
  }
  EXPECT_FALSE(yawRate(0.0, 1e-9, 0.0).turn_in_place);  // rounding dust is no request
}

TEST_F(TwistCommandTest, AnyNonFiniteFieldRejectsTheTwist)
{
  const double bad[] = { std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                         -std::numeric_limits<double>::infinity() };
  for (const double b : bad)
    for (int field = 0; field < 6; ++field)
    {
      Twist t = planar(1.0, 0.1);
      double* fields[] = { &t.linear_x, &t.linear_y, &t.linear_z, &t.angular_x, &t.angular_y, &t.angular_z };
      *fields[field] = b;
      EXPECT_FALSE(twistToDrive(t, TwistAngular::YawRate, vehicle_, 0.0).finite) << field << " " << b;
      EXPECT_FALSE(twistToDrive(t, TwistAngular::SteeringAngle, vehicle_, 0.0).finite) << field << " " << b;
    }
}

TEST_F(TwistCommandTest, FieldsACarCannotFollowAreIgnoredAndNamed)
{
  Twist t = planar(1.0, 0.2);
  t.linear_y = 0.5;    // teleop_twist_keyboard's holonomic keys (J, L, ...)
  t.linear_z = -0.5;   // its t / b keys
  t.angular_x = 1e-9;  // dust: not flagged
  const TwistCommand c = twistToDrive(t, TwistAngular::YawRate, vehicle_, 0.0);
  ASSERT_TRUE(c.finite);
  EXPECT_EQ(c.ignored, kTwistLinearY | kTwistLinearZ);
  EXPECT_EQ(twistFieldNames(c.ignored), "linear.y, linear.z");
  EXPECT_DOUBLE_EQ(c.reference.curvature, 0.2);  // the planar part still applies
  t.angular_y = 0.3;
  EXPECT_EQ(twistFieldNames(twistToDrive(t, TwistAngular::YawRate, vehicle_, 0.0).ignored),
            "linear.y, linear.z, angular.y");
  EXPECT_EQ(twistFieldNames(kTwistAngularX), "angular.x");
  EXPECT_EQ(twistFieldNames(0), "");
}

TEST_F(TwistCommandTest, SteeringAngleModeAppliesTheAngleAtAnySpeed)
{
  auto steer = [&](double v, double a) { return twistToDrive(planar(v, a), TwistAngular::SteeringAngle, vehicle_, 0.3); };
  EXPECT_DOUBLE_EQ(steer(1.0, 0.2).reference.curvature, std::tan(0.2) / vehicle_.wheelbase);
  EXPECT_DOUBLE_EQ(steer(-1.0, 0.2).reference.curvature, std::tan(0.2) / vehicle_.wheelbase);  // an angle is an angle
  const TwistCommand still = steer(0.0, -0.1);
  EXPECT_FALSE(still.curvature_held);
  EXPECT_DOUBLE_EQ(still.reference.curvature, std::tan(-0.1) / vehicle_.wheelbase);
  EXPECT_EQ(steer(0.0, 0.0).reference.curvature, 0.0);  // teb sends 0 at standstill: straight
  for (const double a : { 1.0, 2.0, 4.0 })
  {
    const TwistCommand c = steer(1.0, a);
    EXPECT_TRUE(c.curvature_limited) << a;
    EXPECT_DOUBLE_EQ(c.reference.curvature, gamma_max_) << a;
    EXPECT_DOUBLE_EQ(steer(1.0, -a).reference.curvature, -gamma_max_) << a;
  }
  EXPECT_FALSE(steer(1.0, vehicle_.max_steering_angle).curvature_limited);
}

TEST(TwistAngularName, ParsesBothModesAndNamesTheParameter)
{
  EXPECT_EQ(twistAngularFromName("yaw_rate"), TwistAngular::YawRate);
  EXPECT_EQ(twistAngularFromName("steering_angle"), TwistAngular::SteeringAngle);
  EXPECT_EQ(twistAngularName(TwistAngular::SteeringAngle), "steering_angle");
  EXPECT_EQ(twistAngularName(TwistAngular::YawRate), "yaw_rate");
  try
  {
    twistAngularFromName("rotvel");
    FAIL() << "accepted 'rotvel'";
  }
  catch (const ConfigError& e)
  {
    EXPECT_EQ(e.param(), "cmd_vel_angular");
    EXPECT_NE(std::string(e.what()).find("rotvel"), std::string::npos);
  }
}

}  // namespace
}  // namespace romeo
