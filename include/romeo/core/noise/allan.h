// Statistics used to verify the noise models: overlapping Allan deviation of a rate series,
// sample autocorrelation, and the analytic Allan variance of a Gauss-Markov process.
#ifndef ROMEO_CORE_NOISE_ALLAN_H
#define ROMEO_CORE_NOISE_ALLAN_H

#include <cstddef>
#include <vector>

namespace romeo
{

/// Overlapping Allan variance of a uniformly sampled rate series y at cluster size m (averaging
/// time T = m·dt), in y's units squared:
///   AVAR(T) = 1 / (2(N − 2m + 1)) · Σ_{k=0}^{N−2m} (ȳ_{k+m} − ȳ_k)²,  ȳ_k = mean(y_k … y_{k+m−1}).
/// Needs 1 <= m <= N/2 (std::invalid_argument otherwise).
double overlappingAllanVariance(const std::vector<double>& y, std::size_t m);

/// Overlapping Allan deviation at averaging time tau_s for samples dt seconds apart; m is
/// tau_s/dt rounded to the nearest integer (>= 1).
double overlappingAllanDeviation(const std::vector<double>& y, double dt, double tau_s);

/// Sample autocorrelation at a lag (in samples): Σ (x_i − x̄)(x_{i+lag} − x̄) / Σ (x_i − x̄)²,
/// the standard (biased, always in [−1, 1]) estimator. Needs lag < N.
double sampleAutocorrelation(const std::vector<double>& x, std::size_t lag);

/// Sample mean.
double sampleMean(const std::vector<double>& x);
/// Sample standard deviation about the mean (divides by N − 1).
double sampleStdDev(const std::vector<double>& x);

/// Analytic Allan variance of a first-order Gauss-Markov process (σ, τ_c) at averaging time T:
///   σ² / x² · (2x − 3 + 4e^{−x} − e^{−2x}),  x = T / τ_c.
double gaussMarkovAllanVariance(double sigma, double tau_c, double averaging_time);

}  // namespace romeo

#endif  // ROMEO_CORE_NOISE_ALLAN_H
