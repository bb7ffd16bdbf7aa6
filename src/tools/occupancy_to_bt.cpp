// occupancy_to_bt <map.yaml> <out.bt> [--height H]: extrudes a map_server occupancy map (PGM/PNG +
// YAML) into an OctoMap binary file; occupied cells become columns from z = 0 to H (default 2 m).
// Exit codes: 0 ok, 1 bad input or unwritable output (one error line), 2 usage.
#include <cstdlib>
#include <iostream>

#include <octomap/OcTree.h>

#include "map_input.h"
#include "romeo/core/common/config_check.h"
#include "romeo/core/world/occupancy_map.h"

namespace
{
int usage(const std::string& why)
{
  if (!why.empty())
    std::cerr << "occupancy_to_bt: " << why << "\n";
  std::cerr << "usage: occupancy_to_bt <map.yaml> <out.bt> [--height H]\n"
               "  Extrudes a map_server map (image, resolution, origin, occupied_thresh, free_thresh,\n"
               "  negate) into an OctoMap .bt; occupied cells span z = 0 .. H metres (default 2).\n";
  return 2;
}
}  // namespace

int main(int argc, char** argv)
{
  std::string files[2];
  int nfiles = 0;
  double height = 2.0;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "--height")
    {
      if (i + 1 >= argc)
        return usage("--height needs a value");
      char* end = nullptr;
      height = std::strtod(argv[++i], &end);
      if (end == argv[i] || *end != '\0')
        return usage("--height: '" + std::string(argv[i]) + "' is not a number");
    }
    else if (a.rfind("-", 0) == 0 && a.size() > 1)
      return usage("unknown option " + a);
    else if (nfiles < 2)
      files[nfiles++] = a;
    else
      return usage("too many arguments");
  }
  if (nfiles != 2)
    return usage("");
  try
  {
    romeo::tools::OccupancyMapInput map = romeo::tools::loadOccupancyMapYaml(files[0]);
    map.config.height = height;
    std::unique_ptr<octomap::OcTree> tree;
    try
    {
      tree = romeo::extrudeOccupancyMap(map.image, map.config);
    }
    catch (const romeo::ConfigError& e)
    {
      throw romeo::tools::InputError(files[0] + ": " + e.what());
    }
    romeo::tools::writeBinaryTree(*tree, files[1]);
    std::cout << "occupancy_to_bt: wrote " << files[1] << ": " << map.image.width << "x" << map.image.height
              << " map, " << tree->size() << " nodes, resolution " << tree->getResolution() << " m, height "
              << height << " m\n";
    return 0;
  }
  catch (const std::exception& e)
  {
    std::cerr << "occupancy_to_bt: error: " << e.what() << "\n";
    return 1;
  }
}
