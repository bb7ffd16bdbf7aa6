#include <cmath>

#include <gtest/gtest.h>

#include "romeo/core/config_check.h"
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

TEST_F(DcxSensorTest, ARearWheelEncoderReadsTheWheelsSpeedOnACurve)
{
  // Steady on a 5 m circle at 2 m/s (and at -1 m/s, the reverse limit): the inner (left) rear wheel runs
  // at v (1 - gamma W/2), the outer at v (1 + gamma W/2); straight ahead all three read v.
  const double gamma = 0.2, half = 0.5 * vehicle_.track, dt = 0.05;
  const double quantum = 1.0 / quiet_.traction_ticks_per_meter / dt;
  struct Case
  {
    DcxSpeedPoint at;
    double expected;
  } cases[] = { { DcxSpeedPoint::Centre, 1.0 }, { DcxSpeedPoint::RearLeft, 1.0 - gamma * half },
                { DcxSpeedPoint::RearRight, 1.0 + gamma * half } };
  for (const Case& c : cases)
    for (const double v : { 2.0, -1.0 })  // and reversing on the same circle
    {
      DcxConfig config = quiet_;
      config.speed_at = c.at;
      DcxSensor sensor(config, vehicle_, 1);
      VehicleModel model(vehicle_, SeedPose{});
      VehicleState s;
      s.speed = v;
      s.curvature = gamma;
      model.setState(s);
      sensor.measure(model.state(), dt);  // the counts' origin
      for (int k = 0; k < 40; ++k)
      {
        model.step(DriveReference{ v, gamma }, dt);
        EXPECT_NEAR(sensor.measure(model.state(), dt).speed, v * c.expected, quantum) << dcxSpeedPointName(c.at);
      }
      model.step(DriveReference{ v, 0.0 }, 40.0);  // the steering settles straight
      sensor.measure(model.state(), 40.0);
      model.step(DriveReference{ v, 0.0 }, dt);
      EXPECT_NEAR(sensor.measure(model.state(), dt).speed, v, quantum) << dcxSpeedPointName(c.at);
    }
}

TEST_F(DcxSensorTest, ARearWheelsTravelIsItsOwnPathLengthThroughTransients)
{
  // From rest, both lags moving: the encoder's travel against an independent integral of the wheel's
  // speed v(t) (1 - gamma(t) W/2), trapezoids on 1 ms steps of the model.
  DcxConfig config = quiet_;
  config.speed_at = DcxSpeedPoint::RearLeft;
  config.traction_ticks_per_meter = 1e6;
  DcxSensor sensor(config, vehicle_, 1);
  VehicleModel model(vehicle_, SeedPose{});
  const double dt = 1e-3, half = 0.5 * vehicle_.track;
  double integral = 0.0, before = 0.0;
  for (int k = 0; k < 4000; ++k)
  {
    model.step(DriveReference{ 2.0, k < 2000 ? 0.3 : -0.3 }, dt);
    const double after = model.state().speed * (1.0 - model.state().curvature * half);
    integral += 0.5 * (before + after) * dt;
    before = after;
  }
  const DcxMeasurement m = sensor.measure(model.state(), 4.0);
  EXPECT_NEAR(static_cast<double>(m.traction_ticks) / config.traction_ticks_per_meter, integral, 1e-4);
  EXPECT_GT(std::fabs(integral - model.state().distance), 0.05) << "the wheel's travel differs from the centre's";
}

TEST(DcxSpeedPoint, NamesParseAndBadOnesNameTheParameter)
{
  for (const DcxSpeedPoint p : { DcxSpeedPoint::Centre, DcxSpeedPoint::RearLeft, DcxSpeedPoint::RearRight })
    EXPECT_EQ(dcxSpeedPointFromName(dcxSpeedPointName(p)), p);
  EXPECT_EQ(dcxSpeedPointName(DcxSpeedPoint::RearLeft), "rear_left");
  try
  {
    dcxSpeedPointFromName("left");
    FAIL() << "accepted 'left'";
  }
  catch (const ConfigError& e)
  {
    EXPECT_EQ(e.param(), "dcx_speed_at");
  }
}

}  // namespace
}  // namespace romeo
