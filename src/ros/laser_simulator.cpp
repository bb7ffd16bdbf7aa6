#include "romeo/ros/laser_simulator.h"

#include <sensor_msgs/LaserScan.h>

#include "romeo/core/cast_scene.h"
#include "romeo/core/fleet_registry.h"
#include "romeo/ros/sensor_seed.h"
#include "romeo/ros/truth_state.h"
#include "romeo/ros/world_params.h"

namespace romeo
{
namespace
{
// A SICK LMS 200 mirror turns at 75 Hz and sweeps a full circle per turn.
constexpr double kMirrorRateHz = 75.0;
}  // namespace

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

LaserSimulator::LaserSimulator(ros::NodeHandle nh, const LaserSimConfig& config, const RobotFrames& frames,
                               std::shared_ptr<const World> world, const Eigen::Isometry3d& mount,
                               const std::string& log_name)
  : config_(config)
  , frame_id_(frames.frame(config.link))
  , log_name_(log_name)
  , world_(std::move(world))
  , mount_(mount)
  , scanner_(config.laser, config.seed)
  , clock_(config.laser.rate_hz)
  , scan_pub_(nh.advertise<sensor_msgs::LaserScan>("scan", 20))
  , feed_(nh, log_name, config.robot_id, 1.0 / config.laser.rate_hz, [this](const TruthState& t) { onTruth(t); })
{
}

void LaserSimulator::onTruth(const TruthState& truth)
{
  due_.clear();
  try
  {
    clock_.advance(truth.stamp, due_);
  }
  catch (const std::invalid_argument& e)
  {
    ROS_WARN_THROTTLE(1.0, "[%s] %s: restarting the scan schedule", log_name_.c_str(), e.what());
    clock_ = SampleClock(config_.laser.rate_hz);
    return;
  }
  // The scan is taken at the step that reaches its epoch; nobody listening, no casting.
  if (due_.empty() || scan_pub_.getNumSubscribers() == 0)
    return;
  const Eigen::Isometry3d pose = truth.world_from_base * mount_;
  // The other vehicles of this manager, where they are at the time of the scan.
  const CastScene scene(&world_->caster(), FleetRegistry::instance().bodiesAt(truth.stamp, config_.robot_id,
                                                                               pose.translation(), config_.laser.range_max));
  scanner_.scan(scene, pose, ranges_, config_.robot_id);

  const LaserConfig& l = config_.laser;
  sensor_msgs::LaserScan::Ptr scan(new sensor_msgs::LaserScan);
  scan->header.stamp = truth.time;
  scan->header.frame_id = frame_id_;
  scan->angle_min = static_cast<float>(l.angle_min);
  scan->angle_max = static_cast<float>(l.angle_max);
  scan->angle_increment = static_cast<float>(l.increment());
  scan->time_increment = static_cast<float>(l.increment() / (2.0 * M_PI * kMirrorRateHz));
  scan->scan_time = static_cast<float>(1.0 / l.rate_hz);
  scan->range_min = static_cast<float>(l.range_min);
  scan->range_max = static_cast<float>(l.range_max);
  scan->ranges = ranges_;
  scan_pub_.publish(scan);
}

}  // namespace romeo
