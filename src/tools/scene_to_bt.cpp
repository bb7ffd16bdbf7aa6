// scene_to_bt <scene.yaml> <out.bt>: voxelises a scene description into an OctoMap binary file.
// Exit codes: 0 ok, 1 bad input or unwritable output (one error line), 2 usage.
#include <iostream>

#include <octomap/OcTree.h>

#include "map_input.h"
#include "romeo/core/common/config_check.h"
#include "romeo/core/world/scene.h"

int main(int argc, char** argv)
{
  if (argc != 3 || std::string(argv[1]).rfind("-", 0) == 0)
  {
    std::cerr << "usage: scene_to_bt <scene.yaml> <out.bt>\n"
                 "  Builds an OctoMap .bt world from a YAML scene description (see maps/README.md).\n";
    return 2;
  }
  const std::string in = argv[1], out = argv[2];
  try
  {
    const romeo::Scene scene = romeo::tools::loadSceneYaml(in);
    std::unique_ptr<octomap::OcTree> tree;
    try
    {
      tree = romeo::buildOcTree(scene);
    }
    catch (const romeo::ConfigError& e)
    {
      throw romeo::tools::InputError(in + ": " + e.what());
    }
    romeo::tools::writeBinaryTree(*tree, out);
    double x0, y0, z0, x1, y1, z1;
    tree->getMetricMin(x0, y0, z0);
    tree->getMetricMax(x1, y1, z1);
    std::cout << "scene_to_bt: wrote " << out << ": " << tree->size() << " nodes, " << tree->getNumLeafNodes()
              << " leaves, resolution " << tree->getResolution() << " m, bounds [" << x0 << ", " << y0 << ", " << z0
              << "] .. [" << x1 << ", " << y1 << ", " << z1 << "] m\n";
    return 0;
  }
  catch (const std::exception& e)
  {
    std::cerr << "scene_to_bt: error: " << e.what() << "\n";
    return 1;
  }
}
