#include "romeo/ros/gps_simulator.h"

namespace romeo
{

GpsSimulator::GpsSimulator(ros::NodeHandle nh, const GpsSimulatorConfig& config, const Eigen::Isometry3d& mount,
                           const RobotFrames& frames, const std::string& log_name, double diagnostic_period)
  : log_name_(log_name)
  , model_(config, mount, frames, log_name)
  , publisher_(nh, GpsPublisherConfig{ frames.frame(config.link) })
  , diagnostics_(nh, log_name, frames.frame(config.link) + " (simulated)", diagnostic_period)
  , rate_(diagnostics_.addRate("gps/fix rate", config.gnss.rate_hz))
  , feed_(nh, log_name, config.robot_id, feedPeriod(config.gnss), [this](const TruthState& t) { onTruth(t); })
{
}

void GpsSimulator::onTruth(const TruthState& truth)
{
  for (const GnssFix& f : model_.update(truth))
    if (publisher_.publish(f))
      rate_.tick();
    else
      ROS_ERROR_THROTTLE(1.0, "[%s] fix at %.3f s has a non-finite field: not published", log_name_.c_str(),
                         f.stamp);
}

}  // namespace romeo
