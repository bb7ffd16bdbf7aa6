#include "romeo/ros/sonar_simulator.h"

#include <sensor_msgs/Range.h>

#include "romeo/core/cast_scene.h"
#include "romeo/core/config_check.h"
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

SonarSimulator::SonarSimulator(ros::NodeHandle nh, const SonarSimConfig& config, const RobotFrames& frames,
                               std::shared_ptr<const World> world, std::vector<Eigen::Isometry3d> mounts,
                               const std::string& log_name)
  : config_(config)
  , log_name_(log_name)
  , world_(std::move(world))
  , ring_(config.sonar, std::move(mounts), config.seed)
  , clock_(config.sonar.rate_hz)
{
  for (int i = 0; i < config_.count; ++i)
  {
    frame_ids_.push_back(frames.frame("sonar_" + std::to_string(i) + "_link"));
    pubs_.push_back(nh.advertise<sensor_msgs::Range>("sonar/" + std::to_string(i), 5));
  }
  truth_sub_ = nh.subscribe("ground_truth", 20, &SonarSimulator::truthCb, this);
}

bool SonarSimulator::anyoneListening() const
{
  for (const ros::Publisher& p : pubs_)
    if (p.getNumSubscribers() > 0)
      return true;
  return false;
}

void SonarSimulator::truthCb(const nav_msgs::Odometry::ConstPtr& msg)
{
  due_.clear();
  try
  {
    clock_.advance(msg->header.stamp.toSec(), due_);
  }
  catch (const std::invalid_argument& e)
  {
    ROS_WARN_THROTTLE(1.0, "[%s] %s: restarting the ping schedule", log_name_.c_str(), e.what());
    clock_ = SampleClock(config_.sonar.rate_hz);
    return;
  }
  if (due_.empty() || !anyoneListening())
    return;
  const TruthState truth = truthFromOdometry(*msg);
  ring_.fire(CastScene(&world_->caster()), truth.world_from_base, ranges_);
  for (std::size_t i = 0; i < pubs_.size(); ++i)
  {
    sensor_msgs::Range::Ptr r(new sensor_msgs::Range);
    r->header.stamp = msg->header.stamp;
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
