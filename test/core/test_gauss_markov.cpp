// Gauss-Markov process: the exact discretisation keeps σ and the lag-τ autocorrelation right at any
// sample rate. Two checks, each failing a rate-dependent discretisation such as forward Euler
// (b ← (1 − dt/τ)·b + σ·√(2dt/τ)·n):
// - one step is the exact solution, to rounding: φ = e^{−dt/τ} (σ = 0) and the drive
//   σ·√(1 − e^{−2dt/τ}) times the engine's next normal, at 5 Hz and 50 Hz (τ = 2 s). Euler is off by
//   0.5 % (φ) and 5 % (drive) at 5 Hz, 0.005 % and 0.5 % at 50 Hz: far beyond 1e-12.
// - statistically at 5 Hz (dt = τ/10), where Euler's stationary σ is 2.6 % high and its lag-τ
//   autocorrelation 0.9¹⁰ = 0.349 instead of e⁻¹ = 0.368: over L = 400 000·τ (4·10⁶ samples) the
//   sample σ has a relative standard error √((1 + φ²)/(1 − φ²)/(2N)) ≈ 0.11 % and ρ(τ) one of
//   ≈ 0.0012 (Bartlett's formula for an AR(1)), so the 1 % and 0.006 tolerances are ≥ 5 standard
//   errors from the exact values and ≥ 10 from Euler's.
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

std::vector<double> run(double rate_hz, std::uint64_t seed, GaussMarkovStart start = GaussMarkovStart::kSteadyState,
                        double length = kRunLength)
{
  Rng rng(seed);
  GaussMarkov gm(kSigma, kTau, start, rng);
  const double dt = 1.0 / rate_hz;
  const auto n = static_cast<std::size_t>(length * rate_hz);
  std::vector<double> out;
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i)
    out.push_back(gm.step(dt, rng));
  return out;
}

class GaussMarkovRate : public ::testing::TestWithParam<double>
{
};

TEST_P(GaussMarkovRate, OneStepIsTheExactSolution)
{
  const double dt = 1.0 / GetParam();
  // Decay: σ = 0, b = 1, one step gives φ.
  Rng rng(3);
  GaussMarkov decay(0.0, kTau);
  decay.set(1.0);
  EXPECT_NEAR(decay.step(dt, rng), std::exp(-dt / kTau), 1e-15) << "phi at dt " << dt;
  // Drive: b = 0, one step gives σ·√(1 − e^{−2dt/τ})·n with n the engine's next normal.
  const double drive = kSigma * std::sqrt(1.0 - std::exp(-2.0 * dt / kTau));
  for (std::uint64_t seed = 1; seed <= 20; ++seed)
  {
    Rng a(seed), b(seed);
    GaussMarkov gm(kSigma, kTau);
    const double n = standardNormal(b);
    EXPECT_NEAR(gm.step(dt, a), drive * n, 1e-12 * drive * (1.0 + std::fabs(n))) << "seed " << seed;
    // And both together from a non-zero start: φ·b + drive·n.
    gm.set(0.3);
    const double n2 = standardNormal(b);
    EXPECT_NEAR(gm.step(dt, a), std::exp(-dt / kTau) * 0.3 + drive * n2, 1e-12) << "seed " << seed;
  }
}

INSTANTIATE_TEST_SUITE_P(FiveAndFiftyHz, GaussMarkovRate, ::testing::Values(5.0, 50.0));

TEST(GaussMarkov, SigmaAndLagTauAutocorrelationAreExactAtFiveHz)
{
  const double rate = 5.0;
  const double length = 400000.0 * kTau;
  const std::vector<double> b = run(rate, 42, GaussMarkovStart::kSteadyState, length);
  const auto lag = static_cast<std::size_t>(std::lround(kTau * rate));
  const double sigma = sampleStdDev(b);
  const double rho = sampleAutocorrelation(b, lag);
  std::cout << "[gauss_markov] rate " << rate << " Hz, N = " << b.size() << " samples (" << length / kTau
            << " tau): sigma " << sigma << " (configured " << kSigma << ", " << 100.0 * (sigma / kSigma - 1.0)
            << " %), rho(tau) " << rho << " (e^-1 = " << std::exp(-1.0) << ", diff " << rho - std::exp(-1.0)
            << ")\n";
  RecordProperty("sigma", std::to_string(sigma));
  RecordProperty("rho_tau", std::to_string(rho));
  EXPECT_NEAR(sigma / kSigma, 1.0, 0.01);
  EXPECT_NEAR(rho, std::exp(-1.0), 0.006);
}

TEST(GaussMarkov, SigmaAndLagTauAutocorrelationAtFiftyHz)
{
  // dt ≪ τ: the statistics of L = 10 000·τ (σ SE 0.7 %, ρ SE 0.008), 5 % and 0.05 as before. The
  // discretisation at this rate is pinned by OneStepIsTheExactSolution.
  const std::vector<double> b = run(50.0, 42);
  const double sigma = sampleStdDev(b);
  const double rho = sampleAutocorrelation(b, 100);
  std::cout << "[gauss_markov] rate 50 Hz, N = " << b.size() << ": sigma " << sigma << ", rho(tau) " << rho << "\n";
  EXPECT_NEAR(sigma / kSigma, 1.0, 0.05);
  EXPECT_NEAR(rho, std::exp(-1.0), 0.05);
}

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
