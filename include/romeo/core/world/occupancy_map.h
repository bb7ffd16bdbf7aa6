// Extrusion of a 2-D occupancy map (map_server conventions) into a 3-D OcTree.
// Frames: the map's origin is the world pose (x, y, yaw) of the lower-left corner of the image's
// lower-left pixel, as in map_server's YAML; metres and radians; z up.
#ifndef ROMEO_CORE_WORLD_OCCUPANCY_MAP_H
#define ROMEO_CORE_WORLD_OCCUPANCY_MAP_H

#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Core>

namespace octomap
{
class OcTree;
}

namespace romeo
{

/// An 8-bit grey image, row-major, row 0 at the top (as stored in PGM/PNG files).
struct GreyImage
{
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;  ///< width * height values

  std::uint8_t at(int col, int row) const { return pixels[static_cast<std::size_t>(row) * width + col]; }
};

/// How a cell of the 2-D map is classified.
enum class CellState
{
  Free,
  Occupied,
  Unknown
};

/// Parameters of the extrusion (the map_server YAML fields plus the 3-D ones).
struct OccupancyMapConfig
{
  double resolution = 0.05;                       ///< m per pixel; also the OcTree's voxel size
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  ///< (x m, y m, yaw rad) of the lower-left pixel corner
  double occupied_thresh = 0.65;                  ///< occupancy probability above which a cell is occupied
  double free_thresh = 0.196;                     ///< occupancy probability below which a cell is free
  bool negate = false;                            ///< swap the meaning of black and white
  double z_min = 0.0;                             ///< bottom of the extruded obstacles (m)
  double height = 2.0;                            ///< extrusion height (m): voxel centres in [z_min, z_min + height]
  bool store_free = false;  ///< also store free cells as free voxels (matters for UnknownSpace::Occupied)

  /// Throws ConfigError naming the field ("resolution", "occupied_thresh", "height", ...).
  void validate() const;
};

/// map_server's trinary rule: p = (255 - v) / 255 (p = v / 255 when negate); p > occupied_thresh
/// is occupied, p < free_thresh is free, anything else unknown.
CellState classifyPixel(std::uint8_t value, const OccupancyMapConfig& config);

/// Builds a pruned OcTree with occupied cells extruded over [z_min, z_min + height]. Voxels are
/// sampled at their centres (nearest pixel), so a yawed or off-grid origin resamples the map.
/// Throws ConfigError for a bad config or an empty image.
std::unique_ptr<octomap::OcTree> extrudeOccupancyMap(const GreyImage& image, const OccupancyMapConfig& config);

}  // namespace romeo

#endif  // ROMEO_CORE_WORLD_OCCUPANCY_MAP_H
