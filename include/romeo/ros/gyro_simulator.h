// Simulation side of the yaw gyro: the true angular velocity from ground_truth (every physics step) goes
// through the core GyroModel; its samples go to the GyroPublisher, which the DSP-3000 driver feeds the
// same way. No timer: the model decides from the ground_truth stamps when a sample is due.
#ifndef ROMEO_ROS_GYRO_SIMULATOR_H
#define ROMEO_ROS_GYRO_SIMULATOR_H

#include <string>

#include <Eigen/Geometry>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>

#include "romeo/core/gyro_model.h"
#include "romeo/ros/gyro_publisher.h"
#include "romeo/ros/params.h"
#include "romeo/ros/truth_feed.h"

namespace romeo
{

/// Everything the gyro simulator is configured with.
struct GyroSimulatorConfig
{
  GyroConfig gyro;                 ///< the model
  std::string link = "gyro_link";  ///< URDF link of the gyro: mount (its z is the sensing axis) and frame id
  int robot_id = 0;                ///< this vehicle (its truth in the FleetRegistry)
};

/// Reads every parameter (each optional, see config/gyro.yaml) from the private node handle and
/// validates it; throws ConfigError naming the parameter. The model seed comes from `seed` and
/// `robot_id` (readSensorSeed, gyro stream).
GyroSimulatorConfig readGyroSimulatorConfig(const ros::NodeHandle& private_nh);

/// One simulated gyro: subscribes ground_truth, publishes gyro.
class GyroSimulator
{
public:
  /// nh: the robot's namespace; mount: the gyro in base_link; frames: the prefix for the frame id.
  GyroSimulator(ros::NodeHandle nh, const GyroSimulatorConfig& config, const Eigen::Isometry3d& mount,
                const RobotFrames& frames, const std::string& log_name);

private:
  void onTruth(const TruthState& truth);

  GyroSimulatorConfig config_;
  Eigen::Vector3d axis_;  ///< the sensing axis (the gyro's z) in base_link axes, unit
  std::string log_name_;
  GyroModel model_;
  GyroPublisher publisher_;
  TruthFeed feed_;  ///< last: it calls back as soon as it exists
};

}  // namespace romeo

#endif  // ROMEO_ROS_GYRO_SIMULATOR_H
