// Gyro model: Allan figures against the configured ARW and bias instability, exact deterministic
// terms (scale factor, saturation, Earth rate, turn-on bias), timing from stamps, seeds, validate().
#include "romeo/core/noise/allan.h"
#include "romeo/core/common/config_check.h"
#include "romeo/core/noise/gyro_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <vector>

namespace romeo
{
namespace
{

const double kRadPerSecToDegPerHour = 180.0 / M_PI * 3600.0;

GyroConfig gyroNoiseOff()
{
  GyroConfig c;
  c.arw_deg_rt_h = 0.0;
  c.bias_instability_deg_h = 0.0;
  c.turn_on_bias_deg_h = 0.0;
  c.earth_rate = false;
  return c;
}

// Stationary run of `seconds` driven by 0.5 s simulator steps (several samples per call).
std::vector<double> stationary(const GyroConfig& c, double seconds)
{
  GyroModel m(c);
  std::vector<double> out;
  out.reserve(static_cast<std::size_t>(seconds * c.rate_hz) + 1);
  const auto steps = static_cast<long>(seconds / 0.5);
  for (long i = 0; i < steps; ++i)
    for (const GyroSample& s : m.update(0.5 * static_cast<double>(i), 0.0))
      out.push_back(s.rate_z);
  return out;
}

class GyroRate : public ::testing::TestWithParam<double>
{
};

TEST_P(GyroRate, AllanDeviationAtOneSecondIsTheArw)
{
  // Full default model at rest. At T = 1 s the ARW term is N/√T = N; the bias-instability term adds
  // (0.04/1.11)² ≈ 0.1 % in variance. 3600 s give ~3600 independent 1 s clusters: ADEV standard
  // error ≈ 1/√(2·3600) ≈ 1.2 % against the 10 % tolerance.
  GyroConfig c;
  c.rate_hz = GetParam();
  c.seed = 21;
  const std::vector<double> y = stationary(c, 3600.0);
  const double adev = overlappingAllanDeviation(y, 1.0 / c.rate_hz, 1.0);
  const double arw = degPerRootHourToRadPerRootSec(c.arw_deg_rt_h);
  std::cout << "[gyro] " << c.rate_hz << " Hz, N = " << y.size() << ": ADEV(1 s) " << adev * 180.0 / M_PI * 60.0
            << " deg/sqrt(h) (configured ARW " << c.arw_deg_rt_h << ", " << 100.0 * (adev / arw - 1.0) << " %)\n";
  RecordProperty("adev_1s_deg_rt_h", std::to_string(adev * 180.0 / M_PI * 60.0));
  EXPECT_NEAR(adev / arw, 1.0, 0.10);
}

INSTANTIATE_TEST_SUITE_P(FiftyAndHundredHz, GyroRate, ::testing::Values(50.0, 100.0));

TEST(GyroModel, BiasInstabilityFloor)
{
  // White noise off: the Allan curve of the Gauss-Markov bias peaks at T = 1.8926·τ_c = 189 s, and
  // the model sets σ_GM so that the peak equals the configured B. 50 000 s at 50 Hz (2.5 M samples)
  // hold 264 peak-length clusters (~500 τ_c): repeated seeds scatter the estimate by ≈ 5 %,
  // against the 25 % tolerance.
  GyroConfig c;
  c.arw_deg_rt_h = 0.0;
  c.seed = 5;
  const std::vector<double> y = stationary(c, 50000.0);
  const double dt = 1.0 / c.rate_hz;
  const double t_peak = GyroModel::kGmAllanPeakTau * c.bias_tau_s;
  const double floor = overlappingAllanDeviation(y, dt, t_peak) * kRadPerSecToDegPerHour;
  std::cout << "[gyro] bias floor (white off), N = " << y.size() << ": ADEV(" << t_peak << " s) " << floor
            << " deg/h (configured " << c.bias_instability_deg_h << ", " << 100.0 * (floor - 1.0) << " %)\n";
  RecordProperty("bias_floor_deg_h", std::to_string(floor));
  EXPECT_NEAR(floor / c.bias_instability_deg_h, 1.0, 0.25);

  // With the default ARW added back the curve is flat at ≈ B from 30 s to 300 s: print it.
  GyroConfig full;
  full.seed = 5;
  const std::vector<double> yf = stationary(full, 50000.0);
  GyroModel ref(full);
  const double n = degPerRootHourToRadPerRootSec(full.arw_deg_rt_h);
  std::cout << "[gyro] full-model Allan curve, T s: measured / analytic deg/h\n";
  for (double t : { 1.0, 10.0, 30.0, 100.0, 189.26, 300.0, 1000.0 })
  {
    const double measured = overlappingAllanDeviation(yf, dt, t) * kRadPerSecToDegPerHour;
    const double analytic =
        std::sqrt(n * n / t + gaussMarkovAllanVariance(ref.biasSigma(), full.bias_tau_s, t)) * kRadPerSecToDegPerHour;
    std::cout << "[gyro]   " << t << ": " << measured << " / " << analytic << "\n";
    if (t >= 30.0 && t <= 300.0)
    {
      EXPECT_NEAR(measured / full.bias_instability_deg_h, 1.0, 0.25) << "T = " << t;
    }
  }
}

TEST(GyroModel, WhiteNoiseSwitchLeavesTheBiasSequenceAlone)
{
  // The bias is read sample for sample (one sample per 0.02 s call) with the white noise on and off:
  // the two sequences must be the same numbers, not merely alike in σ. A bias drawn from the white
  // noise's stream, or from one stream shared by both, is a different sequence after the first step.
  GyroConfig on;
  on.seed = 9;
  GyroConfig off = on;
  off.arw_deg_rt_h = 0.0;
  GyroModel m_on(on), m_off(off);
  const double fixed = m_off.turnOnBias() + m_off.earthRate();
  std::vector<double> white;
  for (int k = 0; k < 10000; ++k)  // 200 s at 50 Hz
  {
    const double t = 0.02 * k;
    const std::vector<GyroSample> a = m_on.update(t, 0.0), b = m_off.update(t, 0.0);
    ASSERT_EQ(a.size(), 1u);
    ASSERT_EQ(b.size(), 1u);
    ASSERT_EQ(m_on.bias(), m_off.bias()) << "sample " << k << ": the bias sequence changed with the white noise";
    // White noise off, the output is the reported bias plus the fixed terms: the bias compared above
    // is the one in the rate.
    ASSERT_NEAR(b[0].rate_z - m_off.bias(), fixed, 1e-15) << "sample " << k;
    white.push_back(a[0].rate_z - b[0].rate_z);
  }
  // And it moves: 200 s = 2 τ_c of a σ_GM ≈ 7.9e-6 rad/s process.
  EXPECT_GT(std::fabs(m_on.bias() - GyroModel(on).bias()), 1e-9);
  // What is left between the runs is the white noise alone: σ N/√dt (10 000 samples, SE 0.7 %).
  EXPECT_NEAR(sampleStdDev(white) / m_on.whiteSigma(), 1.0, 0.03);
}

TEST(GyroModel, ScaleFactorAndSaturationAreExact)
{
  GyroModel m(gyroNoiseOff());
  double t = 0.0;
  auto at = [&](double rate) {
    t += 0.02;
    const std::vector<GyroSample> s = m.update(t, rate);
    EXPECT_EQ(s.size(), 1u);
    return s.at(0);
  };
  at(0.0);
  EXPECT_EQ(at(1.0).rate_z, 1.0 * (1.0 + 500e-6));
  EXPECT_EQ(at(-2.0).rate_z, -2.0 * (1.0 + 500e-6));
  const double range = 375.0 * M_PI / 180.0;
  EXPECT_NEAR(m.range(), range, 1e-15);
  const GyroSample below = at(6.5);
  EXPECT_FALSE(below.saturated);
  EXPECT_EQ(below.rate_z, 6.5 * (1.0 + 500e-6));
  const GyroSample high = at(10.0);
  EXPECT_TRUE(high.saturated);
  EXPECT_EQ(high.rate_z, m.range());
  const GyroSample low = at(-10.0);
  EXPECT_TRUE(low.saturated);
  EXPECT_EQ(low.rate_z, -m.range());
}

TEST(GyroModel, EarthRateAndFixedTurnOnBias)
{
  GyroConfig c = gyroNoiseOff();
  c.earth_rate = true;
  c.latitude_deg = 37.4;
  GyroModel earth(c);
  EXPECT_NEAR(earth.earthRate() * kRadPerSecToDegPerHour, 9.13, 0.01);
  EXPECT_EQ(earth.update(0.0, 0.0).at(0).rate_z, earth.earthRate());

  GyroConfig t = gyroNoiseOff();
  t.turn_on_bias_deg_h = 15.0;
  GyroModel turn(t);
  EXPECT_NEAR(turn.update(0.0, 0.0).at(0).rate_z * kRadPerSecToDegPerHour, 15.0, 1e-9);
  EXPECT_EQ(turn.turnOnBias(), degPerHourToRadPerSec(15.0));
}

TEST(GyroModel, TurnOnBiasDrawHasTheConfiguredSigma)
{
  // 2 000 seeds: σ standard error 1.6 %.
  std::vector<double> b;
  for (std::uint64_t seed = 0; seed < 2000; ++seed)
  {
    GyroConfig c;
    c.seed = seed;
    b.push_back(GyroModel(c).turnOnBias() * kRadPerSecToDegPerHour);
  }
  EXPECT_NEAR(sampleStdDev(b) / (20.0 / 3.0), 1.0, 0.07);
  EXPECT_NEAR(sampleMean(b), 0.0, 0.6);
}

TEST(GyroModel, SamplesFollowTheStampsAndInterpolateTheTruth)
{
  for (double rate : { 50.0, 100.0 })
  {
    GyroConfig c = gyroNoiseOff();
    c.rate_hz = rate;
    GyroModel m(c);
    std::vector<GyroSample> all;
    for (int i = 0; i <= 200; ++i)  // 10 s of 0.05 s simulator steps, truth a ramp 0.1 rad/s²
      for (const GyroSample& s : m.update(0.05 * i, 0.1 * 0.05 * i))
        all.push_back(s);
    ASSERT_EQ(all.size(), static_cast<std::size_t>(10.0 * rate) + 1);
    for (std::size_t k = 0; k < all.size(); ++k)
    {
      EXPECT_NEAR(all[k].stamp, static_cast<double>(k) / rate, 1e-12);
      EXPECT_NEAR(all[k].rate_z, (1.0 + 500e-6) * 0.1 * all[k].stamp, 1e-12);
    }
  }
  GyroConfig d;
  d.rate_hz = 100.0;
  const GyroModel m(d);
  EXPECT_NEAR(m.whiteSigma() * 180.0 / M_PI, 0.0111, 1e-4);  // docs/reference.md: 0.0111 °/s per sample at 100 Hz
  EXPECT_DOUBLE_EQ(m.variance(), m.whiteSigma() * m.whiteSigma() + m.biasSigma() * m.biasSigma());
  EXPECT_NEAR(m.biasSigma() * kRadPerSecToDegPerHour, 1.0 / GyroModel::kGmAllanPeak, 1e-9);
  GyroModel back(d);
  back.update(1.0, 0.0);
  EXPECT_THROW(back.update(0.5, 0.0), std::invalid_argument);
  EXPECT_THROW(back.update(1.5, std::nan("")), std::invalid_argument);
}

TEST(GyroModel, SameSeedSameSamplesDifferentSeedDifferent)
{
  GyroConfig a;
  a.seed = 77;
  GyroConfig b = a;
  b.seed = 78;
  EXPECT_EQ(stationary(a, 20.0), stationary(a, 20.0));
  EXPECT_NE(stationary(a, 20.0), stationary(b, 20.0));
}

std::string badParam(const GyroConfig& c)
{
  try
  {
    c.validate();
  }
  catch (const ConfigError& e)
  {
    return e.param();
  }
  return "(accepted)";
}

TEST(GyroModel, ValidateNamesTheParameter)
{
  GyroConfig c;
  c.rate_hz = -50.0;
  EXPECT_EQ(badParam(c), "rate_hz");
  c = GyroConfig();
  c.arw_deg_rt_h = -0.1;
  EXPECT_EQ(badParam(c), "arw_deg_rt_h");
  c = GyroConfig();
  c.bias_tau_s = 0.0;
  EXPECT_EQ(badParam(c), "bias_tau_s");
  c = GyroConfig();
  c.bias_instability_deg_h = std::nan("");
  EXPECT_EQ(badParam(c), "bias_instability_deg_h");
  c = GyroConfig();
  c.turn_on_bias_sigma_deg_h = -1.0;
  EXPECT_EQ(badParam(c), "turn_on_bias_sigma_deg_h");
  c = GyroConfig();
  c.turn_on_bias_deg_h = INFINITY;
  EXPECT_EQ(badParam(c), "turn_on_bias_deg_h");
  c = GyroConfig();
  c.scale_factor_ppm = 5e5;
  EXPECT_EQ(badParam(c), "scale_factor_ppm");
  c = GyroConfig();
  c.latitude_deg = -95.0;
  EXPECT_EQ(badParam(c), "latitude_deg");
  c = GyroConfig();
  c.range_dps = 0.0;
  EXPECT_EQ(badParam(c), "range_dps");
  EXPECT_THROW(GyroModel{ c }, ConfigError);
  EXPECT_EQ(badParam(GyroConfig()), "(accepted)");
}

}  // namespace
}  // namespace romeo
