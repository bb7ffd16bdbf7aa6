// ROS side of the simulated sonar ring: the SonarSampler fires the ring whenever a ping falls due
// by the ground_truth stamps (and someone listens), and the SonarPublisher publishes each reading on
// `sonar/<i>` (frame <ns>/sonar_<i>_link), as the sonar driver does on the vehicle.
#ifndef ROMEO_ROS_SIM_SONAR_SIMULATOR_H
#define ROMEO_ROS_SIM_SONAR_SIMULATOR_H

#include <memory>
#include <string>
#include <vector>

#include <nav_msgs/Odometry.h>
#include <ros/ros.h>

#include "romeo/ros/common/diagnostics.h"
#include "romeo/ros/common/params.h"
#include "romeo/ros/common/sonar_publisher.h"
#include "romeo/ros/sim/sonar_sampler.h"
#include "romeo/ros/sim/truth_feed.h"

namespace romeo
{

/// The publisher fields of a simulated ring.
SonarPublisherConfig sonarPublisherConfig(const SonarConfig& sonar, const RobotFrames& frames, int count);

/// Subscribes ground_truth, publishes sonar/<i>.
class SonarSimulator
{
public:
  /// mounts: base_link -> sonar_<i>_link for i < config.count. diagnostic_period (readDiagnosticPeriod):
  /// "<log_name>: sonar rate", readings of all sonars at count x rate (OK while nobody subscribes).
  /// context: the manager's (its world for config.world, its vehicles, its clock; it outlives this).
  SonarSimulator(ros::NodeHandle nh, ManagerContext& context, const SonarSimConfig& config, const RobotFrames& frames,
                 std::vector<Eigen::Isometry3d> mounts, const std::string& log_name, double diagnostic_period = 0.0);

private:
  void onTruth(const TruthState& truth);

  SonarSampler model_;
  SonarPublisher publisher_;
  std::vector<float> ranges_;
  Diagnostics diagnostics_;
  Rate rate_;
  TruthFeed feed_;  ///< last: it calls back as soon as it exists
};

}  // namespace romeo

#endif  // ROMEO_ROS_SIM_SONAR_SIMULATOR_H
