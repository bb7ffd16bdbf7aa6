#include "romeo/core/motion_config.h"

#include <cmath>

#include "romeo/core/config_check.h"

namespace romeo
{

void MotionConfig::validate() const
{
  vehicle.validate();
  dcx.validate();
  // Above a second the lags (T_gamma = 0.4 s) are no longer sampled and the "control thread" is no
  // longer one; below a millisecond nothing could keep up in real time.
  requireInRange("control_period", control_period, 1e-3, 1.0);
  requireInRange("step_period", step_period, 1e-4, control_period);
  const double ratio = control_period / step_period;
  if (std::fabs(ratio - std::round(ratio)) > 1e-6 * ratio)
    throw ConfigError("step_period", "must divide control_period into a whole number of steps");
  requireNonNegative("cmd_timeout", cmd_timeout);  // 0: no watchdog, the seed's behaviour
  requireFinite("x", initial_pose.x);
  requireFinite("y", initial_pose.y);
  requireFinite("orientation_deg", initial_pose.theta);
}

int MotionConfig::stepsPerControl() const
{
  return static_cast<int>(std::lround(control_period / step_period));
}

}  // namespace romeo
