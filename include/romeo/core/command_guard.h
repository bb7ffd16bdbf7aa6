// Safety at the last link before the actuators: rejects non-finite commands, clamps references to the
// vehicle's limits, and runs the command watchdog. Times are seconds on whatever clock the caller
// uses (wall or simulated); the guard owns no clock. Used by the simulator and the hardware driver.
#ifndef ROMEO_CORE_COMMAND_GUARD_H
#define ROMEO_CORE_COMMAND_GUARD_H

#include "romeo/core/vehicle_config.h"
#include "romeo/core/vehicle_model.h"

namespace romeo
{

/// What happened to a submitted command.
enum class CommandVerdict
{
  Accepted,          ///< within limits, applied as is
  Clamped,           ///< applied after clamping (see speed_clamped / curvature_clamped)
  RejectedNonFinite  ///< NaN or Inf in a field: ignored, the previous reference and watchdog stand
};

/// The outcome of CommandGuard::submit().
struct CommandResult
{
  CommandVerdict verdict = CommandVerdict::Accepted;
  ClampedReference clamped;  ///< meaningful unless rejected
};

/// Validates commands and applies the watchdog: once no valid command has arrived for longer than
/// cmd_timeout, the speed reference becomes 0 and the curvature reference holds its last value. The
/// watchdog is ours, not the seed's: its HAM keeps the last reference until the next one, which
/// cmd_timeout 0 reproduces.
class CommandGuard
{
public:
  /// cmd_timeout (s) >= 0, 0 = no watchdog; limits come from the (validated) vehicle config.
  CommandGuard(const VehicleConfig& vehicle, double cmd_timeout);

  /// Offers a command received at time t (s).
  CommandResult submit(double t, double speed, double curvature);
  /// The reference to apply at time t (s): the last valid command, or the watchdog's stop.
  DriveReference reference(double t) const;
  /// True when no valid command was ever received or (cmd_timeout > 0) the last one is older than
  /// cmd_timeout at t.
  bool timedOut(double t) const;

private:
  VehicleConfig vehicle_;
  double cmd_timeout_;
  bool have_command_ = false;
  double last_time_ = 0.0;
  DriveReference last_;
};

}  // namespace romeo

#endif  // ROMEO_CORE_COMMAND_GUARD_H
