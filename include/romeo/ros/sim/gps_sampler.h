// The GPS model driven by the simulation's heartbeat, shared by the GPS simulator (which publishes its
// fixes) and the NMEA GPS emulator (which writes them onto a serial line): ground_truth -> antenna
// position and velocity at the URDF mount -> core GpsModel -> fixes when their latency has passed.
// Handles what the truth stream may do: a non-finite message is skipped, time going backwards (a
// restarted simulation) restarts the model, and scripted outages count from the first stamp seen.
#ifndef ROMEO_ROS_SIM_GPS_SAMPLER_H
#define ROMEO_ROS_SIM_GPS_SAMPLER_H

#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <xmlrpcpp/XmlRpcValue.h>

#include "romeo/core/noise/gps_model.h"
#include "romeo/ros/common/params.h"
#include "romeo/ros/sim/truth_state.h"

namespace romeo
{

/// Everything the GPS simulator is configured with.
struct GpsSimulatorConfig
{
  /// The model. Its scripted outages count from the simulation's start (the first ground_truth
  /// stamp seen), not from ROS time zero, which is the Unix epoch when the clock is the wall clock.
  GpsConfig gps;
  std::string link = "gps_link";  ///< URDF link of the antenna: mount and frame id
  int robot_id = 0;               ///< this vehicle (its truth in the FleetRegistry)
};

/// How often the receiver must see the truth to hit its fix epochs and release times (s).
double feedPeriod(const GpsConfig& gps);

/// Reads every parameter (each optional, see config/gps.yaml) from the private node handle and
/// validates it; throws ConfigError naming the parameter. The model seed comes from `seed` and
/// `robot_id` (readSensorSeed, GPS stream).
GpsSimulatorConfig readGpsSimulatorConfig(const ros::NodeHandle& private_nh);

/// Parses the `outages` parameter: a list of [start, end] pairs or of {start: s, end: e} maps, seconds
/// (ints or doubles). Throws ConfigError naming the element (e.g. "outages[1]") on any other shape;
/// the order of start and end is GpsConfig::validate()'s to check.
std::vector<GpsOutage> parseOutages(const XmlRpc::XmlRpcValue& value, const std::string& param = "outages");

/// The same configuration with every scripted outage moved by t0 seconds (to the simulation's start).
GpsConfig shiftedOutages(const GpsConfig& config, double t0);

/// The model fed by ground_truth (see the file comment).
class GpsSampler
{
public:
  /// mount: the antenna in base_link (m); frames: the world frame ground_truth must be in.
  /// Builds the model once, so a bad configuration throws here.
  GpsSampler(const GpsSimulatorConfig& config, const Eigen::Isometry3d& mount, const RobotFrames& frames,
                const std::string& log_name);

  /// Feeds one true state; returns the fixes it releases, oldest first (usually none).
  std::vector<GpsFix> update(const TruthState& truth);

  const GpsModel& model() const { return model_; }

private:
  /// A fresh model whose outages count from t0 (s): at the first message and after time jumps.
  void restart(double t0);

  GpsSimulatorConfig config_;
  Eigen::Vector3d antenna_;  ///< antenna offset in base_link, m
  RobotFrames frames_;
  std::string log_name_;
  GpsModel model_;
  bool started_ = false;
};

}  // namespace romeo

#endif  // ROMEO_ROS_SIM_GPS_SAMPLER_H
