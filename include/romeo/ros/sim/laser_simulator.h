// ROS side of the simulated laser: the LaserSampler casts a scan whenever one falls due by the
// ground_truth stamps (and someone listens), and the LaserPublisher publishes it on `scan`, as the SICK
// driver does on the vehicle.
#ifndef ROMEO_ROS_SIM_LASER_SIMULATOR_H
#define ROMEO_ROS_SIM_LASER_SIMULATOR_H

#include <memory>
#include <string>
#include <vector>

#include <nav_msgs/Odometry.h>
#include <ros/ros.h>

#include "romeo/ros/common/diagnostics.h"
#include "romeo/ros/common/laser_publisher.h"
#include "romeo/ros/sim/laser_sampler.h"
#include "romeo/ros/common/params.h"
#include "romeo/ros/sim/truth_feed.h"

namespace romeo
{

/// Subscribes ground_truth, publishes scan.
class LaserSimulator
{
public:
  /// context: the manager's (its world for config.world, its vehicles, its clock; it outlives this).
  /// diagnostic_period (readDiagnosticPeriod): "<log_name>: scan rate" at the laser's rate (OK while
  /// nobody subscribes: nothing is cast then).
  LaserSimulator(ros::NodeHandle nh, ManagerContext& context, const LaserSimConfig& config, const RobotFrames& frames,
                 const Eigen::Isometry3d& mount, const std::string& log_name, double diagnostic_period = 0.0);

private:
  void onTruth(const TruthState& truth);

  LaserSampler model_;
  LaserPublisher publisher_;
  std::vector<float> ranges_;
  Diagnostics diagnostics_;
  Rate rate_;
  TruthFeed feed_;  ///< last: it calls back as soon as it exists
};

}  // namespace romeo

#endif  // ROMEO_ROS_SIM_LASER_SIMULATOR_H
