#include "romeo/ros/gyro_simulator.h"

namespace romeo
{

GyroSimulator::GyroSimulator(ros::NodeHandle nh, const GyroSimulatorConfig& config, const Eigen::Isometry3d& mount,
                             const RobotFrames& frames, const std::string& log_name)
  : log_name_(log_name)
  , model_(config, mount, log_name)
  , publisher_(nh, GyroPublisherConfig{ frames.frame(config.link) })
{
  truth_sub_ = nh.subscribe("ground_truth", 100, &GyroSimulator::truthCb, this, ros::TransportHints().tcpNoDelay());
}

void GyroSimulator::truthCb(const nav_msgs::Odometry::ConstPtr& msg)
{
  for (const GyroSample& s : model_.update(*msg))
    if (!publisher_.publish(s))
      ROS_ERROR_THROTTLE(1.0, "[%s] sample at %.3f s is not finite: not published", log_name_.c_str(), s.stamp);
}

}  // namespace romeo
