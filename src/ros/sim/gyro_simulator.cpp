#include "romeo/ros/sim/gyro_simulator.h"

namespace romeo
{

GyroSimulator::GyroSimulator(ros::NodeHandle nh, ManagerContext& context, const GyroSimulatorConfig& config, const Eigen::Isometry3d& mount,
                             const RobotFrames& frames, const std::string& log_name, double diagnostic_period)
  : log_name_(log_name)
  , model_(config, mount, log_name)
  , publisher_(nh, GyroPublisherConfig{ frames.frame(config.link) })
  , diagnostics_(nh, log_name, frames.frame(config.link) + " (simulated)", diagnostic_period)
  , rate_(diagnostics_.addRate("gyro rate", config.gyro.rate_hz))
  , feed_(nh, context, log_name, config.robot_id, 1.0 / config.gyro.rate_hz, [this](const TruthState& t) { onTruth(t); })
{
}

void GyroSimulator::onTruth(const TruthState& truth)
{
  for (const GyroSample& s : model_.update(truth))
    if (publisher_.publish(s))
      rate_.tick();
    else
      ROS_ERROR_THROTTLE(1.0, "[%s] sample at %.3f s is not finite: not published", log_name_.c_str(), s.stamp);
}

}  // namespace romeo
