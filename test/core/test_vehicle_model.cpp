// The seed's model against its analytic solutions: lag step responses, circles, straight lines.
#include <cmath>

#include <gtest/gtest.h>

#include "romeo/core/vehicle_model.h"

namespace romeo
{
namespace
{

class VehicleModelTest : public ::testing::Test
{
protected:
  VehicleConfig config_;
  const double dt_ = 0.05;

  VehicleModel atSteadyState(const SeedPose& pose, double v, double gamma) const
  {
    VehicleModel model(config_, pose);
    VehicleState s;
    s.pose = pose;
    s.speed = v;
    s.curvature = gamma;
    model.setState(s);
    return model;
  }
};

TEST_F(VehicleModelTest, SpeedLagFollowsTheAnalyticExponential)
{
  VehicleModel model(config_, SeedPose{});
  const double vd = 2.0;
  for (int k = 1; k <= 200; ++k)
  {
    model.step(DriveReference{ vd, 0.0 }, dt_);
    const double t = k * dt_;
    ASSERT_NEAR(model.state().speed, vd * (1.0 - std::exp(-t / config_.speed_time_constant)), 1e-9) << "t=" << t;
  }
}

TEST_F(VehicleModelTest, CurvatureLagFollowsTheAnalyticExponential)
{
  VehicleModel model(config_, SeedPose{});
  const double gd = -0.2;
  for (int k = 1; k <= 100; ++k)
  {
    model.step(DriveReference{ 0.0, gd }, dt_);
    const double t = k * dt_;
    ASSERT_NEAR(model.state().curvature, gd * (1.0 - std::exp(-t / config_.curvature_time_constant)), 1e-9);
  }
}

TEST_F(VehicleModelTest, SpeedLagDistanceIsTheIntegralOfTheExponential)
{
  VehicleModel model(config_, SeedPose{});
  const double vd = 3.0, tv = config_.speed_time_constant;
  for (int k = 0; k < 100; ++k)
    model.step(DriveReference{ vd, 0.0 }, dt_);
  const double t = 100 * dt_;
  EXPECT_NEAR(model.state().distance, vd * (t - tv * (1.0 - std::exp(-t / tv))), 1e-9);
  // Straight ahead from theta = 0 means along +Y.
  EXPECT_NEAR(model.state().pose.y, model.state().distance, 1e-9);
  EXPECT_NEAR(model.state().pose.x, 0.0, 1e-12);
}

TEST_F(VehicleModelTest, ConstantSpeedAndCurvatureTraceTheAnalyticCircle)
{
  const double v = 2.5, gamma = 0.2, radius = 1.0 / gamma;
  for (double heading_deg : { 0.0, 37.0, 90.0, 180.0, -135.0, 300.0 })
  {
    const double th0 = heading_deg * M_PI / 180.0;
    const SeedPose start{ 3.0, -4.0, th0 };
    VehicleModel model = atSteadyState(start, v, gamma);
    // Centre of rotation: one radius to the left of the heading (-sin, cos) => left is (-cos, -sin).
    const double cx = start.x - radius * std::cos(th0), cy = start.y - radius * std::sin(th0);
    for (int k = 1; k <= 20000; ++k)  // 1000 s, about 80 laps
    {
      model.step(DriveReference{ v, gamma }, dt_);
      const SeedPose& p = model.state().pose;
      ASSERT_NEAR(std::hypot(p.x - cx, p.y - cy), radius, 1e-7) << "heading " << heading_deg << " step " << k;
      const double th = th0 + v * gamma * k * dt_;
      ASSERT_NEAR(wrapAngle(p.theta - th), 0.0, 1e-9);
      ASSERT_NEAR(p.x, cx + radius * std::cos(th), 1e-7);
      ASSERT_NEAR(p.y, cy + radius * std::sin(th), 1e-7);
    }
  }
}

TEST_F(VehicleModelTest, StraightLineInEachQuadrant)
{
  const double v = 1.5;
  for (double heading_deg : { 45.0, 135.0, 225.0, 315.0 })
  {
    const double th0 = heading_deg * M_PI / 180.0;
    VehicleModel model = atSteadyState(SeedPose{ 1.0, 2.0, th0 }, v, 0.0);
    for (int k = 0; k < 1000; ++k)
      model.step(DriveReference{ v, 0.0 }, dt_);
    const double d = v * 1000 * dt_;
    EXPECT_NEAR(model.state().pose.x, 1.0 - d * std::sin(th0), 1e-9) << heading_deg;
    EXPECT_NEAR(model.state().pose.y, 2.0 + d * std::cos(th0), 1e-9) << heading_deg;
    EXPECT_NEAR(wrapAngle(model.state().pose.theta - th0), 0.0, 1e-12);
    // Quadrant check in the seed's convention: 45 deg from +Y CCW points to -x, +y.
    if (heading_deg == 45.0)
    {
      EXPECT_LT(model.state().pose.x, 1.0);
      EXPECT_GT(model.state().pose.y, 2.0);
    }
  }
}

TEST_F(VehicleModelTest, ReversingOnACircleStaysOnIt)
{
  const double v = -0.8, gamma = 0.3;
  VehicleModel model = atSteadyState(SeedPose{ 0.0, 0.0, 0.0 }, v, gamma);
  const double cx = -1.0 / gamma, cy = 0.0;
  for (int k = 0; k < 2000; ++k)
    model.step(DriveReference{ v, gamma }, dt_);
  EXPECT_NEAR(std::hypot(model.state().pose.x - cx, model.state().pose.y - cy), 1.0 / gamma, 1e-9);
  EXPECT_LT(model.state().distance, 0.0);
}

TEST_F(VehicleModelTest, TurnedCountsTheHeadingChangeUnwrapped)
{
  // Three laps and a quarter of a 5 m circle at 1 m/s, then as far back in reverse (min_speed is -1):
  // theta wraps, turned does not, and it is signed with the yaw rate v * gamma.
  const double v = 1.0, gamma = 0.2, lap = 2.0 * M_PI / (v * gamma);  // s per lap
  VehicleModel model = atSteadyState(SeedPose{ 0.0, 0.0, 0.0 }, v, gamma);
  const int steps = static_cast<int>(std::lround(3.25 * lap / dt_));
  for (int k = 0; k < steps; ++k)
    model.step(DriveReference{ v, gamma }, dt_);
  EXPECT_NEAR(model.state().turned, v * gamma * steps * dt_, 1e-9);
  EXPECT_GT(model.state().turned, 6.0 * M_PI);
  EXPECT_NEAR(wrapAngle(model.state().pose.theta - model.state().turned), 0.0, 1e-9);
  VehicleState s = model.state();
  s.speed = -v;
  model.setState(s);
  for (int k = 0; k < steps; ++k)
    model.step(DriveReference{ -v, gamma }, dt_);
  EXPECT_NEAR(model.state().turned, 0.0, 1e-9);
}

TEST_F(VehicleModelTest, ReferencesAreClampedBeforeTheyAreApplied)
{
  VehicleModel model(config_, SeedPose{});
  model.step(DriveReference{ 12.0, 3.0 }, dt_);
  EXPECT_DOUBLE_EQ(model.appliedReference().speed, config_.max_speed);
  EXPECT_DOUBLE_EQ(model.appliedReference().curvature, config_.maxCurvature());
  model.step(DriveReference{ -9.0, -3.0 }, dt_);
  EXPECT_DOUBLE_EQ(model.appliedReference().speed, config_.min_speed);
  EXPECT_DOUBLE_EQ(model.appliedReference().curvature, -config_.maxCurvature());
  // The state never leaves the limits either.
  for (int k = 0; k < 400; ++k)
    model.step(DriveReference{ 100.0, 100.0 }, dt_);
  EXPECT_LE(model.state().speed, config_.max_speed);
  EXPECT_LE(model.state().curvature, config_.maxCurvature());
  EXPECT_NEAR(config_.maxCurvature(), std::tan(30.0 * M_PI / 180.0) / 1.65, 1e-12);
}

TEST_F(VehicleModelTest, ClampReferenceReportsWhatChanged)
{
  const ClampedReference a = clampReference(config_, DriveReference{ 1.0, 0.1 });
  EXPECT_FALSE(a.speed_clamped);
  EXPECT_FALSE(a.curvature_clamped);
  const ClampedReference b = clampReference(config_, DriveReference{ 6.0, -0.1 });
  EXPECT_TRUE(b.speed_clamped);
  EXPECT_FALSE(b.curvature_clamped);
  const ClampedReference c = clampReference(config_, DriveReference{ 0.0, 0.5 });
  EXPECT_FALSE(c.speed_clamped);
  EXPECT_TRUE(c.curvature_clamped);
}

TEST_F(VehicleModelTest, RateLimitsBoundTheReferenceChange)
{
  config_.rate_limits = true;
  VehicleModel model(config_, SeedPose{});
  model.step(DriveReference{ 5.0, 0.3 }, dt_);
  EXPECT_NEAR(model.appliedReference().speed, config_.max_acceleration * dt_, 1e-12);
  EXPECT_NEAR(std::atan(model.appliedReference().curvature * config_.wheelbase), config_.max_steering_rate * dt_,
              1e-12);
  for (int k = 0; k < 200; ++k)
    model.step(DriveReference{ 5.0, 0.3 }, dt_);
  EXPECT_NEAR(model.appliedReference().speed, 5.0, 1e-12);
  const double before = model.appliedReference().speed;
  model.step(DriveReference{ 0.0, 0.3 }, dt_);
  EXPECT_NEAR(before - model.appliedReference().speed, config_.max_deceleration * dt_, 1e-12);
}

TEST_F(VehicleModelTest, NonPositiveDtDoesNothing)
{
  VehicleModel model(config_, SeedPose{ 1.0, 2.0, 0.5 });
  model.step(DriveReference{ 2.0, 0.1 }, 0.0);
  model.step(DriveReference{ 2.0, 0.1 }, -1.0);
  EXPECT_EQ(model.state().pose.x, 1.0);
  EXPECT_EQ(model.state().speed, 0.0);
}

}  // namespace
}  // namespace romeo
