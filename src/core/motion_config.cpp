#include "romeo/core/motion_config.h"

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
  requirePositive("cmd_timeout", cmd_timeout);
  requireFinite("x", initial_pose.x);
  requireFinite("y", initial_pose.y);
  requireFinite("orientation_deg", initial_pose.theta);
}

}  // namespace romeo
