// map_server YAML + image -> OccupancyMapInput. Unlike scene files, unknown keys are ignored here,
// because map_server ignores them and existing maps often carry extras.
#include <yaml-cpp/yaml.h>

#include "map_input.h"
#include "yaml_reader.h"

namespace romeo
{
namespace tools
{
namespace
{
std::string directoryOf(const std::string& path)
{
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string(".") : path.substr(0, slash == 0 ? 1 : slash);
}
}  // namespace

OccupancyMapInput loadOccupancyMapYaml(const std::string& path)
{
  const YAML::Node root = loadYamlFile(path);
  YamlReader r(path);
  if (!root.IsMap())
    r.fail("", "expected a YAML mapping at the top level");

  OccupancyMapInput in;
  const std::string image = r.text(root, "image", "");
  if (image.empty())
    r.fail("image", "must not be empty");
  const std::size_t slash = path.find_last_of('/');
  in.image_path = image[0] == '/' || slash == std::string::npos ? image : directoryOf(path) + "/" + image;
  in.config.resolution = r.number(root, "resolution", "");
  const Eigen::Vector3d origin = r.vector(root, "origin", "", 3, 3);
  in.config.origin = origin;
  in.config.occupied_thresh = r.number(root, "occupied_thresh", "");
  in.config.free_thresh = r.number(root, "free_thresh", "");
  in.config.negate = r.boolean(root, "negate", "");
  if (root["mode"])
  {
    // Extrusion only needs "occupied or not", which trinary and scale modes decide alike.
    const std::string mode = r.text(root, "mode", "");
    if (mode != "trinary" && mode != "scale")
      r.fail("mode", "'" + mode + "' is not supported (use trinary or scale)");
  }
  in.image = loadGreyImage(in.image_path);
  return in;
}

}  // namespace tools
}  // namespace romeo
