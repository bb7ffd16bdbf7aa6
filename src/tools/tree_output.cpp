#include <cerrno>
#include <cstring>
#include <fstream>

#include <octomap/OcTree.h>

#include "map_input.h"

namespace romeo
{
namespace tools
{

void writeBinaryTree(octomap::OcTree& tree, std::ostream& out)
{
  // The same bytes as octomap's writeBinary(), whose debug build also prints " done." on stderr.
  tree.toMaxLikelihood();
  tree.prune();
  out << "# Octomap OcTree binary file\n# (feel free to add / change comments, but leave the first line as it "
         "is!)\n#\n";
  out << "id " << tree.getTreeType() << "\n";
  out << "size " << tree.size() << "\n";
  out << "res " << tree.getResolution() << "\n";
  out << "data\n";
  tree.writeBinaryData(out);
}

void writeBinaryTree(octomap::OcTree& tree, const std::string& path)
{
  // Opened here rather than by octomap so that a failure yields our one error line with errno.
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out)
    throw InputError(path + ": cannot write (" + std::strerror(errno) + ")");
  writeBinaryTree(tree, out);
  out.close();
  if (!out)
    throw InputError(path + ": cannot write (" + std::strerror(errno) + ")");
}

}  // namespace tools
}  // namespace romeo
