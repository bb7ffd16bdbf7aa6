// `fleet_manager`: the nodelet manager of a fleet (launched by fleet.launch). Checks the fleet before
// anything starts (a bad entry: one FATAL line naming it, exit 1), and the actors file when there is one
// (~actors: the list at /actors/actors, checked the same way), then loads the actors (romeo/Actors) and
// every vehicle's nodelets into this process (one world, one lockstep barrier, one registry of bodies), the link frames
// (romeo/JointTf, or a robot_state_publisher process each when asked), the world markers, and with
// use_sim_time the clock, last, so time starts once all are in. For benchmarks (scripts/scale_benchmark) it
// also loads a romeo/SensorConsumer per vehicle (~consumers) and the fleet's romeo/ConsumerTally.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <string>
#include <vector>

#include <nodelet/loader.h>
#include <ros/ros.h>

#include "romeo/core/common/config_check.h"
#include "romeo/core/time/step_barrier.h"
#include "romeo/ros/actors/actor_params.h"
#include "romeo/ros/common/manager_context.h"
#include "romeo/ros/sim/fleet_spawner.h"
#include "romeo/ros/sim/nodelet_host.h"

namespace
{

using romeo::FleetEntry;
using romeo::FleetOptions;

double since(std::chrono::steady_clock::time_point t0)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

pid_t spawn(const std::vector<std::string>& argv)
{
  const pid_t pid = fork();
  if (pid == 0)
  {
    std::vector<char*> args;
    for (const std::string& a : argv)
      args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    execvp(args[0], args.data());
    _exit(127);
  }
  return pid;
}

void stopChildren(const std::vector<pid_t>& children)
{
  for (pid_t p : children)
    kill(p, SIGINT);
  for (pid_t p : children)
  {
    int status = 0;
    for (int i = 0; i < 300 && waitpid(p, &status, WNOHANG) == 0; ++i)
      usleep(10000);
    if (waitpid(p, &status, WNOHANG) == 0)
    {
      kill(p, SIGKILL);
      waitpid(p, &status, 0);
    }
  }
}

bool wanted(const FleetOptions& o, const FleetEntry& e)
{
  return o.ids.empty() || std::find(o.ids.begin(), o.ids.end(), e.vehicle.id) != o.ids.end();
}

bool enabled(const FleetOptions& o, const FleetEntry& e, const std::string& nodelet)
{
  if (nodelet == "laser")
    return o.laser;
  if (nodelet == "sonar")
    return o.sonar;
  if (nodelet == "gps_simulator")
    return o.gps;
  if (nodelet == "gyro_simulator")
    return o.gyro;
  if (nodelet == "ground_truth_tf")
    return o.truth_tf;
  if (nodelet == "command_player")
    return e.commands.valid();
  if (nodelet == "joint_tf")
    return !o.robot_state_publisher;  // in the manager, unless robot_state_publisher processes are wanted
  return true;
}

}  // namespace

int main(int argc, char** argv)
{
  ros::init(argc, argv, "fleet_manager");
  ros::NodeHandle pnh("~");
  FleetOptions options;
  std::vector<FleetEntry> fleet;
  XmlRpc::XmlRpcValue vehicles, defaults;
  std::string robot_description;
  try
  {
    options = romeo::readFleetOptions(pnh);
    if (!ros::param::get("/fleet/vehicles", vehicles))
      throw romeo::ConfigError("/fleet/vehicles", "is missing: load a fleet file (fleet.launch fleet:=...)");
    if (!ros::param::get("/fleet/defaults", defaults) || defaults.getType() != XmlRpc::XmlRpcValue::TypeStruct)
      throw romeo::ConfigError("/fleet/defaults", "is missing: fleet.launch loads it from config/");
    if (!ros::param::get("/fleet/robot_description", robot_description))
      throw romeo::ConfigError("/fleet/robot_description", "is missing");
    fleet = romeo::parseFleet(vehicles, defaults);
  }
  catch (const std::exception& e)
  {
    ROS_FATAL("fleet_manager: bad fleet, nothing started: %s", e.what());
    return 1;
  }
  // The actors, checked as the fleet is (romeo/Actors reads them again from its own namespace, /actors).
  bool actors = false;
  pnh.param("actors", actors, actors);
  try
  {
    XmlRpc::XmlRpcValue list;
    if (actors && !ros::param::get("/actors/actors", list))
      throw romeo::ConfigError("/actors/actors", "is missing: load an actors file (fleet.launch actors:=...)");
    if (actors)
      romeo::parseActors(list);
  }
  catch (const std::exception& e)
  {
    ROS_FATAL("fleet_manager: bad actors file, nothing started: %s", e.what());
    return 1;
  }

  nodelet::Loader loader(pnh);  // this process is the manager: ~load_nodelet etc. for anyone else
  // The fleet itself runs on a worker pool of its own (nodelet_host.h), which the lockstep clock helps
  // with while it waits for the fleet.
  int threads = 2;
  pnh.param("num_worker_threads", threads, threads);
  romeo::NodeletHost host(static_cast<std::size_t>(std::max(1, threads)));
  // The manager hosted here: its nodelets look the same context up (ros/common/manager_context.h).
  romeo::StepBarrier& barrier = romeo::managerContext().barrier;
  barrier.setHelper([&host] { return host.pool().helpOnce(); });
  // With simulated time this manager's clock (loaded last) drives the vehicles from its first tick. Said
  // before any vehicle exists: in a fleet split over managers /clock comes from another process, and a
  // vehicle that saw it before this manager's clock was in would step on its own timer.
  bool sim_time = false;
  ros::param::get("/use_sim_time", sim_time);
  if (sim_time)
    barrier.claim();
  const nodelet::M_string remap;
  const nodelet::V_string no_argv;
  std::vector<pid_t> children;
  std::size_t loaded = 0, failed = 0, started = 0;
  // Where start-up goes (wall seconds per kind of nodelet, and writing the parameters): a debug line.
  std::map<std::string, double> startup;
  const auto t_start = std::chrono::steady_clock::now();
  // The managers of a split fleet: the first publishes the actors' states and markers (each manager holds
  // the same actors, placed the same); on wall time they also agree on the actors' start and triggers.
  std::vector<std::string> managers;
  pnh.getParam(sim_time ? "sim_clock/managers" : "fleet_share/managers", managers);
  if (actors)
  {
    // The same for every manager of the fleet, so it does not matter which writes it last.
    if (!managers.empty())
      ros::param::set("/actors/managers", managers);
    else
      ros::param::del("/actors/managers");
    // Before the vehicles: on wall time they cast from their first step.
    if (host.load("/actors", "romeo/Actors", remap, no_argv))
      ++loaded;
    else
      ++failed;
  }
  for (const FleetEntry& e : fleet)
  {
    if (!wanted(options, e))
      continue;
    auto t0 = std::chrono::steady_clock::now();
    try
    {
      romeo::writeVehicleParams(e, options, defaults, robot_description);
    }
    catch (const std::exception& ex)
    {
      ROS_FATAL("fleet_manager: vehicle %d not started: %s", e.vehicle.id, ex.what());
      return 1;
    }
    startup["parameters"] += since(t0);
    const std::string ns = "/romeo" + std::to_string(e.vehicle.id);
    for (const auto& n : romeo::vehicleNodelets())
    {
      if (!enabled(options, e, n.first))
        continue;
      t0 = std::chrono::steady_clock::now();
      const bool ok = host.load(ns + "/" + n.first, n.second, remap, no_argv);
      startup[n.first] += since(t0);
      if (ok)
        ++loaded;
      else
        ++failed;
    }
    ++started;
    if (options.consumers)
    {
      // Every vehicle's count goes to the one tally of the manager.
      const nodelet::M_string to_tally = { { ns + "/vehicle_counts", "/benchmark/vehicle_counts" } };
      if (host.load(ns + "/consumer", "romeo/SensorConsumer", to_tally, no_argv))
        ++loaded;
      else
        ++failed;
    }
    if (options.robot_state_publisher)
      children.push_back(spawn({ "rosrun", "robot_state_publisher", "robot_state_publisher", "__ns:=" + ns,
                                 "__name:=robot_state_publisher", "_tf_prefix:=" + ns.substr(1),
                                 "_publish_frequency:=100.0" }));
  }
  if (options.consumers || options.tally)
  {
    ros::param::set("/benchmark/tally/vehicles", options.consumers ? static_cast<int>(started) : 0);
    loaded += host.load("/benchmark/tally", "romeo/ConsumerTally", remap, no_argv) ? 1 : 0;
  }
  if (options.world_markers)
  {
    ros::param::set("/world_markers/world", options.world);
    loaded += host.load("/world_markers", "romeo/WorldMarkers", remap, no_argv) ? 1 : 0;
  }
  if (sim_time)
    loaded += host.load(ros::this_node::getName() + "/sim_clock", "romeo/SimClock", remap, no_argv) ? 1 : 0;
  // On wall time a split fleet has no lockstep: its managers share their vehicles' states instead.
  if (!sim_time && !managers.empty())
    loaded += host.load(ros::this_node::getName() + "/fleet_share", "romeo/FleetShare", remap, no_argv) ? 1 : 0;
  std::string split;
  for (const auto& kv : startup)
    split += " " + kv.first + " " + std::to_string(kv.second);
  ROS_DEBUG("fleet_manager: start-up seconds:%s", split.c_str());
  ROS_INFO("fleet_manager: %zu nodelets loaded, %zu failed, %zu robot_state_publishers, in %.1f s", loaded, failed,
           children.size(), since(t_start));

  ros::spin();
  barrier.setHelper(nullptr);  // before the pool goes
  stopChildren(children);
  return 0;
}
