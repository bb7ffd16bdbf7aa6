// The DCX controller's command side as its emulator runs it (docs/protocols.md, "DCX line protocol"):
// applies each valid set-point at once (curvature, or steering angle converted to curvature, clamped to
// the vehicle's limits), runs the controller's own watchdog, and fills the seq and status bits of the
// feedback it sends. ROS-free; times in seconds on the caller's clock.
#ifndef ROMEO_CORE_DCX_CONTROLLER_H
#define ROMEO_CORE_DCX_CONTROLLER_H

#include <cstdint>
#include <optional>

#include "romeo/core/command_guard.h"
#include "romeo/core/dcx_protocol.h"
#include "romeo/core/dcx_sensor.h"

namespace romeo
{

class DcxController
{
public:
  /// vehicle validated; cmd_timeout (s): the WATCHDOG bit after that long without a set-point (0: never,
  /// once one has arrived).
  DcxController(const VehicleConfig& vehicle, double cmd_timeout);

  /// A set-point received at time t: the reference the motors now follow (clamped), or nothing when
  /// a value is not finite (then it counts as a rejected line).
  std::optional<DriveReference> apply(const dcx::Setpoint& setpoint, double t);
  /// A line that was not a valid set-point (bad checksum or field) arrived.
  void rejected() { rejected_ = true; }

  /// The feedback for a measurement taken at time t, controller_time (s) on the controller's clock:
  /// seq of the last set-point applied, status WATCHDOG / LIMITED / REJECTED as they stand.
  dcx::Feedback feedback(const DcxMeasurement& m, double t, double controller_time) const;
  std::uint16_t status(double t) const;

private:
  VehicleConfig vehicle_;
  CommandGuard guard_;
  std::uint32_t seq_ = 0;
  bool limited_ = false;
  bool rejected_ = false;
};

}  // namespace romeo

#endif  // ROMEO_CORE_DCX_CONTROLLER_H
