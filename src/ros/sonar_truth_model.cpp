#include "romeo/ros/sonar_truth_model.h"

#include <stdexcept>

#include <ros/console.h>

#include "romeo/core/cast_scene.h"
#include "romeo/core/config_check.h"
#include "romeo/ros/params.h"
#include "romeo/ros/sensor_seed.h"
#include "romeo/ros/truth_state.h"
#include "romeo/ros/world_params.h"

namespace romeo
{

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
  c.seed = readSensorSeed(pnh, kSonarSeedStream);
  s.validate();
  if (c.count < 1 || c.count > 64)
    throw ConfigError("count", "must be within [1, 64] (got " + std::to_string(c.count) + ")");
  c.world = readWorldConfig(pnh);
  return c;
}

SonarTruthModel::SonarTruthModel(const SonarConfig& sonar, std::uint64_t seed, std::shared_ptr<const World> world,
                                 std::vector<Eigen::Isometry3d> mounts, const std::string& log_name)
  : log_name_(log_name), world_(std::move(world)), ring_(sonar, std::move(mounts), seed), clock_(sonar.rate_hz)
{
}

bool SonarTruthModel::due(const nav_msgs::Odometry& msg)
{
  due_.clear();
  try
  {
    clock_.advance(msg.header.stamp.toSec(), due_);
  }
  catch (const std::invalid_argument& e)
  {
    ROS_WARN_THROTTLE(1.0, "[%s] %s: restarting the ping schedule", log_name_.c_str(), e.what());
    clock_ = SampleClock(ring_.config().rate_hz);
    return false;
  }
  return !due_.empty();
}

void SonarTruthModel::fire(const nav_msgs::Odometry& msg, std::vector<float>& ranges)
{
  const TruthState truth = truthFromOdometry(msg);
  ring_.fire(CastScene(&world_->caster()), truth.world_from_base, ranges);
}

}  // namespace romeo
