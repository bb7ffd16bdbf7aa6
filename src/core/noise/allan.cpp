#include "romeo/core/noise/allan.h"

#include <cmath>
#include <numeric>
#include <stdexcept>

namespace romeo
{

double overlappingAllanVariance(const std::vector<double>& y, std::size_t m)
{
  const std::size_t n = y.size();
  if (m < 1 || 2 * m > n)
    throw std::invalid_argument("overlappingAllanVariance: need 1 <= m <= N/2");
  // Cluster means from a running sum of the mean-removed series: removing the mean changes no
  // difference ȳ_{k+m} − ȳ_k but keeps the running sum small, so millions of samples around a
  // large constant bias do not cost precision.
  const double mean = sampleMean(y);
  std::vector<double> cum(n + 1, 0.0);
  for (std::size_t i = 0; i < n; ++i)
    cum[i + 1] = cum[i] + (y[i] - mean);
  const double inv_m = 1.0 / static_cast<double>(m);
  double sum = 0.0;
  const std::size_t terms = n - 2 * m + 1;
  for (std::size_t k = 0; k < terms; ++k)
  {
    // ȳ_{k+m} − ȳ_k = (S_{k+2m} − 2·S_{k+m} + S_k) / m
    const double d = (cum[k + 2 * m] - 2.0 * cum[k + m] + cum[k]) * inv_m;
    sum += d * d;
  }
  return sum / (2.0 * static_cast<double>(terms));
}

double overlappingAllanDeviation(const std::vector<double>& y, double dt, double tau_s)
{
  if (!(dt > 0.0) || !(tau_s > 0.0))
    throw std::invalid_argument("overlappingAllanDeviation: dt and tau_s must be > 0");
  const double m = std::round(tau_s / dt);
  return std::sqrt(overlappingAllanVariance(y, static_cast<std::size_t>(m < 1.0 ? 1.0 : m)));
}

double sampleMean(const std::vector<double>& x)
{
  if (x.empty())
    throw std::invalid_argument("sampleMean: empty series");
  return std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size());
}

double sampleStdDev(const std::vector<double>& x)
{
  if (x.size() < 2)
    throw std::invalid_argument("sampleStdDev: need at least two samples");
  const double mean = sampleMean(x);
  double ss = 0.0;
  for (double v : x)
    ss += (v - mean) * (v - mean);
  return std::sqrt(ss / static_cast<double>(x.size() - 1));
}

double sampleAutocorrelation(const std::vector<double>& x, std::size_t lag)
{
  if (lag >= x.size())
    throw std::invalid_argument("sampleAutocorrelation: lag must be < N");
  const double mean = sampleMean(x);
  double num = 0.0;
  double den = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i)
  {
    const double d = x[i] - mean;
    den += d * d;
    if (i + lag < x.size())
      num += d * (x[i + lag] - mean);
  }
  return den > 0.0 ? num / den : 0.0;
}

double gaussMarkovAllanVariance(double sigma, double tau_c, double averaging_time)
{
  const double x = averaging_time / tau_c;
  // For x ≪ 1 the bracket cancels catastrophically; its series is (2/3)·x³ − (1/2)·x⁴ + …, so
  // AVAR ≈ σ²·(2x/3 − x²/2).
  if (x < 1e-3)
    return sigma * sigma * (2.0 * x / 3.0 - 0.5 * x * x);
  return sigma * sigma / (x * x) * (2.0 * x - 3.0 + 4.0 * std::exp(-x) - std::exp(-2.0 * x));
}

}  // namespace romeo
