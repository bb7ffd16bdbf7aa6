#include "romeo/ros/sim/laser_simulator.h"

namespace romeo
{

LaserSimulator::LaserSimulator(ros::NodeHandle nh, ManagerContext& context, const LaserSimConfig& config,
                               const RobotFrames& frames, const Eigen::Isometry3d& mount, const std::string& log_name,
                               double diagnostic_period)
  : model_(config.laser, config.seed, context.worlds.acquire(config.world), context.fleet, mount, config.robot_id,
           log_name)
  , publisher_(nh, laserPublisherConfig(config.laser, frames.frame(config.link)))
  , diagnostics_(nh, log_name, frames.frame(config.link) + " (simulated)", diagnostic_period)
  , rate_(diagnostics_.addRate("scan rate", config.laser.rate_hz, [this] {
    return publisher_.wanted() ? std::string() : std::string("no subscriber: nothing cast");
  }))
  , feed_(nh, context, log_name, config.robot_id, 1.0 / config.laser.rate_hz, [this](const TruthState& t) { onTruth(t); })
{
}

void LaserSimulator::onTruth(const TruthState& truth)
{
  if (!model_.due(truth))
    return;
  // Nobody listening, no casting. The schedule still advances, the noise is drawn per (epoch, beam) and
  // the sequence number counts the scan: the next scan is the same bytes as if this one had been cast.
  if (!publisher_.wanted())
  {
    publisher_.skip();
    return;
  }
  model_.scan(truth, ranges_);
  publisher_.publish(truth.time, ranges_);
  rate_.tick();
}

}  // namespace romeo
