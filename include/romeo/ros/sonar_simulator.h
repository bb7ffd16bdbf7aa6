// ROS side of the simulated sonar ring: the SonarTruthModel fires the ring whenever a ping falls due
// by the ground_truth stamps (and someone listens), and the SonarPublisher publishes each reading on
// `sonar/<i>` (frame <ns>/sonar_<i>_link), as the sonar driver does on the vehicle.
#ifndef ROMEO_ROS_SONAR_SIMULATOR_H
#define ROMEO_ROS_SONAR_SIMULATOR_H

#include <memory>
#include <string>
#include <vector>

#include <nav_msgs/Odometry.h>
#include <ros/ros.h>

#include "romeo/ros/diagnostics.h"
#include "romeo/ros/params.h"
#include "romeo/ros/sonar_publisher.h"
#include "romeo/ros/sonar_truth_model.h"
#include "romeo/ros/truth_feed.h"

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
  SonarSimulator(ros::NodeHandle nh, const SonarSimConfig& config, const RobotFrames& frames,
                 std::shared_ptr<const World> world, std::vector<Eigen::Isometry3d> mounts,
                 const std::string& log_name, double diagnostic_period = 0.0);

private:
  void onTruth(const TruthState& truth);

  SonarTruthModel model_;
  SonarPublisher publisher_;
  std::vector<float> ranges_;
  Diagnostics diagnostics_;
  Rate rate_;
  TruthFeed feed_;  ///< last: it calls back as soon as it exists
};

}  // namespace romeo

#endif  // ROMEO_ROS_SONAR_SIMULATOR_H
