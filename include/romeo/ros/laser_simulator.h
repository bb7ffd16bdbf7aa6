// ROS side of the simulated laser: the LaserTruthModel casts a scan whenever one falls due by the
// ground_truth stamps (and someone listens), and the LaserPublisher publishes it on `scan`, as the SICK
// driver does on the vehicle.
#ifndef ROMEO_ROS_LASER_SIMULATOR_H
#define ROMEO_ROS_LASER_SIMULATOR_H

#include <memory>
#include <string>
#include <vector>

#include <nav_msgs/Odometry.h>
#include <ros/ros.h>

#include "romeo/ros/diagnostics.h"
#include "romeo/ros/laser_publisher.h"
#include "romeo/ros/laser_truth_model.h"
#include "romeo/ros/params.h"
#include "romeo/ros/truth_feed.h"

namespace romeo
{

/// Subscribes ground_truth, publishes scan.
class LaserSimulator
{
public:
  /// diagnostic_period (readDiagnosticPeriod): "<log_name>: scan rate" at the laser's rate (OK while
  /// nobody subscribes: nothing is cast then).
  LaserSimulator(ros::NodeHandle nh, const LaserSimConfig& config, const RobotFrames& frames,
                 std::shared_ptr<const World> world, const Eigen::Isometry3d& mount, const std::string& log_name,
                 double diagnostic_period = 0.0);

private:
  void onTruth(const TruthState& truth);

  LaserTruthModel model_;
  LaserPublisher publisher_;
  std::vector<float> ranges_;
  Diagnostics diagnostics_;
  Rate rate_;
  TruthFeed feed_;  ///< last: it calls back as soon as it exists
};

}  // namespace romeo

#endif  // ROMEO_ROS_LASER_SIMULATOR_H
