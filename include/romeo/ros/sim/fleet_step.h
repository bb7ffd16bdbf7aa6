// A manager's vehicles as a romeo/FleetStep message and back, exactly (every double as it is), so that a
// fleet split over managers places the others' bodies as one manager would.
#ifndef ROMEO_ROS_SIM_FLEET_STEP_H
#define ROMEO_ROS_SIM_FLEET_STEP_H

#include <string>
#include <vector>

#include "romeo/FleetStep.h"
#include "romeo/core/fleet/fleet_registry.h"

namespace romeo
{

FleetStep toFleetStep(const std::string& manager, double t, const std::vector<OwnedState>& states);
/// Throws std::invalid_argument naming the manager if the arrays do not match the ids.
std::vector<OwnedState> fromFleetStep(const FleetStep& step);

}  // namespace romeo

#endif  // ROMEO_ROS_SIM_FLEET_STEP_H
