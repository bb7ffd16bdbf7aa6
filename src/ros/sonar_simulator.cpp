#include "romeo/ros/sonar_simulator.h"

#include <sensor_msgs/Range.h>

#include "romeo/core/cast_scene.h"
#include "romeo/core/fleet_registry.h"
#include "romeo/core/config_check.h"
#include "romeo/ros/sensor_seed.h"
#include "romeo/ros/truth_state.h"
#include "romeo/ros/world_params.h"

namespace romeo
{

namespace
{
std::vector<ros::Publisher> advertiseRing(ros::NodeHandle& nh, int count)
{
  std::vector<ros::Publisher> pubs;
  for (int i = 0; i < count; ++i)
    pubs.push_back(nh.advertise<sensor_msgs::Range>("sonar/" + std::to_string(i), 20));
  return pubs;
}

std::vector<std::string> ringFrames(const RobotFrames& frames, int count)
{
  std::vector<std::string> ids;
  for (int i = 0; i < count; ++i)
    ids.push_back(frames.frame("sonar_" + std::to_string(i) + "_link"));
  return ids;
}
}  // namespace

SonarSimConfig readSonarSimConfig(const ros::NodeHandle& pnh)
{
  SonarSimConfig c;
  SonarConfig& s = c.sonar;
  readParam(pnh, "field_of_view", s.field_of_view);
  readParam(pnh, "range_min", s.range_min);
  readParam(pnh, "range_max", s.range_max);
  readParam(pnh, "rate", s.rate_hz);
  readParam(pnh, "noise_base", s.noise_base);
  readParam(pnh, "noise_fraction", s.noise_fraction);
  readParam(pnh, "cone_rings", s.cone_rings);
  readParam(pnh, "specular_angle", s.specular_angle);
  readParam(pnh, "specular_probability", s.specular_probability);
  readParam(pnh, "count", c.count);
  readParam(pnh, "robot_id", c.robot_id);
  c.seed = readSensorSeed(pnh, kSonarSeedStream);
  s.validate();
  if (c.count < 1 || c.count > 64)
    throw ConfigError("count", "must be within [1, 64] (got " + std::to_string(c.count) + ")");
  c.world = readWorldConfig(pnh);
  return c;
}

SonarSimulator::SonarSimulator(ros::NodeHandle nh, const SonarSimConfig& config, const RobotFrames& frames,
                               std::shared_ptr<const World> world, std::vector<Eigen::Isometry3d> mounts,
                               const std::string& log_name)
  : config_(config)
  , frame_ids_(ringFrames(frames, config.count))
  , log_name_(log_name)
  , world_(std::move(world))
  , ring_(config.sonar, std::move(mounts), config.seed)
  , clock_(config.sonar.rate_hz)
  , pubs_(advertiseRing(nh, config.count))
  , feed_(nh, log_name, config.robot_id, 1.0 / config.sonar.rate_hz, [this](const TruthState& t) { onTruth(t); })
{
}

bool SonarSimulator::anyoneListening() const
{
  for (const ros::Publisher& p : pubs_)
    if (p.getNumSubscribers() > 0)
      return true;
  return false;
}

void SonarSimulator::onTruth(const TruthState& truth)
{
  due_.clear();
  try
  {
    clock_.advance(truth.stamp, due_);
  }
  catch (const std::invalid_argument& e)
  {
    ROS_WARN_THROTTLE(1.0, "[%s] %s: restarting the ping schedule", log_name_.c_str(), e.what());
    clock_ = SampleClock(config_.sonar.rate_hz);
    return;
  }
  if (due_.empty() || !anyoneListening())
    return;
  // Everything within reach of any sonar: the ring fits in a few metres around base_link.
  const double reach = config_.sonar.range_max + 3.0;
  const CastScene scene(&world_->caster(), FleetRegistry::instance().bodiesAt(
                                               truth.stamp, config_.robot_id, truth.world_from_base.translation(), reach));
  ring_.fire(scene, truth.world_from_base, ranges_, config_.robot_id);
  for (std::size_t i = 0; i < pubs_.size(); ++i)
  {
    sensor_msgs::Range::Ptr r(new sensor_msgs::Range);
    r->header.stamp = truth.time;
    r->header.frame_id = frame_ids_[i];
    r->radiation_type = sensor_msgs::Range::ULTRASOUND;
    r->field_of_view = static_cast<float>(config_.sonar.field_of_view);
    r->min_range = static_cast<float>(config_.sonar.range_min);
    r->max_range = static_cast<float>(config_.sonar.range_max);
    r->range = ranges_[i];
    pubs_[i].publish(r);
  }
}

}  // namespace romeo
