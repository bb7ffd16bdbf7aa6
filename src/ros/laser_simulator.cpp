#include "romeo/ros/laser_simulator.h"

namespace romeo
{

LaserSimulator::LaserSimulator(ros::NodeHandle nh, const LaserSimConfig& config, const RobotFrames& frames,
                               std::shared_ptr<const World> world, const Eigen::Isometry3d& mount,
                               const std::string& log_name)
  : model_(config.laser, config.seed, std::move(world), mount, log_name)
  , publisher_(nh, laserPublisherConfig(config.laser, frames.frame(config.link)))
{
  truth_sub_ = nh.subscribe("ground_truth", 20, &LaserSimulator::truthCb, this);
}

void LaserSimulator::truthCb(const nav_msgs::Odometry::ConstPtr& msg)
{
  // Nobody listening, no casting; the schedule still advances.
  if (!model_.due(*msg) || !publisher_.wanted())
    return;
  model_.scan(*msg, ranges_);
  publisher_.publish(msg->header.stamp, ranges_);
}

}  // namespace romeo
