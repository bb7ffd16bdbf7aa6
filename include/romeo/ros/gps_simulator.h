// Simulation side of the GPS: the true state from ground_truth (the motion simulator's heartbeat, every
// physics step) goes through the core GnssModel at the antenna's URDF mount; the fixes it releases go to
// the GpsPublisher, which the hardware driver feeds the same way. No timer: the model decides from the
// ground_truth stamps when an epoch is due and when its latency has passed.
#ifndef ROMEO_ROS_GPS_SIMULATOR_H
#define ROMEO_ROS_GPS_SIMULATOR_H

#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <xmlrpcpp/XmlRpcValue.h>

#include "romeo/core/gnss_model.h"
#include "romeo/ros/gps_publisher.h"
#include "romeo/ros/params.h"
#include "romeo/ros/truth_feed.h"

namespace romeo
{

/// Everything the GPS simulator is configured with.
struct GpsSimulatorConfig
{
  /// The model. Its scripted outages count from the simulation's start (the first ground_truth
  /// stamp seen), not from ROS time zero, which is the Unix epoch when the clock is the wall clock.
  GnssConfig gnss;
  std::string link = "gps_link";  ///< URDF link of the antenna: mount and frame id
  int robot_id = 0;               ///< this vehicle (its truth in the FleetRegistry)
};

/// Reads every parameter (each optional, see config/gps.yaml) from the private node handle and
/// validates it; throws ConfigError naming the parameter. The model seed comes from `seed` and
/// `robot_id` (readSensorSeed, GPS stream).
GpsSimulatorConfig readGpsSimulatorConfig(const ros::NodeHandle& private_nh);

/// Parses the `outages` parameter: a list of [start, end] pairs or of {start: s, end: e} maps, seconds
/// (ints or doubles). Throws ConfigError naming the element (e.g. "outages[1]") on any other shape;
/// the order of start and end is GnssConfig::validate()'s to check.
std::vector<GnssOutage> parseOutages(const XmlRpc::XmlRpcValue& value, const std::string& param = "outages");

/// The same configuration with every scripted outage moved by t0 seconds (to the simulation's start).
GnssConfig shiftedOutages(const GnssConfig& config, double t0);

/// One simulated receiver: subscribes ground_truth, publishes gps/fix and gps/vel.
class GpsSimulator
{
public:
  /// nh: the robot's namespace; mount: the antenna in base_link (m); frames: world and prefix.
  /// Builds the model once, so a bad configuration fails here rather than at the first message.
  GpsSimulator(ros::NodeHandle nh, const GpsSimulatorConfig& config, const Eigen::Isometry3d& mount,
               const RobotFrames& frames, const std::string& log_name);

private:
  void onTruth(const TruthState& truth);
  /// A fresh model whose outages count from t0 (s): at the first message and after time jumps.
  void restart(double t0);

  GpsSimulatorConfig config_;
  Eigen::Vector3d antenna_;  ///< antenna offset in base_link, m
  RobotFrames frames_;
  std::string log_name_;
  GnssModel model_;
  bool started_ = false;
  GpsPublisher publisher_;
  TruthFeed feed_;  ///< last: it calls back as soon as it exists
};

}  // namespace romeo

#endif  // ROMEO_ROS_GPS_SIMULATOR_H
