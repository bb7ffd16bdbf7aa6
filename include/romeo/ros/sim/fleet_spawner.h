// Starts a whole fleet inside one nodelet manager: reads the fleet (`/fleet/vehicles`), checks it before
// anything starts, writes each vehicle's parameters (the shared defaults under `/fleet/defaults/<nodelet>`,
// the vehicle's overrides, its pose, id and seed), and loads every vehicle's nodelets into this process,
// so all of them share one world, one StepBarrier and one FleetRegistry.
#ifndef ROMEO_ROS_SIM_FLEET_SPAWNER_H
#define ROMEO_ROS_SIM_FLEET_SPAWNER_H

#include <map>
#include <string>
#include <vector>

#include <ros/ros.h>
#include <xmlrpcpp/XmlRpcValue.h>

#include "romeo/core/fleet/fleet_config.h"

namespace romeo
{

/// One vehicle as the fleet file gives it.
struct FleetEntry
{
  FleetVehicle vehicle;
  std::map<std::string, XmlRpc::XmlRpcValue> overrides;  ///< nodelet name -> {parameter: value}
  XmlRpc::XmlRpcValue commands;                          ///< optional [[t, speed, curvature], ...]
};

/// Fleet-wide switches (private parameters of the fleet manager).
struct FleetOptions
{
  std::string world;             ///< OctoMap file shared by every caster
  int seed = 0;
  bool use_gyro = true, laser = true, sonar = true, gps = true, gyro = true, truth_tf = true;
  bool world_markers = true;
  bool robot_state_publisher = true;
  bool consumers = false;        ///< benchmark: a romeo/SensorConsumer per vehicle and the tally
  bool tally = false;            ///< benchmark: romeo/ConsumerTally alone (nothing consumed)
  double diagnostic_period = 1.0;  ///< s between reports on /diagnostics, set per vehicle; 0: none
  std::vector<int> ids;          ///< only these vehicles (empty: all), to split a fleet over managers
};

/// The nodelets of one vehicle: ROS name under the robot namespace -> plugin type.
const std::vector<std::pair<std::string, std::string>>& vehicleNodelets();

/// Parses and checks the fleet list (XmlRpc array of structs) and the overrides against the defaults
/// (`/fleet/defaults/<nodelet>`). Throws ConfigError naming the entry, e.g. "vehicles[1].id" or
/// "vehicles[0].overrides.laser.range_nois".
std::vector<FleetEntry> parseFleet(XmlRpc::XmlRpcValue vehicles, XmlRpc::XmlRpcValue defaults);

/// Reads the fleet manager's options; throws ConfigError naming the parameter.
FleetOptions readFleetOptions(const ros::NodeHandle& private_nh);

/// Sets every parameter of one vehicle (robot_description, frame_prefix, each nodelet's private
/// parameters) on the parameter server.
void writeVehicleParams(const FleetEntry& entry, const FleetOptions& options, XmlRpc::XmlRpcValue defaults,
                        const std::string& robot_description);

}  // namespace romeo

#endif  // ROMEO_ROS_SIM_FLEET_SPAWNER_H
