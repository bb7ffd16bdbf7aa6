// First-order Gauss-Markov process with an exact discretisation, the coloured-noise building block
// of the GPS position bias and the gyro bias instability. ROS-free; owns no clock and no engine.
#ifndef ROMEO_CORE_NOISE_GAUSS_MARKOV_H
#define ROMEO_CORE_NOISE_GAUSS_MARKOV_H

#include "romeo/core/common/random.h"

namespace romeo
{

/// How a GaussMarkov process is initialised.
enum class GaussMarkovStart
{
  kZero,         ///< b(0) = 0: the variance grows towards σ² over a few τ.
  kSteadyState,  ///< b(0) ~ N(0, σ²): stationary from the first sample.
};

/// First-order Gauss-Markov process b(t) with steady-state standard deviation σ and correlation
/// time τ: autocovariance σ²·e^{−|Δt|/τ}. Stepped with the exact discrete solution
///   b ← e^{−dt/τ}·b + σ·√(1 − e^{−2dt/τ})·n,  n ~ N(0, 1),
/// so the stationary σ and the autocorrelation are exact at every (and a varying) step dt.
/// Units of b and σ are the caller's (m for GPS, rad/s for the gyro); times in seconds.
class GaussMarkov
{
public:
  /// Process starting at b = 0. Throws ConfigError naming "sigma" (must be >= 0) or "tau_s" (> 0).
  GaussMarkov(double sigma, double tau_s);
  /// Process started as chosen; kSteadyState draws b(0) from rng (one normal draw).
  GaussMarkov(double sigma, double tau_s, GaussMarkovStart start, Rng& rng);

  /// Advances the process by dt >= 0 seconds and returns the new b. dt == 0 changes nothing and
  /// draws nothing; dt < 0 throws std::invalid_argument. One normal draw from rng otherwise.
  double step(double dt, Rng& rng);

  /// Sets b to a given value (e.g. 0 for a restart).
  void set(double value) { value_ = value; }
  /// Redraws b ~ N(0, σ²).
  void resetSteadyState(Rng& rng);

  /// Current value b.
  double value() const { return value_; }
  /// Steady-state standard deviation σ.
  double sigma() const { return sigma_; }
  /// Correlation time τ, s.
  double tau() const { return tau_; }

  /// Autocorrelation of the process at lag dt >= 0: e^{−dt/τ}.
  static double correlation(double dt, double tau_s);

private:
  double sigma_;
  double tau_;
  double value_ = 0.0;
  // The coefficients for the last dt, so a fixed-rate caller pays for exp() once.
  double cached_dt_ = -1.0;
  double phi_ = 1.0;
  double drive_ = 0.0;
};

}  // namespace romeo

#endif  // ROMEO_CORE_NOISE_GAUSS_MARKOV_H
