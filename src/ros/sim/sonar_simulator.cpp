#include "romeo/ros/sim/sonar_simulator.h"

namespace romeo
{

SonarPublisherConfig sonarPublisherConfig(const SonarConfig& sonar, const RobotFrames& frames, int count)
{
  SonarPublisherConfig c;
  c.frame_ids = sonarFrameIds(frames, count);
  c.field_of_view = sonar.field_of_view;
  c.range_min = sonar.range_min;
  c.range_max = sonar.range_max;
  return c;
}

SonarSimulator::SonarSimulator(ros::NodeHandle nh, ManagerContext& context, const SonarSimConfig& config,
                               const RobotFrames& frames, std::vector<Eigen::Isometry3d> mounts,
                               const std::string& log_name, double diagnostic_period)
  : model_(config.sonar, config.seed, context.worlds.acquire(config.world), context.fleet, std::move(mounts),
           config.robot_id, log_name)
  , publisher_(nh, sonarPublisherConfig(config.sonar, frames, config.count))
  , diagnostics_(nh, log_name, frames.frame("sonar_ring") + " (simulated)", diagnostic_period)
  , rate_(diagnostics_.addRate("sonar rate", config.sonar.rate_hz * config.count, [this] {
    return publisher_.wanted() ? std::string() : std::string("no subscriber: nothing cast");
  }))
  , feed_(nh, context, log_name, config.robot_id, 1.0 / config.sonar.rate_hz, [this](const TruthState& t) { onTruth(t); })
{
}

void SonarSimulator::onTruth(const TruthState& truth)
{
  if (!model_.due(truth))
    return;
  // Nobody listening, no casting: as for the laser, the next firing is the same bytes regardless.
  if (!publisher_.wanted())
  {
    publisher_.skip();
    return;
  }
  model_.fire(truth, ranges_);
  for (std::size_t i = 0; i < ranges_.size(); ++i)
    if (publisher_.publish(truth.time, i, ranges_[i]))
      rate_.tick();
}

}  // namespace romeo
