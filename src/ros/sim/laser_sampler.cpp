#include "romeo/ros/sim/laser_sampler.h"

#include <stdexcept>

#include <ros/console.h>

#include "romeo/core/fleet/scene_at.h"
#include "romeo/ros/common/params.h"
#include "romeo/ros/common/sensor_seed.h"
#include "romeo/ros/sim/sample_schedule.h"
#include "romeo/ros/sim/truth_state.h"
#include "romeo/ros/sim/world_params.h"

namespace romeo
{

LaserSimConfig readLaserSimConfig(const ros::NodeHandle& pnh)
{
  LaserSimConfig c;
  LaserConfig& l = c.laser;
  readParam(pnh, "angle_min", l.angle_min);
  readParam(pnh, "angle_max", l.angle_max);
  readParam(pnh, "beams", l.beams);
  readParam(pnh, "range_min", l.range_min);
  readParam(pnh, "range_max", l.range_max);
  readParam(pnh, "rate", l.rate_hz);
  readParam(pnh, "range_noise", l.range_noise);
  readParam(pnh, "link", c.link);
  readParam(pnh, "robot_id", c.robot_id);
  c.seed = readSensorSeed(pnh, kLaserSeedStream);
  l.validate();
  c.world = readWorldConfig(pnh);
  return c;
}

LaserSampler::LaserSampler(const LaserConfig& laser, std::uint64_t seed, std::shared_ptr<const World> world,
                           const FleetRegistry& fleet, const Eigen::Isometry3d& mount, int robot_id, const std::string& log_name)
  : robot_id_(robot_id)
  , seed_(seed)
  , log_name_(log_name)
  , world_(std::move(world))
  , fleet_(fleet)
  , mount_(mount)
  , scanner_(laser, seed)
  , clock_(laser.rate_hz)
{
}

bool LaserSampler::due(const TruthState& truth)
{
  // The scan is taken at the step that reaches its epoch.
  return advanceSchedule(clock_, scanner_.config().rate_hz, truth.stamp, due_, log_name_, "scan");
}

void LaserSampler::scan(const TruthState& truth, std::vector<float>& ranges)
{
  const Eigen::Isometry3d pose = truth.world_from_base * mount_;
  // The other vehicles of this manager, where they are at the time of the scan; never this one.
  const CastScene scene = sceneAt(*world_, fleet_, truth.stamp, robot_id_, pose.translation(),
                                  scanner_.config().range_max);
  scanner_.scan(scene, pose, clock_.lastEpoch(), ranges, robot_id_);
}

void LaserSampler::setLaser(const LaserConfig& laser)
{
  laser.validate();
  // The schedule stays: only the beams change (the rate is not part of a SICK variant).
  scanner_ = LaserScanner(laser, seed_);
}

}  // namespace romeo
