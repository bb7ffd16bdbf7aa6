// A fleet: the vehicles one manager runs, each with its robot id and start pose (the original HAM's convention).
#ifndef ROMEO_CORE_FLEET_FLEET_CONFIG_H
#define ROMEO_CORE_FLEET_FLEET_CONFIG_H

#include <string>
#include <vector>

namespace romeo
{

/// One vehicle of a fleet file.
struct FleetVehicle
{
  int id = 0;                    ///< robot id: namespace romeo<id>
  double x = 0.0;                ///< m, world frame
  double y = 0.0;                ///< m
  double orientation_deg = 0.0;  ///< degrees from +Y, CCW (seed); REP-103 yaw = this + 90
};

/// Throws ConfigError naming the entry (e.g. "vehicles[2].id") for an id outside 0..9999, a duplicate id,
/// or a non-finite pose; also when the list is empty.
void validateFleet(const std::vector<FleetVehicle>& vehicles);

}  // namespace romeo

#endif  // ROMEO_CORE_FLEET_FLEET_CONFIG_H
