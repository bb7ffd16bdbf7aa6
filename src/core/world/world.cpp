// World loading. Files are read whole and their structure checked here before octomap parses them,
// because octomap's readers report problems only on stderr, and on a truncated or corrupt binary
// stream they keep reading garbage (the binary node reader has no depth limit).
#include "romeo/core/world/world.h"

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <sys/stat.h>

#include <octomap/OcTree.h>

#include "romeo/core/common/config_check.h"

namespace romeo
{
namespace
{
const char kBinaryHeader[] = "# Octomap OcTree binary file";
const char kFullHeader[] = "# Octomap OcTree file";
constexpr unsigned kTreeDepth = 16;

bool startsWith(const std::string& s, const char* prefix)
{
  return s.compare(0, std::strlen(prefix), prefix) == 0;
}

struct Header
{
  std::string id;
  double resolution = 0.0;
  unsigned long size = 0;
  std::size_t data_offset = 0;
};

// Mirrors octomap's AbstractOcTree::readHeader (token based, '#' comments, ends at "data").
Header parseHeader(const std::string& bytes, std::size_t start, const std::string& name)
{
  // The header is text and short; the binary data after it is never parsed here.
  std::istringstream s(bytes.substr(start, std::min<std::size_t>(bytes.size() - start, 1 << 16)));
  Header h;
  bool have_res = false;
  std::string token;
  while (s >> token)
  {
    if (token == "data")
    {
      s.ignore(std::numeric_limits<std::streamsize>::max(), '\n');
      if (!s || s.eof())
        throw WorldError(name, "header ends without data (truncated file?)");
      h.data_offset = start + static_cast<std::size_t>(s.tellg());
      if (h.id.empty())
        throw WorldError(name, "header has no 'id' line");
      if (!have_res || !(h.resolution > 0.0) || !std::isfinite(h.resolution))
        throw WorldError(name, "header has no valid 'res' (resolution) line");
      if (h.id == "1")  // octomap's deprecated id for OcTree
        h.id = "OcTree";
      return h;
    }
    if (token[0] == '#')
      s.ignore(std::numeric_limits<std::streamsize>::max(), '\n');
    else if (token == "id")
      s >> h.id;
    else if (token == "res")
      have_res = static_cast<bool>(s >> h.resolution);
    else if (token == "size")
    {
      if (!(s >> h.size))
        throw WorldError(name, "header 'size' is not a number");
    }
    else
      s.ignore(std::numeric_limits<std::streamsize>::max(), '\n');  // unknown keywords are skipped, as octomap does
  }
  throw WorldError(name, "header has no 'data' line (truncated or not an OctoMap file)");
}

// Walks the binary (.bt) encoding: per inner node two bytes of 2-bit child codes (01 occupied
// leaf, 10 free leaf, 11 inner node, 00 none), then the inner children's records in order.
// Returns the number of nodes, or throws on truncation / impossible depth.
class BinaryChecker
{
public:
  BinaryChecker(const std::string& bytes, std::size_t pos, const std::string& name)
    : bytes_(bytes), pos_(pos), name_(name)
  {
  }
  unsigned long run()
  {
    nodes_ = 1;  // the root
    node(0);
    return nodes_;
  }
  std::size_t end() const { return pos_; }

private:
  void node(unsigned depth)
  {
    if (pos_ + 2 > bytes_.size())
      throw WorldError(name_, "truncated tree data");
    const unsigned char lo = static_cast<unsigned char>(bytes_[pos_]);
    const unsigned char hi = static_cast<unsigned char>(bytes_[pos_ + 1]);
    pos_ += 2;
    bool inner[8];
    for (unsigned i = 0; i < 8; ++i)
    {
      const unsigned code = ((i < 4 ? lo : hi) >> (2 * (i % 4))) & 3u;
      inner[i] = code == 3u;
      nodes_ += code != 0u;
    }
    for (unsigned i = 0; i < 8; ++i)
      if (inner[i])
      {
        if (depth + 1 >= kTreeDepth)
          throw WorldError(name_, "corrupt tree data (inner node at leaf depth)");
        node(depth + 1);
      }
  }
  const std::string& bytes_;
  std::size_t pos_;
  const std::string& name_;
  unsigned long nodes_ = 0;
};

// Walks the full (.ot) encoding of an OcTree: per node a 4-byte float log-odds and one byte
// of child flags, children following depth-first.
class FullChecker
{
public:
  FullChecker(const std::string& bytes, std::size_t pos, const std::string& name)
    : bytes_(bytes), pos_(pos), name_(name)
  {
  }
  unsigned long run()
  {
    node(0);
    return nodes_;
  }
  std::size_t end() const { return pos_; }

private:
  void node(unsigned depth)
  {
    if (pos_ + sizeof(float) + 1 > bytes_.size())
      throw WorldError(name_, "truncated tree data");
    float value;
    std::memcpy(&value, bytes_.data() + pos_, sizeof(float));
    if (!std::isfinite(value))
      throw WorldError(name_, "corrupt tree data (non-finite log-odds)");
    const unsigned char children = static_cast<unsigned char>(bytes_[pos_ + sizeof(float)]);
    pos_ += sizeof(float) + 1;
    ++nodes_;
    if (children != 0 && depth >= kTreeDepth)
      throw WorldError(name_, "corrupt tree data (children below leaf depth)");
    for (unsigned i = 0; i < 8; ++i)
      if (children & (1u << i))
        node(depth + 1);
  }
  const std::string& bytes_;
  std::size_t pos_;
  const std::string& name_;
  unsigned long nodes_ = 0;
};

template <class Checker>
void checkData(const std::string& bytes, const Header& h, const std::string& name)
{
  if (h.size == 0)
    return;  // octomap reads no data for an empty tree
  Checker checker(bytes, h.data_offset, name);
  const unsigned long nodes = checker.run();
  if (nodes != h.size)
    throw WorldError(name, "corrupt tree data (header says " + std::to_string(h.size) + " nodes, data holds " +
                               std::to_string(nodes) + ")");
  if (checker.end() != bytes.size())
    throw WorldError(name, "corrupt file (" + std::to_string(bytes.size() - checker.end()) +
                               " unexpected bytes after the tree data)");
}
}  // namespace

WorldError::WorldError(const std::string& path, const std::string& reason)
  : std::runtime_error("world file '" + path + "': " + reason), path_(path), reason_(reason)
{
}

std::shared_ptr<const octomap::OcTree> parseOcTree(const std::string& bytes, const std::string& name)
{
  if (bytes.empty())
    throw WorldError(name, "empty file, not an OctoMap file");
  const std::size_t eol = bytes.find('\n');
  const std::string first = bytes.substr(0, std::min(eol, std::size_t(200)));
  const bool binary = startsWith(first, kBinaryHeader);
  if (!binary && !startsWith(first, kFullHeader))
  {
    std::int32_t legacy = 0;
    if (bytes.size() >= sizeof(legacy))
      std::memcpy(&legacy, bytes.data(), sizeof(legacy));
    if (legacy == 3)
      throw WorldError(name, "old-format OctoMap binary file; convert it with octomap's convert_octree");
    throw WorldError(name, "not an OctoMap file (first line is neither '" + std::string(kBinaryHeader) + "' nor '" +
                               kFullHeader + "')");
  }
  if (eol == std::string::npos)
    throw WorldError(name, "truncated file (header only)");
  const Header h = parseHeader(bytes, eol + 1, name);
  // A .bt stores only occupancy bits, which every occupancy tree type writes the same way; a .ot
  // stores each type's own node payload, so only an OcTree can be read as one.
  if (!binary && h.id != "OcTree")
    throw WorldError(name, "is an .ot of type " + h.id + ", expected OcTree");
  if (binary)
    checkData<BinaryChecker>(bytes, h, name);
  else
    checkData<FullChecker>(bytes, h, name);

  auto tree = std::make_shared<octomap::OcTree>(h.resolution);
  if (h.size > 0)
  {
    std::istringstream data(bytes.substr(h.data_offset));
    if (binary)
      tree->readBinaryData(data);
    else
      tree->readData(data);
    if (!data || tree->size() != h.size)
      throw WorldError(name, "octomap could not read the tree data");
  }
  return tree;
}

std::shared_ptr<const octomap::OcTree> loadOcTree(const std::string& path)
{
  if (path.empty())
    throw WorldError(path, "no file name given");
  struct stat st;
  if (::stat(path.c_str(), &st) != 0)
    throw WorldError(path, std::string("cannot open (") + std::strerror(errno) + ")");
  if (S_ISDIR(st.st_mode))
    throw WorldError(path, "cannot open (Is a directory)");
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw WorldError(path, std::string("cannot open (") + std::strerror(errno) + ")");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad())
    throw WorldError(path, std::string("read error (") + std::strerror(errno) + ")");
  return parseOcTree(buffer.str(), path);
}

void WorldConfig::validate() const
{
  requireNonEmpty("world", path);
  caster.validate();
}

namespace
{
std::shared_ptr<const octomap::OcTree> loadChecked(const WorldConfig& config)
{
  config.validate();
  return loadOcTree(config.path);
}
}  // namespace

World::World(const WorldConfig& config)
  : path_(config.path), tree_(loadChecked(config)), caster_(*tree_, config.caster)
{
}

World::World(std::shared_ptr<const octomap::OcTree> tree, const RayCasterConfig& caster_config)
  : tree_(tree ? std::move(tree) : throw ConfigError("tree", "must not be null")), caster_(*tree_, caster_config)
{
}

}  // namespace romeo
