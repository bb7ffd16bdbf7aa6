// Input parsing for the map tools (yaml-cpp and libpng live here, never in romeo_core):
// scene YAML -> romeo::Scene, map_server YAML + PGM/PNG -> romeo::GreyImage + OccupancyMapConfig.
#ifndef ROMEO_TOOLS_MAP_INPUT_H
#define ROMEO_TOOLS_MAP_INPUT_H

#include <iosfwd>
#include <stdexcept>
#include <string>

#include "romeo/core/world/occupancy_map.h"
#include "romeo/core/world/scene.h"

namespace octomap
{
class OcTree;
}

namespace romeo
{
namespace tools
{

/// A problem with an input file; what() is "<file>: <what is wrong>" (naming the key if any).
class InputError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

/// Reads a scene description (format documented in maps/README.md). Unknown keys are errors, so
/// typos do not pass silently. Each primitive may carry `repeat: {count: N, step: [dx, dy(, dz)]}`.
/// Throws InputError; the returned scene is not yet validated (Scene::validate() names fields with
/// their YAML list index, e.g. "boxes[3].size").
Scene loadSceneYaml(const std::string& path);

/// A map_server map: the image and the extrusion parameters read from its YAML.
struct OccupancyMapInput
{
  std::string image_path;  ///< resolved against the YAML's directory
  GreyImage image;
  OccupancyMapConfig config;
};

/// Reads a map_server YAML (image, resolution, origin, occupied_thresh, free_thresh, negate,
/// optional mode 'trinary' or 'scale') and its image. Throws InputError.
OccupancyMapInput loadOccupancyMapYaml(const std::string& path);

/// Writes `tree` as an OctoMap binary (.bt) file (converted to maximum likelihood and pruned, as
/// octomap's writeBinary does). Throws InputError "<path>: cannot write (...)".
void writeBinaryTree(octomap::OcTree& tree, const std::string& path);
/// As above, to a stream (same bytes).
void writeBinaryTree(octomap::OcTree& tree, std::ostream& out);

/// Reads a PGM (P2 or P5, any maxval, scaled to 8 bits) or PNG image (colour averaged to grey,
/// alpha ignored, like map_server). Throws InputError naming the file.
GreyImage loadGreyImage(const std::string& path);

}  // namespace tools
}  // namespace romeo

#endif  // ROMEO_TOOLS_MAP_INPUT_H
