// A scripted command sequence: piecewise-constant (speed, curvature) references over simulated time,
// emitted at a steady rate a little ahead of when they take effect (commands stamped in the future are
// applied by the MotionSimulator at their stamp), so a scenario replays at exactly the same steps.
#ifndef ROMEO_CORE_VEHICLE_COMMAND_SCRIPT_H
#define ROMEO_CORE_VEHICLE_COMMAND_SCRIPT_H

#include <cstdint>
#include <vector>

namespace romeo
{

/// From time t (s) on, command speed (m/s) and curvature (1/m).
struct ScriptedCommand
{
  double t = 0.0;
  double speed = 0.0;
  double curvature = 0.0;
};

/// The script and how it is emitted.
struct CommandScriptConfig
{
  std::vector<ScriptedCommand> commands;  ///< non-decreasing t; the last entry ends the script
  double rate_hz = 10.0;                  ///< emissions per second (keep 1/rate below the cmd_timeout)
  double lead = 0.5;                      ///< s: each command is emitted this long before its stamp

  void validate() const;
};

/// Decides what to emit as simulated time advances.
class CommandScript
{
public:
  /// config must have passed validate().
  explicit CommandScript(const CommandScriptConfig& config);

  /// The command in force at time t (s); speed 0 and curvature 0 before the first entry.
  ScriptedCommand at(double t) const;
  /// Commands (stamped with their emission time) due once simulated time has reached now (s): one per
  /// emission time k / rate_hz in [first entry, last entry] that is <= now + lead and not yet emitted.
  std::vector<ScriptedCommand> due(double now);
  /// True once the last entry has been emitted.
  bool finished() const { return finished_; }

private:
  CommandScriptConfig config_;
  std::int64_t next_k_;
  std::int64_t last_k_;
  bool finished_ = false;
};

}  // namespace romeo

#endif  // ROMEO_CORE_VEHICLE_COMMAND_SCRIPT_H
