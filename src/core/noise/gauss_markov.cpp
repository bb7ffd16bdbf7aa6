#include "romeo/core/noise/gauss_markov.h"

#include "romeo/core/common/config_check.h"

#include <cmath>
#include <stdexcept>

namespace romeo
{

GaussMarkov::GaussMarkov(double sigma, double tau_s) : sigma_(sigma), tau_(tau_s)
{
  requireNonNegative("sigma", sigma);
  requirePositive("tau_s", tau_s);
}

GaussMarkov::GaussMarkov(double sigma, double tau_s, GaussMarkovStart start, Rng& rng)
  : GaussMarkov(sigma, tau_s)
{
  if (start == GaussMarkovStart::kSteadyState)
    resetSteadyState(rng);
}

void GaussMarkov::resetSteadyState(Rng& rng)
{
  value_ = sigma_ * standardNormal(rng);
}

double GaussMarkov::step(double dt, Rng& rng)
{
  if (!(dt >= 0.0) || !std::isfinite(dt))
    throw std::invalid_argument("GaussMarkov::step: dt must be finite and >= 0");
  // dt == 0 is the identity of the exact solution; not drawing keeps repeated stamps harmless.
  if (dt == 0.0)
    return value_;
  if (dt != cached_dt_)
  {
    // b ← e^{−dt/τ}·b + σ·√(1 − e^{−2dt/τ})·n. The drive term is written with expm1 because
    // 1 − e^{−2dt/τ} loses digits when dt ≪ τ (e.g. a 100 s gyro bias sampled at 100 Hz).
    phi_ = std::exp(-dt / tau_);
    drive_ = sigma_ * std::sqrt(-std::expm1(-2.0 * dt / tau_));
    cached_dt_ = dt;
  }
  value_ = phi_ * value_ + drive_ * standardNormal(rng);
  return value_;
}

double GaussMarkov::correlation(double dt, double tau_s)
{
  return std::exp(-std::fabs(dt) / tau_s);
}

}  // namespace romeo
