// What the nodelets of one manager share, in one place: the worlds loaded (and their obstacle columns for
// the collision checks), the vehicles and actors as bodies the casters and the collision checks hit, the
// actors' topic triggers on their way to a step, the lockstep gate of the simulated clock, and the delays of
// its participants' commands, and how its components are rebuilt by a reset. The ROS layer looks it up once per nodelet
// (ros/common/manager_context.h) and hands it by reference to what needs it; nothing below reaches for a
// process-wide instance. Core tests build as many as they like.
#ifndef ROMEO_CORE_COMMON_MANAGER_CONTEXT_H
#define ROMEO_CORE_COMMON_MANAGER_CONTEXT_H

#include "romeo/core/actors/trigger_requests.h"
#include "romeo/core/collision/obstacle_grid.h"
#include "romeo/core/control/reset_hooks.h"
#include "romeo/core/fleet/fleet_registry.h"
#include "romeo/core/participation/command_delays.h"
#include "romeo/core/time/step_barrier.h"
#include "romeo/core/world/world_cache.h"

namespace romeo
{

struct ManagerContext
{
  WorldCache worlds;
  ObstacleGridCache obstacles;  ///< the worlds' columns for the collision checks
  FleetRegistry fleet;
  TriggerRequests actor_triggers;  ///< the actors' topic triggers (romeo/Actors, and a split fleet's lockstep)
  StepBarrier barrier;
  CommandDelays command_delays;  ///< filled by the clock (participation), read by the vehicles' command inputs
  ResetHooks resets;             ///< how each resettable nodelet builds itself anew (the clock's reset runs them)
};

}  // namespace romeo

#endif  // ROMEO_CORE_COMMON_MANAGER_CONTEXT_H
