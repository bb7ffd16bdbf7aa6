#include "romeo/ros/sim/fleet_spawner.h"

#include <set>

#include "romeo/core/common/config_check.h"
#include "romeo/ros/common/params.h"

namespace romeo
{
namespace
{
using XmlRpc::XmlRpcValue;


bool isStruct(const XmlRpcValue& v)
{
  return v.getType() == XmlRpcValue::TypeStruct;
}

std::string ns(int id)
{
  return "/romeo" + std::to_string(id);
}
}  // namespace

const std::vector<std::pair<std::string, std::string>>& vehicleNodelets()
{
  static const std::vector<std::pair<std::string, std::string>> nodelets = {
    { "motion", "romeo/MotionSimulator" },     { "odometry", "romeo/Odometry" },
    { "laser", "romeo/LaserSimulator" },       { "sonar", "romeo/SonarSimulator" },
    { "gps_simulator", "romeo/GpsSimulator" }, { "gyro_simulator", "romeo/GyroSimulator" },
    { "ground_truth_tf", "romeo/GroundTruthTf" }, { "command_player", "romeo/CommandPlayer" },
    { "joint_tf", "romeo/JointTf" },
  };
  return nodelets;
}

std::vector<FleetEntry> parseFleet(XmlRpcValue vehicles, XmlRpcValue defaults)
{
  if (vehicles.getType() != XmlRpcValue::TypeArray)
    throw ConfigError("vehicles", "must be a list of {id, x, y, orientation} entries");
  std::vector<FleetEntry> out;
  std::vector<FleetVehicle> plain;
  const std::set<std::string> keys = { "id", "x", "y", "orientation", "overrides", "commands" };
  for (int i = 0; i < vehicles.size(); ++i)
  {
    const std::string name = "vehicles[" + std::to_string(i) + "]";
    XmlRpcValue& v = vehicles[i];
    if (!isStruct(v))
      throw ConfigError(name, "must be a map like {id: 1, x: 0, y: 0, orientation: 0}");
    for (auto& kv : v)
      if (!keys.count(kv.first))
        throw ConfigError(name + "." + kv.first, "unknown key (id, x, y, orientation, overrides, commands)");
    if (!v.hasMember("id") || v["id"].getType() != XmlRpcValue::TypeInt)
      throw ConfigError(name + ".id", "is required and must be an integer");
    FleetEntry e;
    e.vehicle.id = static_cast<int>(v["id"]);
    e.vehicle.x = v.hasMember("x") ? xmlRpcNumber(v["x"], name + ".x") : 0.0;
    e.vehicle.y = v.hasMember("y") ? xmlRpcNumber(v["y"], name + ".y") : 0.0;
    e.vehicle.orientation_deg = v.hasMember("orientation") ? xmlRpcNumber(v["orientation"], name + ".orientation") : 0.0;
    if (v.hasMember("commands"))
    {
      e.commands = v["commands"];
      if (e.commands.getType() != XmlRpcValue::TypeArray)
        throw ConfigError(name + ".commands", "must be a list of [t, speed, curvature]");
    }
    if (v.hasMember("overrides"))
    {
      XmlRpcValue& o = v["overrides"];
      if (!isStruct(o))
        throw ConfigError(name + ".overrides", "must map nodelet names to {parameter: value}");
      for (auto& group : o)
      {
        const std::string g = name + ".overrides." + group.first;
        if (!defaults.hasMember(group.first) || !isStruct(group.second))
          throw ConfigError(g, "unknown nodelet, or not a {parameter: value} map");
        for (auto& p : group.second)
          if (!defaults[group.first].hasMember(p.first))
            throw ConfigError(g + "." + p.first, "unknown parameter (not in the defaults of " + group.first + ")");
        e.overrides[group.first] = group.second;
      }
    }
    plain.push_back(e.vehicle);
    out.push_back(e);
  }
  validateFleet(plain);
  return out;
}

FleetOptions readFleetOptions(const ros::NodeHandle& pnh)
{
  FleetOptions o;
  readParam(pnh, "world", o.world);
  readParam(pnh, "seed", o.seed);
  readParam(pnh, "use_gyro", o.use_gyro);
  readParam(pnh, "laser", o.laser);
  readParam(pnh, "sonar", o.sonar);
  readParam(pnh, "gps", o.gps);
  readParam(pnh, "gyro", o.gyro);
  readParam(pnh, "truth_tf", o.truth_tf);
  readParam(pnh, "world_markers", o.world_markers);
  readParam(pnh, "robot_state_publisher", o.robot_state_publisher);
  readParam(pnh, "consumers", o.consumers);
  readParam(pnh, "tally", o.tally);
  readParam(pnh, "diagnostic_period", o.diagnostic_period);
  if (o.diagnostic_period != 0.0)
    requireInRange("diagnostic_period", o.diagnostic_period, 0.1, 60.0);
  XmlRpcValue ids;
  if (pnh.getParam("ids", ids))
  {
    if (ids.getType() != XmlRpcValue::TypeArray)
      throw ConfigError("ids", "must be a list of robot ids");
    for (int i = 0; i < ids.size(); ++i)
    {
      if (ids[i].getType() != XmlRpcValue::TypeInt)
        throw ConfigError("ids[" + std::to_string(i) + "]", "must be an integer");
      o.ids.push_back(static_cast<int>(ids[i]));
    }
  }
  requireNonEmpty("world", o.world);
  if (o.seed < 0)
    throw ConfigError("seed", "must be >= 0");
  return o;
}

void writeVehicleParams(const FleetEntry& e, const FleetOptions& o, XmlRpcValue defaults,
                        const std::string& robot_description)
{
  // The vehicle's parameters in one request: each nodelet's namespace replaced whole (nothing left of an
  // earlier run's overrides), the rest of /romeo<id> kept (a guidance node's, set beside the fleet).
  const std::string base = ns(e.vehicle.id);
  XmlRpcValue tree;
  tree["robot_description"] = robot_description;
  tree["frame_prefix"] = base.substr(1);
  tree["diagnostic_period"] = o.diagnostic_period;
  for (const auto& n : vehicleNodelets())
  {
    XmlRpcValue p = defaults.hasMember(n.first) ? defaults[n.first] : XmlRpcValue();
    if (p.getType() != XmlRpcValue::TypeStruct)
      p = XmlRpcValue();
    auto over = e.overrides.find(n.first);
    if (over != e.overrides.end())
      for (auto& kv : XmlRpcValue(over->second))
        p[kv.first] = kv.second;
    p["seed"] = o.seed;
    p["robot_id"] = e.vehicle.id;
    if (n.first == "motion")
    {
      p["x"] = e.vehicle.x;
      p["y"] = e.vehicle.y;
      p["orientation_deg"] = e.vehicle.orientation_deg;
    }
    if (n.first == "odometry")
      p["use_gyro"] = o.use_gyro;
    if (n.first == "laser" || n.first == "sonar" || n.first == "motion")
      p["world"] = o.world;
    if (n.first == "command_player" && e.commands.valid())
      p["commands"] = e.commands;
    tree[n.first] = p;
  }
  // The odometry states its covariance from the error model the DCX and the gyro are simulated with
  // (vehicle.launch loads the same files into ~dcx and ~gyro): taken after this vehicle's overrides.
  const std::pair<const char*, const char*> sources[] = { { "dcx", "motion" }, { "gyro", "gyro_simulator" } };
  for (const auto& s : sources)
    if (!tree["odometry"].hasMember(s.first))
      tree["odometry"][s.first] = tree[s.second];
  setParams(base, tree);
}

}  // namespace romeo
