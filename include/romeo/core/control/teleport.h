// set_pose (docs/topics.md#run-time-control): a vehicle moved, at rest, to a pose. ROS-free. The wheels do
// not turn on the way, so the odometry (dead reckoning from the DCX and the gyro) carries on from where it
// was, and only the truth (ground_truth, map -> odom) jumps, as for a vehicle lifted and put down elsewhere.
#ifndef ROMEO_CORE_CONTROL_TELEPORT_H
#define ROMEO_CORE_CONTROL_TELEPORT_H

#include <mutex>
#include <optional>
#include <string>

#include "romeo/core/vehicle/kinematics.h"
#include "romeo/core/vehicle/vehicle_model.h"

namespace romeo
{

/// A pose asked for in ROS terms: map (ENU), m; yaw REP-103, rad.
struct TeleportRequest
{
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;
};

/// "" when the request can be applied, else why not (names the field).
std::string teleportProblem(const TeleportRequest& request);

/// state at the requested pose, at rest (speed, curvature and yaw rate 0); distance and turned unchanged
/// (they are what the wheels did).
VehicleState teleported(const VehicleState& state, const TeleportRequest& request);

/// A request waiting for the vehicle's next step; thread-safe (the service asks, the step takes).
class PendingTeleport
{
public:
  void ask(const TeleportRequest& request);
  /// The request asked last, once; none if there is none.
  std::optional<TeleportRequest> take();

private:
  std::mutex mutex_;
  std::optional<TeleportRequest> pending_;
};

}  // namespace romeo

#endif  // ROMEO_CORE_CONTROL_TELEPORT_H
