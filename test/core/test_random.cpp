// CounterNoise, the counter-based noise of the laser and the sonar: the Philox4x32-10 words against the
// published known-answer vectors, the N(0, 1) and U[0, 1) samples' statistics, and independence
// between neighbouring beams, epochs, lanes, sensors, robots and seeds. Statistical bounds are a few
// standard errors wide at a fixed seed: deterministic, and a wrong σ, mean or shape fails them (the
// comment at each bound names what fails it).
#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

#include <gtest/gtest.h>

#include "romeo/core/random.h"

namespace romeo
{
namespace
{

// Random123's tests/kat_vectors, "philox4x32 10" lines: counter (4 words), key (2 words), output.
TEST(CounterNoise, PhiloxMatchesTheKnownAnswerVectors)
{
  struct Kat
  {
    std::uint32_t ctr[4], key[2], out[4];
  };
  const Kat kats[] = {
    { { 0, 0, 0, 0 }, { 0, 0 }, { 0x6627e8d5, 0xe169c58d, 0xbc57ac4c, 0x9b00dbd8 } },
    { { 0xffffffff, 0xffffffff, 0xffffffff, 0xffffffff },
      { 0xffffffff, 0xffffffff },
      { 0x408f276d, 0x41c83b0e, 0xa20bc7c6, 0x6d5451fd } },
    { { 0x243f6a88, 0x85a308d3, 0x13198a2e, 0x03707344 },
      { 0xa4093822, 0x299f31d0 },
      { 0xd16cfe09, 0x94fdcceb, 0x5001e420, 0x24126ea1 } },
  };
  for (const Kat& k : kats)
  {
    // bits(epoch, index, lane): counter words (epoch low, epoch high, index, lane); key low word first.
    const CounterNoise noise((static_cast<std::uint64_t>(k.key[1]) << 32) | k.key[0]);
    const std::int64_t epoch = static_cast<std::int64_t>((static_cast<std::uint64_t>(k.ctr[1]) << 32) | k.ctr[0]);
    const std::array<std::uint32_t, 4> w = noise.bits(epoch, k.ctr[2], k.ctr[3]);
    for (int i = 0; i < 4; ++i)
      EXPECT_EQ(w[i], k.out[i]) << "word " << i << " of counter " << std::hex << k.ctr[0];
  }
}

TEST(CounterNoise, ASampleIsAFunctionOfItsCoordinatesOnly)
{
  const CounterNoise a(42), b(42);
  // Drawn in any order, any number of times: the same number.
  const double first = a.normal(7, 3, 0);
  for (int k = 0; k < 100; ++k)
    a.normal(k, 5, 0);
  EXPECT_EQ(a.normal(7, 3, 0), first);
  EXPECT_EQ(b.normal(7, 3, 0), first);
  // Every coordinate matters.
  EXPECT_NE(a.normal(8, 3, 0), first);
  EXPECT_NE(a.normal(7, 4, 0), first);
  EXPECT_NE(a.normal(7, 3, 1), first);
  EXPECT_NE(CounterNoise(43).normal(7, 3, 0), first);
  // The epoch's high word counts too (long runs, negative indices never alias).
  EXPECT_NE(a.normal(7 + (std::int64_t(1) << 32), 3, 0), first);
  EXPECT_NE(a.normal(-7, 3, 0), a.normal(7, 3, 0));
}

struct Moments
{
  double mean = 0, var = 0, skew = 0, kurt = 0;  // kurt: excess kurtosis
};

Moments momentsOf(const std::vector<double>& x)
{
  Moments m;
  const double n = static_cast<double>(x.size());
  for (double v : x)
    m.mean += v / n;
  double m2 = 0, m3 = 0, m4 = 0;
  for (double v : x)
  {
    const double d = v - m.mean;
    m2 += d * d / n;
    m3 += d * d * d / n;
    m4 += d * d * d * d / n;
  }
  m.var = m2;
  m.skew = m3 / std::pow(m2, 1.5);
  m.kurt = m4 / (m2 * m2) - 3.0;
  return m;
}

// Kolmogorov-Smirnov distance between the sample and a CDF.
double ksDistance(std::vector<double> x, const std::function<double(double)>& cdf)
{
  std::sort(x.begin(), x.end());
  const double n = static_cast<double>(x.size());
  double d = 0;
  for (std::size_t i = 0; i < x.size(); ++i)
  {
    const double f = cdf(x[i]);
    d = std::max({ d, f - i / n, (i + 1) / n - f });
  }
  return d;
}

double normalCdf(double z)
{
  return 0.5 * std::erfc(-z / std::sqrt(2.0));
}

constexpr int kN = 400000;

TEST(CounterNoise, NormalSamplesAreStandardNormal)
{
  // Laid out as a laser lays its draws: 1000 epochs x 400 beams, lane 0.
  const CounterNoise noise(deriveSeed(deriveSeed(77, 31), 3));
  std::vector<double> z;
  z.reserve(kN);
  for (int k = 0; k < kN / 400; ++k)
    for (std::uint32_t i = 0; i < 400; ++i)
      z.push_back(noise.normal(k, i, 0));
  const Moments m = momentsOf(z);
  // Standard errors at n = 4e5: mean 1.6e-3, variance 2.2e-3, skewness 3.9e-3, excess kurtosis 7.7e-3.
  EXPECT_NEAR(m.mean, 0.0, 0.008);  // 5 SE: an offset of 1 % of sigma fails
  EXPECT_NEAR(m.var, 1.0, 0.011);   // 5 SE: sigma off by 1.1 % fails
  EXPECT_NEAR(m.skew, 0.0, 0.02);
  // Uniform noise of the same sigma has excess kurtosis -1.2, a Laplace +3, Box-Muller's sum of both
  // lanes is still normal but of variance 2 (caught above).
  EXPECT_NEAR(m.kurt, 0.0, 0.04);
  // KS: the 0.1 % critical value at n = 4e5 is 1.95 / sqrt(n) = 3.1e-3; a Student t with 30 degrees of
  // freedom rescaled to unit variance lies 6e-3 away from N(0, 1).
  const double ks = ksDistance(z, normalCdf);
  std::printf("  normal: n %d, mean %.2e, var %.5f, skew %.2e, excess kurtosis %.2e, KS %.2e\n", kN, m.mean, m.var,
              m.skew, m.kurt, ks);
  EXPECT_LT(ks, 1.95 / std::sqrt(static_cast<double>(kN)));
  // Tails: P(|z| > 3) = 2.70e-3 (SE 8.2e-5), no sample beyond the transform's bound.
  const double beyond3 = std::count_if(z.begin(), z.end(), [](double v) { return std::fabs(v) > 3.0; }) /
                         static_cast<double>(kN);
  EXPECT_NEAR(beyond3, 2.6998e-3, 4.1e-4);
  EXPECT_LT(*std::max_element(z.begin(), z.end()), 9.5);
  EXPECT_GT(*std::min_element(z.begin(), z.end()), -9.5);
}

TEST(CounterNoise, UniformSamplesAreUniform)
{
  const CounterNoise noise(deriveSeed(deriveSeed(77, 31), 4));
  std::vector<double> u;
  u.reserve(kN);
  for (int k = 0; k < kN / 20; ++k)
    for (std::uint32_t j = 1; j <= 20; ++j)
      u.push_back(noise.uniform(k, 3, j));
  EXPECT_GE(*std::min_element(u.begin(), u.end()), 0.0);
  EXPECT_LT(*std::max_element(u.begin(), u.end()), 1.0);
  const Moments m = momentsOf(u);
  EXPECT_NEAR(m.mean, 0.5, 5 * std::sqrt(1.0 / 12 / kN));
  EXPECT_NEAR(m.var, 1.0 / 12, 5 * std::sqrt(1.0 / 180 / kN));
  EXPECT_LT(ksDistance(u, [](double x) { return std::clamp(x, 0.0, 1.0); }), 1.95 / std::sqrt(double(kN)));
}

// Pearson correlation of pairs drawn by two functions of the same i.
double correlation(int n, const std::function<double(int)>& x, const std::function<double(int)>& y)
{
  double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
  for (int i = 0; i < n; ++i)
  {
    const double a = x(i), b = y(i);
    sx += a;
    sy += b;
    sxx += a * a;
    syy += b * b;
    sxy += a * b;
  }
  const double cov = sxy / n - sx / n * sy / n;
  return cov / std::sqrt((sxx / n - sx / n * sx / n) * (syy / n - sy / n * sy / n));
}

TEST(CounterNoise, NeighbouringCoordinatesAreIndependent)
{
  // For independent pairs the sample correlation is N(0, 1/n): SE 3.2e-3 at n = 1e5; bound 5 SE.
  // A generator that ignores one coordinate (the same noise on every beam, every epoch, every sonar,
  // every robot) correlates 1 there.
  constexpr int n = 100000;
  const double bound = 5.0 / std::sqrt(static_cast<double>(n));
  auto key = [](std::uint64_t seed, std::uint64_t robot, std::uint64_t sensor) {
    return deriveSeed(deriveSeed(seed, robot), sensor);  // what sensorSeed() is (test_sensor_messages)
  };
  const CounterNoise laser(key(7, 31, 3));
  auto beam = [&](int i) { return laser.normal(i / 360, i % 360, 0); };
  struct Case
  {
    const char* name;
    std::function<double(int)> other;
  };
  const std::vector<Case> cases = {
    { "next beam", [&](int i) { return laser.normal(i / 360, i % 360 + 1, 0); } },
    { "next epoch", [&](int i) { return laser.normal(i / 360 + 1, i % 360, 0); } },
    { "next lane", [&](int i) { return laser.normal(i / 360, i % 360, 1); } },
    { "epoch 2^32 later", [&](int i) { return laser.normal(i / 360 + (std::int64_t(1) << 32), i % 360, 0); } },
    { "other sensor (sonar stream)",
      [&](int i) { return CounterNoise(key(7, 31, 4)).normal(i / 360, i % 360, 0); } },
    { "next robot", [&](int i) { return CounterNoise(key(7, 32, 3)).normal(i / 360, i % 360, 0); } },
    { "next seed", [&](int i) { return CounterNoise(key(8, 31, 3)).normal(i / 360, i % 360, 0); } },
  };
  for (const Case& c : cases)
  {
    const double r = correlation(n, beam, c.other);
    std::printf("  correlation with %-30s %+.2e\n", c.name, r);
    EXPECT_LT(std::fabs(r), bound) << c.name;
  }
  // Squares too (independence, not only zero correlation): |z| shared across a pair would show here.
  const double r2 = correlation(
      n, [&](int i) { return beam(i) * beam(i); },
      [&](int i) { return laser.normal(i / 360, i % 360 + 1, 0) * laser.normal(i / 360, i % 360 + 1, 0); });
  EXPECT_LT(std::fabs(r2), bound);
}

}  // namespace
}  // namespace romeo
