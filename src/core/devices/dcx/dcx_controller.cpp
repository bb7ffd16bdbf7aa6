#include "romeo/core/devices/dcx/dcx_controller.h"

#include <cmath>

namespace romeo
{

DcxController::DcxController(const VehicleConfig& vehicle, double cmd_timeout)
  : vehicle_(vehicle), guard_(vehicle, cmd_timeout)
{
}

std::optional<DriveReference> DcxController::apply(const dcx::Setpoint& sp, double t)
{
  const double curvature =
      sp.kind == dcx::SteeringKind::Angle ? std::tan(sp.steering) / vehicle_.wheelbase : sp.steering;
  const CommandResult r = guard_.submit(t, sp.speed, curvature);
  if (r.verdict == CommandVerdict::RejectedNonFinite)
  {
    rejected_ = true;
    return std::nullopt;
  }
  seq_ = sp.seq;
  limited_ = r.verdict == CommandVerdict::Clamped;
  rejected_ = false;
  return r.clamped.reference;
}

std::uint16_t DcxController::status(double t) const
{
  std::uint16_t s = 0;
  if (guard_.timedOut(t))
    s |= dcx::kStatusWatchdog;
  if (limited_)
    s |= dcx::kStatusLimited;
  if (rejected_)
    s |= dcx::kStatusRejected;
  return s;
}

dcx::Feedback DcxController::feedback(const DcxMeasurement& m, double t, double controller_time) const
{
  dcx::Feedback f;
  f.seq = seq_;
  f.time = controller_time;
  f.speed = m.speed;
  f.steering_angle = m.steering_angle;
  f.curvature = m.curvature;
  f.traction_count = m.traction_ticks;
  f.steering_count = m.steering_ticks;
  f.status = status(t);
  return f;
}

}  // namespace romeo
