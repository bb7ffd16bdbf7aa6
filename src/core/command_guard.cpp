#include "romeo/core/command_guard.h"

#include <cmath>

namespace romeo
{

CommandGuard::CommandGuard(const VehicleConfig& vehicle, double cmd_timeout)
  : vehicle_(vehicle), cmd_timeout_(cmd_timeout)
{
}

CommandResult CommandGuard::submit(double t, double speed, double curvature)
{
  CommandResult result;
  if (!std::isfinite(speed) || !std::isfinite(curvature) || !std::isfinite(t))
  {
    // A NaN must never reach the model, and must not feed the watchdog either: a stream of garbage
    // is no evidence that the commander is alive.
    result.verdict = CommandVerdict::RejectedNonFinite;
    return result;
  }
  result.clamped = clampReference(vehicle_, DriveReference{ speed, curvature });
  result.verdict = (result.clamped.speed_clamped || result.clamped.curvature_clamped) ? CommandVerdict::Clamped :
                                                                                         CommandVerdict::Accepted;
  last_ = result.clamped.reference;
  last_time_ = t;
  have_command_ = true;
  return result;
}

bool CommandGuard::timedOut(double t) const
{
  return !have_command_ || (cmd_timeout_ > 0.0 && (t - last_time_) > cmd_timeout_);
}

DriveReference CommandGuard::reference(double t) const
{
  if (!have_command_)
    return DriveReference{};
  DriveReference ref = last_;
  if (timedOut(t))
    // Stop, and hold the steering where it was, so that the vehicle slows down on the path it was
    // on. This watchdog is ours: the seed's HAM has none and keeps the last reference (cmd_timeout 0).
    ref.speed = 0.0;
  return ref;
}

}  // namespace romeo
