// Simulation side of the GPS: the GpsSampler (ground_truth -> the core GpsModel at the antenna's
// URDF mount) feeds the GpsPublisher, which the hardware driver feeds the same way. No timer: the
// model decides from the ground_truth stamps when an epoch is due and when its latency has passed.
#ifndef ROMEO_ROS_SIM_GPS_SIMULATOR_H
#define ROMEO_ROS_SIM_GPS_SIMULATOR_H

#include <string>

#include <Eigen/Geometry>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>

#include "romeo/ros/common/diagnostics.h"
#include "romeo/ros/common/gps_publisher.h"
#include "romeo/ros/sim/gps_sampler.h"
#include "romeo/ros/common/params.h"
#include "romeo/ros/sim/truth_feed.h"

namespace romeo
{

/// One simulated receiver: subscribes ground_truth, publishes gps/fix and gps/vel.
class GpsSimulator
{
public:
  /// nh: the robot's namespace; mount: the antenna in base_link (m); frames: world and prefix.
  /// Builds the model once, so a bad configuration fails here rather than at the first message.
  /// diagnostic_period (readDiagnosticPeriod): "<log_name>: gps/fix rate" at rate_hz.
  /// context: the manager's (it outlives this).
  GpsSimulator(ros::NodeHandle nh, ManagerContext& context, const GpsSimulatorConfig& config, const Eigen::Isometry3d& mount,
               const RobotFrames& frames, const std::string& log_name, double diagnostic_period = 0.0);

private:
  void onTruth(const TruthState& truth);

  std::string log_name_;
  GpsSampler model_;
  GpsPublisher publisher_;
  Diagnostics diagnostics_;
  Rate rate_;
  TruthFeed feed_;  ///< last: it calls back as soon as it exists
};

}  // namespace romeo

#endif  // ROMEO_ROS_SIM_GPS_SIMULATOR_H
