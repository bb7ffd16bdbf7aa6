// ROS side of the simulated sonar ring: sensor_msgs/Range on `sonar/<i>` (frame <ns>/sonar_<i>_link) for
// each sonar, fired together whenever a ping falls due by the ground_truth stamps.
#ifndef ROMEO_ROS_SONAR_SIMULATOR_H
#define ROMEO_ROS_SONAR_SIMULATOR_H

#include <memory>
#include <string>
#include <vector>

#include <nav_msgs/Odometry.h>
#include <ros/ros.h>

#include "romeo/core/sample_clock.h"
#include "romeo/core/sonar_ring.h"
#include "romeo/core/world.h"
#include "romeo/ros/params.h"
#include "romeo/ros/truth_feed.h"

namespace romeo
{

/// Everything the sonar simulator reads from its parameters.
struct SonarSimConfig
{
  SonarConfig sonar;
  WorldConfig world;
  int count = 8;  ///< sonars; sonar i sits at URDF link sonar_<i>_link
  std::uint64_t seed = 0;
  int robot_id = 0;  ///< this vehicle: its own body is not seen
};

/// Reads and validates the sonar parameters (private node handle).
SonarSimConfig readSonarSimConfig(const ros::NodeHandle& private_nh);

/// Subscribes ground_truth, publishes sonar/<i>.
class SonarSimulator
{
public:
  /// mounts: base_link -> sonar_<i>_link for i < config.count.
  SonarSimulator(ros::NodeHandle nh, const SonarSimConfig& config, const RobotFrames& frames,
                 std::shared_ptr<const World> world, std::vector<Eigen::Isometry3d> mounts,
                 const std::string& log_name);

private:
  void onTruth(const TruthState& truth);
  bool anyoneListening() const;

  SonarSimConfig config_;
  std::vector<std::string> frame_ids_;
  std::string log_name_;
  std::shared_ptr<const World> world_;
  SonarRing ring_;
  SampleClock clock_;
  std::vector<double> due_;
  std::vector<float> ranges_;
  std::vector<ros::Publisher> pubs_;
  TruthFeed feed_;  ///< last: it calls back as soon as it exists
};

}  // namespace romeo

#endif  // ROMEO_ROS_SONAR_SIMULATOR_H
