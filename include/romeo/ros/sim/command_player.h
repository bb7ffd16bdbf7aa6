// Plays a scripted command sequence (parameter `commands`: a list of [t, speed, curvature], t in seconds
// after the first step the player sees) onto `cmd`, each command stamped with the time it takes effect
// and published `lead` seconds before it, timed by the vehicle's true state. Scenarios, benchmarks and the determinism test drive vehicles with it.
#ifndef ROMEO_ROS_SIM_COMMAND_PLAYER_H
#define ROMEO_ROS_SIM_COMMAND_PLAYER_H

#include <string>

#include <nav_msgs/Odometry.h>
#include <ros/ros.h>

#include "romeo/core/vehicle/command_script.h"
#include "romeo/ros/sim/truth_feed.h"
#include "romeo/ros/common/numbered_publisher.h"

namespace romeo
{

/// Reads `commands`, `rate` and `lead` (private node handle) and validates them.
CommandScriptConfig readCommandScriptConfig(const ros::NodeHandle& private_nh);

/// Subscribes ground_truth, publishes cmd.
class CommandPlayer
{
public:
  /// robot_id: the vehicle whose truth times the script.
  /// context: the manager's (it outlives this).
  CommandPlayer(ros::NodeHandle nh, ManagerContext& context, const CommandScriptConfig& config, int robot_id,
                const std::string& log_name);

private:
  void onTruth(const TruthState& truth);

  std::string log_name_;
  CommandScript script_;
  bool started_ = false;
  ros::Time start_;  ///< the first truth stamp: script time 0
  NumberedPublisher cmd_pub_;
  TruthFeed feed_;  ///< last: it calls back as soon as it exists
};

}  // namespace romeo

#endif  // ROMEO_ROS_SIM_COMMAND_PLAYER_H
