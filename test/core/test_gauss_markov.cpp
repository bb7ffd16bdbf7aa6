// Gauss-Markov process: the exact discretisation keeps σ and the lag-τ autocorrelation right at any
// sample rate. Statistics: over a run of L = 10 000·τ, for dt ≪ τ, the sample σ has a relative
// standard error √(τ / 2L) ≈ 0.7 % and the lag-τ autocorrelation a standard error
// √((1 − 3e⁻²)·τ / L) ≈ 0.008 (Bartlett's formula for an AR(1)), so the 5 % and 0.05 tolerances
// are more than 6σ away: the test does not flake, yet a rate-dependent discretisation fails it.
#include "romeo/core/noise/allan.h"
#include "romeo/core/common/config_check.h"
#include "romeo/core/noise/gauss_markov.h"
#include "romeo/core/common/random.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <vector>

namespace romeo
{
namespace
{

constexpr double kSigma = 0.5;  // m, the DGPS profile's GM σ
constexpr double kTau = 2.0;    // s; short so that 10 000·τ is cheap
constexpr double kRunLength = 10000.0 * kTau;

std::vector<double> run(double rate_hz, std::uint64_t seed, GaussMarkovStart start = GaussMarkovStart::kSteadyState)
{
  Rng rng(seed);
  GaussMarkov gm(kSigma, kTau, start, rng);
  const double dt = 1.0 / rate_hz;
  const auto n = static_cast<std::size_t>(kRunLength * rate_hz);
  std::vector<double> out;
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i)
    out.push_back(gm.step(dt, rng));
  return out;
}

class GaussMarkovRate : public ::testing::TestWithParam<double>
{
};

TEST_P(GaussMarkovRate, SigmaAndLagTauAutocorrelationAreExact)
{
  const double rate = GetParam();
  const std::vector<double> b = run(rate, 42);
  const auto lag = static_cast<std::size_t>(std::lround(kTau * rate));
  const double sigma = sampleStdDev(b);
  const double rho = sampleAutocorrelation(b, lag);
  std::cout << "[gauss_markov] rate " << rate << " Hz, N = " << b.size() << " samples (" << kRunLength / kTau
            << " tau): sigma " << sigma << " (configured " << kSigma << ", " << 100.0 * (sigma / kSigma - 1.0)
            << " %), rho(tau) " << rho << " (e^-1 = " << std::exp(-1.0) << ", diff " << rho - std::exp(-1.0)
            << ")\n";
  RecordProperty("sigma", std::to_string(sigma));
  RecordProperty("rho_tau", std::to_string(rho));
  EXPECT_NEAR(sigma / kSigma, 1.0, 0.05);
  EXPECT_NEAR(rho, std::exp(-1.0), 0.05);
}

INSTANTIATE_TEST_SUITE_P(FiveAndFiftyHz, GaussMarkovRate, ::testing::Values(5.0, 50.0));

TEST(GaussMarkov, VariableStepKeepsSigma)
{
  // Steps from 1 ms to 1.5·τ in a fixed pseudo-random pattern: an exact discretisation does not care.
  Rng rng(7);
  Rng dt_rng(8);
  GaussMarkov gm(kSigma, kTau, GaussMarkovStart::kSteadyState, rng);
  std::vector<double> b;
  double t = 0.0;
  while (t < kRunLength)
  {
    const double dt = 0.001 + 1.5 * kTau * uniform01(dt_rng) * uniform01(dt_rng);
    t += dt;
    b.push_back(gm.step(dt, rng));
  }
  // Samples are not evenly spaced; the effective count is still ≥ L/(2τ), so σ error ≲ 1 %.
  const double sigma = sampleStdDev(b);
  std::cout << "[gauss_markov] variable dt, N = " << b.size() << ": sigma " << sigma << " (configured " << kSigma
            << ")\n";
  EXPECT_NEAR(sigma / kSigma, 1.0, 0.05);
}

TEST(GaussMarkov, StartsAtZeroOrFromSteadyState)
{
  Rng rng(1);
  GaussMarkov zero(kSigma, kTau);
  EXPECT_EQ(zero.value(), 0.0);
  GaussMarkov zero2(kSigma, kTau, GaussMarkovStart::kZero, rng);
  EXPECT_EQ(zero2.value(), 0.0);
  // A steady-state start is one N(0, σ²) draw from the engine passed in.
  Rng a(5);
  Rng b(5);
  GaussMarkov steady(kSigma, kTau, GaussMarkovStart::kSteadyState, a);
  EXPECT_DOUBLE_EQ(steady.value(), kSigma * standardNormal(b));
}

TEST(GaussMarkov, ZeroStepIsIdentityAndDrawsNothing)
{
  Rng rng(3);
  GaussMarkov gm(kSigma, kTau, GaussMarkovStart::kSteadyState, rng);
  const double before = gm.value();
  Rng copy = rng;
  EXPECT_EQ(gm.step(0.0, rng), before);
  EXPECT_TRUE(rng == copy);
  EXPECT_THROW(gm.step(-0.1, rng), std::invalid_argument);
}

TEST(GaussMarkov, DecaysDeterministicallyWithZeroSigma)
{
  Rng rng(3);
  GaussMarkov gm(0.0, kTau);
  gm.set(1.0);
  gm.step(kTau, rng);
  EXPECT_NEAR(gm.value(), std::exp(-1.0), 1e-15);
  EXPECT_DOUBLE_EQ(GaussMarkov::correlation(kTau, kTau), std::exp(-1.0));
}

TEST(GaussMarkov, SameSeedSameSequenceDifferentSeedDifferent)
{
  const std::vector<double> a = run(5.0, 11);
  const std::vector<double> b = run(5.0, 11);
  const std::vector<double> c = run(5.0, 12);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

TEST(GaussMarkov, RejectsBadParameters)
{
  try
  {
    GaussMarkov gm(-1.0, kTau);
    FAIL() << "negative sigma accepted";
  }
  catch (const ConfigError& e)
  {
    EXPECT_EQ(e.param(), "sigma");
  }
  try
  {
    GaussMarkov gm(kSigma, 0.0);
    FAIL() << "zero tau accepted";
  }
  catch (const ConfigError& e)
  {
    EXPECT_EQ(e.param(), "tau_s");
  }
}

TEST(Allan, GaussMarkovAllanMatchesTheAnalyticCurve)
{
  // The estimator checked against the closed form on a GM series at 10 Hz, T = τ and 2τ
  // (L = 10 000·τ: about 5 000 independent 2τ windows, ADEV standard error ≈ 2 %).
  const double rate = 10.0;
  Rng rng(99);
  GaussMarkov gm(kSigma, kTau, GaussMarkovStart::kSteadyState, rng);
  std::vector<double> b;
  for (int i = 0; i < static_cast<int>(kRunLength * rate); ++i)
    b.push_back(gm.step(1.0 / rate, rng));
  for (double t : { kTau, 2.0 * kTau })
  {
    const double measured = overlappingAllanDeviation(b, 1.0 / rate, t);
    const double expected = std::sqrt(gaussMarkovAllanVariance(kSigma, kTau, t));
    std::cout << "[allan] GM ADEV at T = " << t << " s: " << measured << " (analytic " << expected << ")\n";
    EXPECT_NEAR(measured / expected, 1.0, 0.10);
  }
}

TEST(Allan, WhiteNoiseAndAutocorrelationBasics)
{
  Rng rng(5);
  std::vector<double> w;
  for (int i = 0; i < 100000; ++i)
    w.push_back(standardNormal(rng));
  // White noise: AVAR(m) = σ²/m; one-sample lag autocorrelation ≈ 0 (±0.003 at 1σ).
  EXPECT_NEAR(overlappingAllanVariance(w, 10) * 10.0, 1.0, 0.05);
  EXPECT_NEAR(sampleAutocorrelation(w, 1), 0.0, 0.02);
  EXPECT_DOUBLE_EQ(sampleAutocorrelation(w, 0), 1.0);
  EXPECT_THROW(overlappingAllanVariance(w, 60000), std::invalid_argument);
  EXPECT_THROW(overlappingAllanVariance(w, 0), std::invalid_argument);
  EXPECT_THROW(sampleAutocorrelation(w, w.size()), std::invalid_argument);
}

TEST(Allan, PeakOfGaussMarkovAllanDeviation)
{
  // The constants the gyro model uses to turn "bias instability" into σ_GM: the maximum of
  // √(AVAR_GM(T)) / σ over T is 0.61736 at T = 1.8926·τ_c.
  double best = 0.0;
  double best_x = 0.0;
  for (double x = 0.5; x < 5.0; x += 1e-4)
  {
    const double v = std::sqrt(gaussMarkovAllanVariance(1.0, 1.0, x));
    if (v > best)
    {
      best = v;
      best_x = x;
    }
  }
  EXPECT_NEAR(best, 0.6173643, 1e-6);
  EXPECT_NEAR(best_x, 1.8926, 1e-3);
  // The small-x series branch meets the closed form continuously.
  EXPECT_NEAR(gaussMarkovAllanVariance(1.0, 1.0, 0.999e-3) / gaussMarkovAllanVariance(1.0, 1.0, 1.001e-3), 1.0,
              3e-3);
}

}  // namespace
}  // namespace romeo
