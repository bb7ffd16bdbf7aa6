#include "romeo/ros/display/world_markers.h"

#include <algorithm>

#include <octomap/OcTree.h>
#include <visualization_msgs/MarkerArray.h>

#include "romeo/core/common/config_check.h"
#include "romeo/core/world/world_voxels.h"
#include "romeo/ros/common/params.h"
#include "romeo/ros/sim/world_params.h"

namespace romeo
{
namespace
{
// Blue (low) -> cyan -> green -> yellow -> red (high): the usual height ramp of octomap displays.
std_msgs::ColorRGBA heightColor(double z, double z_min, double z_max)
{
  const double t = std::clamp((z - z_min) / (z_max - z_min), 0.0, 1.0) * 4.0;
  const int seg = std::min(3, static_cast<int>(t));
  const double f = t - seg;
  std_msgs::ColorRGBA c;
  c.a = 1.0f;
  const double rgb[5][3] = { { 0, 0, 1 }, { 0, 1, 1 }, { 0, 1, 0 }, { 1, 1, 0 }, { 1, 0, 0 } };
  c.r = static_cast<float>(rgb[seg][0] + f * (rgb[seg + 1][0] - rgb[seg][0]));
  c.g = static_cast<float>(rgb[seg][1] + f * (rgb[seg + 1][1] - rgb[seg][1]));
  c.b = static_cast<float>(rgb[seg][2] + f * (rgb[seg + 1][2] - rgb[seg][2]));
  return c;
}

std_msgs::ColorRGBA flatColor(const std::vector<double>& rgb)
{
  std_msgs::ColorRGBA c;
  c.r = static_cast<float>(rgb[0]);
  c.g = static_cast<float>(rgb[1]);
  c.b = static_cast<float>(rgb[2]);
  c.a = 1.0f;
  return c;
}
}  // namespace

WorldMarkersConfig readWorldMarkersConfig(const ros::NodeHandle& pnh)
{
  WorldMarkersConfig c;
  readParam(pnh, "max_cubes", c.max_cubes);
  readParam(pnh, "color_z_min", c.color_z_min);
  readParam(pnh, "color_z_max", c.color_z_max);
  readParam(pnh, "frame_id", c.frame_id);
  readParam(pnh, "ground_color", c.ground_color);
  if (!c.ground_color.empty() && c.ground_color.size() != 3)
    throw ConfigError("ground_color", "must be [r, g, b] (each 0..1) or []");
  for (double v : c.ground_color)
    requireInRange("ground_color", v, 0.0, 1.0);
  if (c.max_cubes < 1)
    throw ConfigError("max_cubes", "must be >= 1");
  requireFinite("color_z_min", c.color_z_min);
  requireFinite("color_z_max", c.color_z_max);
  if (!(c.color_z_max > c.color_z_min))
    throw ConfigError("color_z_max", "must be greater than color_z_min");
  requireNonEmpty("frame_id", c.frame_id);
  c.world = readWorldConfig(pnh);
  return c;
}

WorldMarkers::WorldMarkers(ros::NodeHandle nh, const WorldMarkersConfig& config, std::shared_ptr<const World> world,
                           const std::string& log_name)
{
  unsigned depth = 0;
  const std::vector<CubeGroup> groups = occupiedCubes(*world->tree(), config.max_cubes, &depth);
  visualization_msgs::MarkerArray::Ptr array(new visualization_msgs::MarkerArray);
  std::size_t total = 0;
  for (std::size_t g = 0; g < groups.size(); ++g)
  {
    visualization_msgs::Marker m;
    m.header.frame_id = config.frame_id;
    m.header.stamp = ros::Time(0);
    m.ns = "world";
    m.id = static_cast<int>(g);
    m.type = visualization_msgs::Marker::CUBE_LIST;
    m.action = visualization_msgs::Marker::ADD;
    m.pose.orientation.w = 1.0;
    m.scale.x = m.scale.y = m.scale.z = groups[g].size;
    m.points.reserve(groups[g].centers.size());
    m.colors.reserve(groups[g].centers.size());
    for (const Eigen::Vector3d& c : groups[g].centers)
    {
      geometry_msgs::Point p;
      p.x = c.x();
      p.y = c.y();
      p.z = c.z();
      m.points.push_back(p);
      m.colors.push_back(c.z() < config.color_z_min && !config.ground_color.empty()
                             ? flatColor(config.ground_color)
                             : heightColor(c.z(), config.color_z_min, config.color_z_max));
    }
    total += m.points.size();
    array->markers.push_back(std::move(m));
  }
  pub_ = nh.advertise<visualization_msgs::MarkerArray>("world_markers", 1, true);
  pub_.publish(array);
  ROS_INFO("[%s] world '%s': %zu cubes in %zu sizes (tree depth %u of %u)", log_name.c_str(),
           world->path().c_str(), total, groups.size(), depth, world->tree()->getTreeDepth());
}

}  // namespace romeo
