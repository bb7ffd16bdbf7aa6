// Simulation side of the GPS: the GpsTruthModel (ground_truth -> the core GnssModel at the antenna's
// URDF mount) feeds the GpsPublisher, which the hardware driver feeds the same way. No timer: the
// model decides from the ground_truth stamps when an epoch is due and when its latency has passed.
#ifndef ROMEO_ROS_GPS_SIMULATOR_H
#define ROMEO_ROS_GPS_SIMULATOR_H

#include <string>

#include <Eigen/Geometry>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>

#include "romeo/ros/diagnostics.h"
#include "romeo/ros/gps_publisher.h"
#include "romeo/ros/gps_truth_model.h"
#include "romeo/ros/params.h"
#include "romeo/ros/truth_feed.h"

namespace romeo
{

/// One simulated receiver: subscribes ground_truth, publishes gps/fix and gps/vel.
class GpsSimulator
{
public:
  /// nh: the robot's namespace; mount: the antenna in base_link (m); frames: world and prefix.
  /// Builds the model once, so a bad configuration fails here rather than at the first message.
  /// diagnostic_period (readDiagnosticPeriod): "<log_name>: gps/fix rate" at rate_hz.
  GpsSimulator(ros::NodeHandle nh, const GpsSimulatorConfig& config, const Eigen::Isometry3d& mount,
               const RobotFrames& frames, const std::string& log_name, double diagnostic_period = 0.0);

private:
  void onTruth(const TruthState& truth);

  std::string log_name_;
  GpsTruthModel model_;
  GpsPublisher publisher_;
  Diagnostics diagnostics_;
  Rate rate_;
  TruthFeed feed_;  ///< last: it calls back as soon as it exists
};

}  // namespace romeo

#endif  // ROMEO_ROS_GPS_SIMULATOR_H
