#include <cmath>

#include <gtest/gtest.h>

#include "romeo/core/dcx_sensor.h"

namespace romeo
{
namespace
{

class DcxSensorTest : public ::testing::Test
{
protected:
  VehicleConfig vehicle_;
  DcxConfig quiet_ = [] {
    DcxConfig c;
    c.speed_noise = 0.0;
    c.steering_noise = 0.0;
    return c;
  }();
};

TEST_F(DcxSensorTest, NoiselessSpeedIsTheMeanOverThePeriodUpToOneCount)
{
  DcxSensor sensor(quiet_, vehicle_, 1);
  VehicleModel model(vehicle_, SeedPose{});
  const double dt = 0.05, quantum = 1.0 / quiet_.traction_ticks_per_meter / dt;
  for (int k = 0; k < 100; ++k)
  {
    const double before = model.state().distance;
    model.step(DriveReference{ 2.0, 0.1 }, dt);
    const DcxMeasurement m = sensor.measure(model.state(), dt);
    EXPECT_NEAR(m.speed, (model.state().distance - before) / dt, quantum) << k;
    EXPECT_EQ(m.traction_ticks, std::llround(model.state().distance * quiet_.traction_ticks_per_meter));
    const double alpha = std::atan(model.state().curvature * vehicle_.wheelbase);
    EXPECT_NEAR(m.steering_angle, alpha, 0.5 / quiet_.steering_ticks_per_radian);
    EXPECT_NEAR(m.curvature, std::tan(m.steering_angle) / vehicle_.wheelbase, 1e-15);
  }
}

TEST_F(DcxSensorTest, SameSeedSameNoiseDifferentSeedDifferentNoise)
{
  DcxConfig noisy;
  VehicleState s;
  s.speed = 1.0;
  DcxSensor a(noisy, vehicle_, 7), b(noisy, vehicle_, 7), c(noisy, vehicle_, 8);
  bool differs = false;
  for (int k = 0; k < 50; ++k)
  {
    s.distance += 0.05;
    const DcxMeasurement ma = a.measure(s, 0.05), mb = b.measure(s, 0.05), mc = c.measure(s, 0.05);
    EXPECT_EQ(ma.speed, mb.speed);
    EXPECT_EQ(ma.steering_ticks, mb.steering_ticks);
    differs = differs || ma.speed != mc.speed;
  }
  EXPECT_TRUE(differs);
}

TEST_F(DcxSensorTest, NoiseHasTheConfiguredSigma)
{
  DcxConfig noisy;
  noisy.speed_noise = 0.05;
  DcxSensor sensor(noisy, vehicle_, 3);
  VehicleState s;
  double sum = 0.0, sum2 = 0.0;
  const int n = 20000;
  for (int k = 0; k < n; ++k)
  {
    s.distance += 0.1;  // 2 m/s over 0.05 s, exactly 1000 counts
    const double e = sensor.measure(s, 0.05).speed - 2.0;
    sum += e;
    sum2 += e * e;
  }
  const double mean = sum / n, sigma = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 4.0 * 0.05 / std::sqrt(n));
  EXPECT_NEAR(sigma, 0.05, 0.05 * 0.03);
}

}  // namespace
}  // namespace romeo
