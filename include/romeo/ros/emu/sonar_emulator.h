// romeo/SonarEmulator: the ultrasonic ring's end of an emulated serial line. Whenever the ring fires
// (the SonarSampler: the simulator's sonar model on ground_truth) and a driver listens, one reading
// line per sonar (docs/protocols.md, "Sonar ring line protocol") goes out at the line's baud rate.
#ifndef ROMEO_ROS_EMU_SONAR_EMULATOR_H
#define ROMEO_ROS_EMU_SONAR_EMULATOR_H

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>

#include "romeo/core/common/manager_context.h"
#include "romeo/core/serial/emulated_port.h"
#include "romeo/ros/emu/emulated_line.h"
#include "romeo/ros/sim/sonar_sampler.h"

namespace romeo
{

/// Everything the emulator is configured with (see docs/protocols.md §8, "Emulators").
struct SonarEmulatorConfig
{
  SonarSimConfig sonar;     ///< the ring model, as the simulator's (config/sonar.yaml)
  EmulatedPortConfig port;  ///< link, baud (38400), queue_limit
};

/// Reads and validates the parameters; throws ConfigError naming the parameter.
SonarEmulatorConfig readSonarEmulatorConfig(const ros::NodeHandle& private_nh);

/// The lines of one firing: sensor i's reading (m; +Inf or NaN: no echo; -Inf, too close: 0 m).
std::string sonarLines(const std::vector<float>& ranges);

class SonarEmulator
{
public:
  /// context: the manager's (the world and the vehicles the ring sees; it outlives this); mounts:
  /// base_link -> sonar_<i>_link for every sonar.
  SonarEmulator(ros::NodeHandle nh, ros::NodeHandle pnh, ManagerContext& context, const SonarEmulatorConfig& config,
                std::vector<Eigen::Isometry3d> mounts, const std::string& log_name);

private:
  void truthCb(const nav_msgs::Odometry::ConstPtr& msg);

  SonarSampler model_;
  std::vector<float> ranges_;
  EmulatedLine line_;
  ros::Subscriber truth_sub_;
};

}  // namespace romeo

#endif  // ROMEO_ROS_EMU_SONAR_EMULATOR_H
