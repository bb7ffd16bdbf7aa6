#include "romeo/ros/sim/gps_simulator.h"

namespace romeo
{

GpsSimulator::GpsSimulator(ros::NodeHandle nh, ManagerContext& context, const GpsSimulatorConfig& config, const Eigen::Isometry3d& mount,
                           const RobotFrames& frames, const std::string& log_name, double diagnostic_period)
  : log_name_(log_name)
  , model_(config, mount, frames, log_name)
  , publisher_(nh, GpsPublisherConfig{ frames.frame(config.link) })
  , diagnostics_(nh, log_name, frames.frame(config.link) + " (simulated)", diagnostic_period)
  , rate_(diagnostics_.addRate("gps/fix rate", config.gps.rate_hz))
  , feed_(nh, context, log_name, config.robot_id, feedPeriod(config.gps), [this](const TruthState& t) { onTruth(t); })
{
}

void GpsSimulator::onTruth(const TruthState& truth)
{
  for (const GpsFix& f : model_.update(truth))
    if (publisher_.publish(f))
      rate_.tick();
    else
      ROS_ERROR_THROTTLE(1.0, "[%s] fix at %.3f s has a non-finite field: not published", log_name_.c_str(),
                         f.stamp);
}

}  // namespace romeo
