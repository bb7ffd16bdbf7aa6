#include "romeo/ros/sim/gyro_sampler.h"

#include <cmath>
#include <stdexcept>

#include "romeo/core/common/config_check.h"
#include "romeo/ros/common/model_params.h"
#include "romeo/ros/sim/truth_state.h"

namespace romeo
{

GyroSimulatorConfig readGyroSimulatorConfig(const ros::NodeHandle& pnh)
{
  GyroSimulatorConfig c;
  c.gyro = readGyroConfig(pnh);
  readParam(pnh, "link", c.link);
  readParam(pnh, "robot_id", c.robot_id);
  requireNonEmpty("link", c.link);
  return c;
}

GyroSampler::GyroSampler(const GyroSimulatorConfig& config, const Eigen::Isometry3d& mount,
                               const std::string& log_name)
  : config_(config), axis_(mount.linear().col(2)), log_name_(log_name), model_(config.gyro)
{
}

std::vector<GyroSample> GyroSampler::update(const TruthState& truth)
{
  // The rate about the sensing axis; on a level mount this is angular_velocity_base.z.
  const double rate = axis_.dot(truth.angular_velocity_base);
  if (!std::isfinite(rate))
  {
    // One bad message must not reset the gyro: skip it, the model keeps its state.
    ROS_ERROR_THROTTLE(1.0, "[%s] non-finite ground_truth at %.3f s: ignored", log_name_.c_str(), truth.stamp);
    return {};
  }
  std::vector<GyroSample> samples;
  try
  {
    samples = model_.update(truth.stamp, rate);
  }
  catch (const std::invalid_argument& e)
  {
    // Time went backwards (sim time restarted, a bag looped) or jumped too far: start a new run.
    ROS_WARN_THROTTLE(1.0, "[%s] %s: gyro model restarted at %.3f s", log_name_.c_str(), e.what(), truth.stamp);
    model_ = GyroModel(config_.gyro);
    samples = model_.update(truth.stamp, rate);
  }
  for (const GyroSample& s : samples)
    if (s.saturated)
      ROS_WARN_THROTTLE(1.0, "[%s] yaw rate beyond the input range (%.1f deg/s): output saturated",
                        log_name_.c_str(), config_.gyro.range_dps);
  return samples;
}

}  // namespace romeo
