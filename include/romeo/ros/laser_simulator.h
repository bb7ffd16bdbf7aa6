// ROS side of the simulated laser: casts a sensor_msgs/LaserScan on `scan` from the laser frame's true
// pose (ground_truth * URDF mount) whenever a scan falls due by the ground_truth stamps.
#ifndef ROMEO_ROS_LASER_SIMULATOR_H
#define ROMEO_ROS_LASER_SIMULATOR_H

#include <memory>
#include <string>
#include <vector>

#include <nav_msgs/Odometry.h>
#include <ros/ros.h>

#include "romeo/core/laser_scanner.h"
#include "romeo/core/sample_clock.h"
#include "romeo/core/world.h"
#include "romeo/ros/params.h"
#include "romeo/ros/truth_feed.h"

namespace romeo
{

/// Everything the laser simulator reads from its parameters.
struct LaserSimConfig
{
  LaserConfig laser;
  WorldConfig world;
  std::string link = "laser_link";  ///< URDF link of the sensor
  std::uint64_t seed = 0;
  int robot_id = 0;  ///< this vehicle: its own body is not seen
};

/// Reads and validates the laser parameters (private node handle).
LaserSimConfig readLaserSimConfig(const ros::NodeHandle& private_nh);

/// Subscribes ground_truth, publishes scan.
class LaserSimulator
{
public:
  LaserSimulator(ros::NodeHandle nh, const LaserSimConfig& config, const RobotFrames& frames,
                 std::shared_ptr<const World> world, const Eigen::Isometry3d& mount, const std::string& log_name);

private:
  void onTruth(const TruthState& truth);

  LaserSimConfig config_;
  std::string frame_id_;
  std::string log_name_;
  std::shared_ptr<const World> world_;
  Eigen::Isometry3d mount_;
  LaserScanner scanner_;
  SampleClock clock_;
  std::vector<double> due_;
  std::vector<float> ranges_;
  ros::Publisher scan_pub_;
  TruthFeed feed_;  ///< last: it calls back as soon as it exists
};

}  // namespace romeo

#endif  // ROMEO_ROS_LASER_SIMULATOR_H
