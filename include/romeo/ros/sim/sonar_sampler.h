// The sonar ring driven by the simulation's heartbeat, shared by the sonar simulator (which publishes
// the readings) and the sonar emulator (which writes them as lines onto a serial port): the firing
// schedule from the ground_truth stamps, and the core SonarRing cone-cast from the true pose against
// the manager's shared world.
#ifndef ROMEO_ROS_SIM_SONAR_SAMPLER_H
#define ROMEO_ROS_SIM_SONAR_SAMPLER_H

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <ros/node_handle.h>

#include "romeo/core/time/sample_clock.h"
#include "romeo/core/sensors/sonar_ring.h"
#include "romeo/core/fleet/fleet_registry.h"
#include "romeo/core/world/world.h"
#include "romeo/ros/sim/truth_state.h"

namespace romeo
{

/// Everything the sonar simulator reads from its parameters.
struct SonarSimConfig
{
  SonarConfig sonar;
  WorldConfig world;
  int count = 8;  ///< sonars; sonar i sits at URDF link sonar_<i>_link
  std::uint64_t seed = 0;
  int robot_id = 0;  ///< this vehicle: its own body is not seen, the other vehicles' are
};

/// Reads and validates the sonar parameters (private node handle).
SonarSimConfig readSonarSimConfig(const ros::NodeHandle& private_nh);

/// Firing schedule and ring caster (see the file comment).
class SonarSampler
{
public:
  /// mounts: base_link -> sonar_<i>_link for every sonar.
  /// fleet: the manager's vehicles, seen by the casts (it outlives the sampler).
  SonarSampler(const SonarConfig& sonar, std::uint64_t seed, std::shared_ptr<const World> world,
               const FleetRegistry& fleet, std::vector<Eigen::Isometry3d> mounts, int robot_id, const std::string& log_name);

  /// Advances the schedule to the truth's stamp: true when the ring fires at it. Time going
  /// backwards restarts the schedule (no firing then).
  bool due(const TruthState& truth);
  /// Fires every sonar from the truth's pose at the newest due epoch: ranges[i] for sonar i (m, REP-117
  /// values). Its noise depends on (seed, epoch, sonar, ray) only: firings skipped change nothing.
  void fire(const TruthState& truth, std::vector<float>& ranges);
  std::size_t size() const { return ring_.size(); }

private:
  int robot_id_;
  std::string log_name_;
  std::shared_ptr<const World> world_;
  const FleetRegistry& fleet_;
  SonarRing ring_;
  SampleClock clock_;
  std::vector<double> due_;
};

}  // namespace romeo

#endif  // ROMEO_ROS_SIM_SONAR_SAMPLER_H
