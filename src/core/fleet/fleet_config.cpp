#include "romeo/core/fleet/fleet_config.h"

#include <map>

#include "romeo/core/common/config_check.h"
#include "romeo/core/vehicle/ham_args.h"

namespace romeo
{

void validateFleet(const std::vector<FleetVehicle>& vehicles)
{
  if (vehicles.empty())
    throw ConfigError("vehicles", "must list at least one vehicle");
  std::map<int, std::size_t> seen;
  for (std::size_t i = 0; i < vehicles.size(); ++i)
  {
    const std::string name = "vehicles[" + std::to_string(i) + "]";
    const FleetVehicle& v = vehicles[i];
    if (v.id < 0 || v.id > kMaxRobotId)
      throw ConfigError(name + ".id", "must be within [0, " + std::to_string(kMaxRobotId) + "] (got " +
                                          std::to_string(v.id) + ")");
    const auto dup = seen.emplace(v.id, i);
    if (!dup.second)
      throw ConfigError(name + ".id", "duplicate robot id " + std::to_string(v.id) + " (also vehicles[" +
                                          std::to_string(dup.first->second) + "])");
    requireFinite(name + ".x", v.x);
    requireFinite(name + ".y", v.y);
    requireFinite(name + ".orientation", v.orientation_deg);
  }
}

}  // namespace romeo
