// Exact discrete solutions of the original HAM's first-order actuator lags, x' = (x_d - x) / T, over a step dt
// with a constant reference x_d:  x(t) = x_d + (x0 - x_d) e^{-t/T}.
#ifndef ROMEO_CORE_VEHICLE_FIRST_ORDER_LAG_H
#define ROMEO_CORE_VEHICLE_FIRST_ORDER_LAG_H

#include <cmath>

namespace romeo
{

/// State after dt (s) of a first-order lag with time constant tau (s) from x0 toward x_d.
inline double lagStep(double x0, double x_d, double tau, double dt)
{
  return x_d + (x0 - x_d) * std::exp(-dt / tau);
}

/// The integral of e^{-t/tau} over [0, dt]: tau (1 - e^{-dt/tau}), computed without cancellation.
inline double decayIntegral(double tau, double dt)
{
  return -tau * std::expm1(-dt / tau);
}

}  // namespace romeo

#endif  // ROMEO_CORE_VEHICLE_FIRST_ORDER_LAG_H
