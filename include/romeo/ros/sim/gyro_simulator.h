// Simulation side of the yaw gyro: the GyroSampler (ground_truth -> the core GyroModel) feeds the
// GyroPublisher, which the DSP-3000 driver feeds the same way. No timer: the model decides from the
// ground_truth stamps when a sample is due.
#ifndef ROMEO_ROS_SIM_GYRO_SIMULATOR_H
#define ROMEO_ROS_SIM_GYRO_SIMULATOR_H

#include <string>

#include <Eigen/Geometry>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>

#include "romeo/ros/common/diagnostics.h"
#include "romeo/ros/common/gyro_publisher.h"
#include "romeo/ros/sim/gyro_sampler.h"
#include "romeo/ros/common/params.h"
#include "romeo/ros/sim/truth_feed.h"

namespace romeo
{

/// One simulated gyro: subscribes ground_truth, publishes gyro.
class GyroSimulator
{
public:
  /// nh: the robot's namespace; mount: the gyro in base_link; frames: the prefix for the frame id.
  /// diagnostic_period (readDiagnosticPeriod): "<log_name>: gyro rate" at rate_hz.
  /// context: the manager's (it outlives this).
  GyroSimulator(ros::NodeHandle nh, ManagerContext& context, const GyroSimulatorConfig& config, const Eigen::Isometry3d& mount,
                const RobotFrames& frames, const std::string& log_name, double diagnostic_period = 0.0);

private:
  void onTruth(const TruthState& truth);

  std::string log_name_;
  GyroSampler model_;
  GyroPublisher publisher_;
  Diagnostics diagnostics_;
  Rate rate_;
  TruthFeed feed_;  ///< last: it calls back as soon as it exists
};

}  // namespace romeo

#endif  // ROMEO_ROS_SIM_GYRO_SIMULATOR_H
