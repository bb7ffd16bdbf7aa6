#include "romeo/ros/gyro_truth_model.h"

#include <cmath>
#include <stdexcept>

#include "romeo/core/config_check.h"
#include "romeo/ros/sensor_seed.h"
#include "romeo/ros/truth_state.h"

namespace romeo
{

GyroSimulatorConfig readGyroSimulatorConfig(const ros::NodeHandle& pnh)
{
  GyroSimulatorConfig c;
  GyroConfig& g = c.gyro;
  readParam(pnh, "rate_hz", g.rate_hz);
  readParam(pnh, "arw_deg_rt_h", g.arw_deg_rt_h);
  readParam(pnh, "bias_instability_deg_h", g.bias_instability_deg_h);
  readParam(pnh, "bias_tau_s", g.bias_tau_s);
  readParam(pnh, "turn_on_bias_sigma_deg_h", g.turn_on_bias_sigma_deg_h);
  if (pnh.hasParam("turn_on_bias_deg_h"))
  {
    double fixed = 0.0;
    readParam(pnh, "turn_on_bias_deg_h", fixed);
    g.turn_on_bias_deg_h = fixed;
  }
  readParam(pnh, "scale_factor_ppm", g.scale_factor_ppm);
  readParam(pnh, "earth_rate", g.earth_rate);
  readParam(pnh, "latitude_deg", g.latitude_deg);
  readParam(pnh, "range_dps", g.range_dps);
  g.seed = readSensorSeed(pnh, kGyroSeedStream);
  readParam(pnh, "link", c.link);
  readParam(pnh, "robot_id", c.robot_id);
  requireNonEmpty("link", c.link);
  g.validate();
  return c;
}

GyroTruthModel::GyroTruthModel(const GyroSimulatorConfig& config, const Eigen::Isometry3d& mount,
                               const std::string& log_name)
  : config_(config), axis_(mount.linear().col(2)), log_name_(log_name), model_(config.gyro)
{
}

std::vector<GyroSample> GyroTruthModel::update(const TruthState& truth)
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
