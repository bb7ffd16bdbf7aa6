// Simulation only: the world as a latched visualization_msgs/MarkerArray on `world_markers` (frame
// `map`), one CUBE_LIST per voxel size, coloured by height, so rviz shows it without octomap plugins.
#ifndef ROMEO_ROS_DISPLAY_WORLD_MARKERS_H
#define ROMEO_ROS_DISPLAY_WORLD_MARKERS_H

#include <memory>
#include <string>
#include <vector>

#include <ros/ros.h>

#include "romeo/core/world/world.h"

namespace romeo
{

/// Parameters of the world display.
struct WorldMarkersConfig
{
  WorldConfig world;
  int max_cubes = 300000;       ///< decimate above this many cubes (rviz stays responsive)
  double color_z_min = 0.0;     ///< m: colour ramp from blue at color_z_min...
  double color_z_max = 8.0;     ///< ...to red at color_z_max
  /// RGB (each 0..1) of cubes centred below color_z_min (the ground), so that the ramp shows what
  /// stands on it; empty: the ramp's blue, as everything else below color_z_min.
  std::vector<double> ground_color = { 0.22, 0.23, 0.25 };
  std::string frame_id = "map";
};

/// Reads and validates the parameters (private node handle).
WorldMarkersConfig readWorldMarkersConfig(const ros::NodeHandle& private_nh);

/// Publishes the markers once, latched.
class WorldMarkers
{
public:
  WorldMarkers(ros::NodeHandle nh, const WorldMarkersConfig& config, std::shared_ptr<const World> world,
               const std::string& log_name);

private:
  ros::Publisher pub_;
};

}  // namespace romeo

#endif  // ROMEO_ROS_DISPLAY_WORLD_MARKERS_H
