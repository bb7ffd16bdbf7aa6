#include "romeo/ros/gps_simulator.h"

namespace romeo
{

GpsSimulator::GpsSimulator(ros::NodeHandle nh, const GpsSimulatorConfig& config, const Eigen::Isometry3d& mount,
                           const RobotFrames& frames, const std::string& log_name)
  : log_name_(log_name)
  , model_(config, mount, frames, log_name)
  , publisher_(nh, GpsPublisherConfig{ frames.frame(config.link) })
{
  truth_sub_ = nh.subscribe("ground_truth", 100, &GpsSimulator::truthCb, this, ros::TransportHints().tcpNoDelay());
}

void GpsSimulator::truthCb(const nav_msgs::Odometry::ConstPtr& msg)
{
  for (const GnssFix& f : model_.update(*msg))
    if (!publisher_.publish(f))
      ROS_ERROR_THROTTLE(1.0, "[%s] fix at %.3f s has a non-finite field: not published", log_name_.c_str(),
                         f.stamp);
}

}  // namespace romeo
