// Dead reckoning against the model's truth, from the motor controller alone and with a gyro.
#include <cmath>
#include <deque>

#include <gtest/gtest.h>

#include "romeo/core/dcx_sensor.h"
#include "romeo/core/odometry_integrator.h"
#include "romeo/core/vehicle_model.h"

namespace romeo
{
namespace
{

struct Planar
{
  double x, y, yaw;
};

// The truth expressed in the odom frame, which is the vehicle's pose at the first sample.
Planar inStartFrame(const SeedPose& start, const SeedPose& p)
{
  const double yaw0 = rep103YawFromSeed(start.theta);
  const double dx = p.x - start.x, dy = p.y - start.y;
  return Planar{ std::cos(yaw0) * dx + std::sin(yaw0) * dy, -std::sin(yaw0) * dx + std::cos(yaw0) * dy,
                 wrapAngle(rep103YawFromSeed(p.theta) - yaw0) };
}

class OdometryIntegratorTest : public ::testing::Test
{
protected:
  VehicleConfig vehicle_;
  DcxConfig fine_ = [] {
    DcxConfig c;
    c.speed_noise = 0.0;
    c.steering_noise = 0.0;
    c.traction_ticks_per_meter = 1e7;
    c.steering_ticks_per_radian = 1e7;
    return c;
  }();

  // Drives a manoeuvre at a 0.01 s model step; dcx every 5 steps, gyro (true mean rate) every 2.
  void drive(OdometryIntegrator& odo, bool with_gyro, bool spoil_dcx_curvature, Planar& truth_out)
  {
    const SeedPose start{ 5.0, -3.0, 0.7 };
    VehicleModel model(vehicle_, start);
    DcxSensor dcx(fine_, vehicle_, 0);
    double last_gyro_theta = start.theta;
    if (with_gyro)
      odo.addGyro(0.0, 0.0);  // the first gyro sample only starts the gyro's clock
    odo.addDcx(0.0, 0.0, 0.0);
    for (int k = 1; k <= 6000; ++k)  // 60 s: accelerate, turn left, turn right, slow down
    {
      const double t = 0.01 * k;
      const DriveReference ref{ t < 50.0 ? 3.0 : 0.5, t < 20.0 ? 0.15 : (t < 40.0 ? -0.25 : 0.05) };
      model.step(ref, 0.01);
      if (with_gyro && k % 2 == 0)
      {
        const double dth = wrapAngle(model.state().pose.theta - last_gyro_theta);
        last_gyro_theta = model.state().pose.theta;
        odo.addGyro(t, dth / 0.02);
      }
      if (k % 5 == 0)
      {
        const DcxMeasurement m = dcx.measure(model.state(), 0.05);
        ASSERT_TRUE(odo.addDcx(t, m.speed, spoil_dcx_curvature ? 0.0 : m.curvature));
      }
    }
    truth_out = inStartFrame(start, model.state().pose);
  }
};

TEST_F(OdometryIntegratorTest, MotorControllerAloneTracksTheTruth)
{
  OdometryIntegrator odo{ OdometryConfig{} };
  Planar truth{};
  drive(odo, false, false, truth);
  const OdometryEstimate& e = odo.estimate();
  EXPECT_FALSE(e.heading_from_gyro);
  // About 120 m driven; only the curvature averaging during steering transients remains.
  EXPECT_NEAR(e.x, truth.x, 0.05);
  EXPECT_NEAR(e.y, truth.y, 0.05);
  EXPECT_NEAR(wrapAngle(e.yaw - truth.yaw), 0.0, 2e-3);
}

TEST_F(OdometryIntegratorTest, GyroHeadingReplacesTheSteering)
{
  OdometryIntegrator odo{ OdometryConfig{} };
  Planar truth{};
  drive(odo, true, true, truth);  // dcx curvature zeroed: heading can only come from the gyro
  const OdometryEstimate& e = odo.estimate();
  EXPECT_TRUE(e.heading_from_gyro);
  EXPECT_NEAR(wrapAngle(e.yaw - truth.yaw), 0.0, 1e-9);
  EXPECT_NEAR(e.x, truth.x, 0.05);
  EXPECT_NEAR(e.y, truth.y, 0.05);
}

TEST_F(OdometryIntegratorTest, ResultDoesNotDependOnTheOrderGyroAndDcxArrive)
{
  // 50 Hz gyro and 20 Hz dcx over 4 s of turning, the gyro delivered 1, 3 or 5 samples ahead of each
  // dcx sample. (A dcx sample must wait until the gyro has passed its stamp: the ROS layer holds it.)
  auto gyroRate = [](int i) { return 0.2 + 0.05 * std::sin(0.3 * i); };
  auto run = [&](int gyro_lead) {
    OdometryIntegrator odo{ OdometryConfig{} };
    int g = 0;
    for (int d = 0; d <= 80; ++d)
    {
      const double t = 0.05 * d;
      while (0.02 * g <= t + 0.02 * gyro_lead)
      {
        odo.addGyro(0.02 * g, gyroRate(g));
        ++g;
      }
      odo.addDcx(t, 1.5, 0.1);
    }
    return odo.estimate();
  };
  const OdometryEstimate a = run(1), b = run(5), c = run(3);
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.y, b.y);
  EXPECT_EQ(a.yaw, b.yaw);
  EXPECT_EQ(a.yaw, c.yaw);
  EXPECT_TRUE(a.heading_from_gyro);
}

TEST_F(OdometryIntegratorTest, HeldSamplesGiveTheSameResultWhenTheGyroTrails)
{
  // The ROS layer holds each dcx sample until gyroReadyFor() (DeadReckoning::drain): this replays that
  // loop with the gyro delivered `gyro_lag` s behind the motor controller, as a gyro simulator trailing
  // by the lockstep's lag (up to 0.2 s) is, and with no gyro at all before the first dcx. The estimate
  // must be the one of a gyro delivered on time: a rule that takes a trailing gyro for a silent one
  // integrates the held samples from curvature instead.
  auto gyroRate = [](int i) { return 0.2 + 0.05 * std::sin(0.3 * i); };
  auto run = [&](double gyro_lag) {
    OdometryIntegrator odo{ OdometryConfig{} };
    std::deque<double> held;
    int g = 0, integrated = 0;
    for (int d = 0; d <= 80; ++d)
    {
      const double t = 0.05 * d;
      while (0.02 * g <= t - gyro_lag + 1e-9)
      {
        odo.addGyro(0.02 * g, gyroRate(g));
        ++g;
      }
      held.push_back(t);
      while (!held.empty() && odo.gyroReadyFor(held.front(), held.back()))
      {
        EXPECT_TRUE(odo.addDcx(held.front(), 1.5, 0.1));
        held.pop_front();
        ++integrated;
      }
    }
    for (; g <= 250; ++g)  // the gyro catches up; the held samples go through
    {
      odo.addGyro(0.02 * g, gyroRate(g));
      while (!held.empty() && odo.gyroReadyFor(held.front(), held.back()))
      {
        EXPECT_TRUE(odo.addDcx(held.front(), 1.5, 0.1));
        held.pop_front();
        ++integrated;
      }
    }
    EXPECT_EQ(integrated, 81) << "lag " << gyro_lag;
    return odo.estimate();
  };
  const OdometryEstimate on_time = run(0.0);
  for (double lag : { 0.05, 0.21, 0.25, 0.5 })
  {
    const OdometryEstimate late = run(lag);
    EXPECT_EQ(late.x, on_time.x) << "lag " << lag;
    EXPECT_EQ(late.y, on_time.y) << "lag " << lag;
    EXPECT_EQ(late.yaw, on_time.yaw) << "lag " << lag;
    EXPECT_TRUE(late.heading_from_gyro) << "lag " << lag;
  }
}

TEST_F(OdometryIntegratorTest, SilentGyroReleasesHeldSamplesAfterGyroWait)
{
  OdometryConfig config;  // gyro_wait 1.0 s
  OdometryIntegrator odo(config);
  EXPECT_FALSE(odo.gyroReadyFor(0.0, 0.95));  // no gyro yet: wait
  EXPECT_TRUE(odo.gyroReadyFor(0.0, 1.05));   // a second of dcx without a gyro: silent
  odo.addGyro(2.0, 0.1);
  EXPECT_TRUE(odo.gyroReadyFor(2.0, 2.0));
  EXPECT_FALSE(odo.gyroReadyFor(2.05, 2.95));
  EXPECT_TRUE(odo.gyroReadyFor(2.05, 3.05));
}

TEST_F(OdometryIntegratorTest, StaleGyroFallsBackToCurvature)
{
  OdometryConfig config;
  OdometryIntegrator odo(config);
  odo.addGyro(0.0, 1.0);
  odo.addDcx(0.0, 1.0, 0.0);
  odo.addDcx(1.0, 1.0, 0.0);  // gyro sample is 1 s old, beyond gyro_timeout
  EXPECT_FALSE(odo.estimate().heading_from_gyro);
  EXPECT_NEAR(odo.estimate().yaw, 0.0, 1e-15);
  EXPECT_NEAR(odo.estimate().x, 1.0, 1e-15);
}

TEST_F(OdometryIntegratorTest, CovarianceStartsAtZeroAndGrowsWithDistance)
{
  OdometryIntegrator odo{ OdometryConfig{} };
  odo.addDcx(0.0, 2.0, 0.1);
  EXPECT_EQ(odo.estimate().covariance.norm(), 0.0);
  double last_trace = 0.0;
  for (int k = 1; k <= 100; ++k)
  {
    odo.addDcx(0.05 * k, 2.0, 0.1);
    const Eigen::Matrix3d& p = odo.estimate().covariance;
    EXPECT_GT(p.trace(), last_trace);
    EXPECT_NEAR((p - p.transpose()).norm(), 0.0, 1e-15);
    last_trace = p.trace();
  }
  // Standing still adds nothing.
  odo.addDcx(5.1, 0.0, 0.1);
  odo.addDcx(5.2, 0.0, 0.1);
  EXPECT_NEAR(odo.estimate().covariance.trace(), last_trace, 1e-12);
}

TEST_F(OdometryIntegratorTest, RejectsNonFiniteAndNonAdvancingSamples)
{
  OdometryIntegrator odo{ OdometryConfig{} };
  EXPECT_TRUE(odo.addDcx(1.0, 1.0, 0.0));
  EXPECT_FALSE(odo.addDcx(1.0, 1.0, 0.0));
  EXPECT_FALSE(odo.addDcx(0.5, 1.0, 0.0));
  EXPECT_FALSE(odo.addDcx(2.0, std::nan(""), 0.0));
  EXPECT_FALSE(odo.addDcx(2.0, 1.0, INFINITY));
  EXPECT_TRUE(odo.addDcx(2.0, 1.0, 0.0));
  EXPECT_NEAR(odo.estimate().x, 1.0, 1e-15);
  odo.reset();
  EXPECT_EQ(odo.estimate().x, 0.0);
}

}  // namespace
}  // namespace romeo
