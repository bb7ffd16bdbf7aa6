#include "romeo/core/control/teleport.h"

#include <cmath>

namespace romeo
{

std::string teleportProblem(const TeleportRequest& r)
{
  if (!std::isfinite(r.x))
    return "x must be finite";
  if (!std::isfinite(r.y))
    return "y must be finite";
  if (!std::isfinite(r.yaw))
    return "yaw must be finite";
  return "";
}

VehicleState teleported(const VehicleState& state, const TeleportRequest& r)
{
  VehicleState s = state;
  s.pose.x = r.x;
  s.pose.y = r.y;
  s.pose.theta = hamThetaFromRep103(r.yaw);
  s.speed = 0.0;
  s.curvature = 0.0;
  s.yaw_rate = 0.0;
  return s;
}

void PendingTeleport::ask(const TeleportRequest& request)
{
  std::lock_guard<std::mutex> lock(mutex_);
  pending_ = request;
}

std::optional<TeleportRequest> PendingTeleport::take()
{
  std::lock_guard<std::mutex> lock(mutex_);
  std::optional<TeleportRequest> r;
  r.swap(pending_);
  return r;
}

}  // namespace romeo
