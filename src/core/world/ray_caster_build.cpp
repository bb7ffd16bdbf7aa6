// Construction of the RayCaster's two-level bit grid from an OcTree (see ray_caster.h for the layout).
#include "romeo/core/world/ray_caster.h"

#include <algorithm>
#include <sstream>
#include <string>

#include <octomap/OcTree.h>

#include "romeo/core/common/config_check.h"

namespace romeo
{
namespace
{
constexpr int kSuper = 16;       // voxels per superblock edge
constexpr int kBrick = 4;        // voxels per brick edge
constexpr int kBricksPerSuper = 64;
constexpr int kTreeMaxVal = 32768;  // octomap's key of coordinate 0 for its fixed 16-level trees

// One OcTree leaf as an axis-aligned cube of keys.
struct Leaf
{
  int key[3];  // minimum key (lower corner)
  int size;    // edge in voxels (a power of two)
  bool occupied;
};

std::vector<Leaf> collectLeaves(const octomap::OcTree& tree, bool keep_free)
{
  std::vector<Leaf> leaves;
  const unsigned depth = tree.getTreeDepth();
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it)
  {
    const bool occupied = tree.isNodeOccupied(*it);
    if (!occupied && !keep_free)
      continue;
    // getIndexKey() is the leaf's lower-corner key even for pruned (coarser) leaves.
    const octomap::OcTreeKey k = it.getIndexKey();
    leaves.push_back(Leaf{ { k[0], k[1], k[2] }, 1 << (depth - it.getDepth()), occupied });
  }
  return leaves;
}

std::string mib(double bytes)
{
  std::ostringstream os;
  os.precision(1);
  os << std::fixed << bytes / (1024.0 * 1024.0) << " MiB";
  return os.str();
}
}  // namespace

UnknownSpace parseUnknownSpace(const std::string& param, const std::string& value)
{
  if (value == "free")
    return UnknownSpace::Free;
  if (value == "occupied")
    return UnknownSpace::Occupied;
  throw ConfigError(param, "must be 'free' or 'occupied' (got '" + value + "')");
}

const char* toString(UnknownSpace policy)
{
  return policy == UnknownSpace::Occupied ? "occupied" : "free";
}

void RayCasterConfig::validate() const
{
  if (unknown_space != UnknownSpace::Free && unknown_space != UnknownSpace::Occupied)
    throw ConfigError("unknown_space", "must be 'free' or 'occupied'");
  requirePositive("max_grid_mib", max_grid_mib);
}

RayCaster::RayCaster(const octomap::OcTree& tree, const RayCasterConfig& config) : config_(config)
{
  config_.validate();
  resolution_ = tree.getResolution();
  // octomap stores resolution_factor = 1 / resolution and uses it in coordToKey; so do we, so
  // that start voxels match castRay's bit for bit.
  resolution_factor_ = 1.0 / resolution_;

  const bool unknown_occupied = config_.unknown_space == UnknownSpace::Occupied;
  const std::vector<Leaf> leaves = collectLeaves(tree, unknown_occupied);
  if (leaves.empty())
    return;  // empty grid: every ray leaves it at once (policy decides hit or miss)

  // Bounds: occupied leaves for the free policy (unknown space around them is free anyway); all
  // known leaves for the occupied policy (everything outside them is unknown, i.e. occupied).
  int lo[3] = { 1 << 30, 1 << 30, 1 << 30 };
  int hi[3] = { -(1 << 30), -(1 << 30), -(1 << 30) };
  for (const Leaf& l : leaves)
    for (int a = 0; a < 3; ++a)
    {
      lo[a] = std::min(lo[a], l.key[a]);
      hi[a] = std::max(hi[a], l.key[a] + l.size - 1);
    }
  std::size_t super_count = 1;
  for (int a = 0; a < 3; ++a)
  {
    // Aligning the grid to superblock multiples of the key keeps OcTree leaves of >= 4 voxels
    // brick-aligned, so they fill whole 64-bit words.
    key_min_[a] = lo[a] & ~(kSuper - 1);
    n_[a] = ((hi[a] - key_min_[a] + 1) + kSuper - 1) & ~(kSuper - 1);
    ns_[a] = n_[a] / kSuper;
    grid_min_[a] = (key_min_[a] - kTreeMaxVal) * resolution_;
    super_count *= static_cast<std::size_t>(ns_[a]);
  }

  const double limit = config_.max_grid_mib * 1024.0 * 1024.0;
  const double super_bytes = static_cast<double>(super_count) * (sizeof(std::uint64_t) + sizeof(std::uint32_t) + 0.125);
  if (super_bytes > limit)
    throw ConfigError("max_grid_mib", "the world's bounds need at least " + mib(super_bytes) + " of grid (limit " +
                                          mib(limit) + ")");

  auto superIndex = [this](int sx, int sy, int sz) {
    return static_cast<std::size_t>(sx) +
           static_cast<std::size_t>(ns_[0]) * (static_cast<std::size_t>(sy) + static_cast<std::size_t>(ns_[1]) * sz);
  };

  // Pass 1: which superblocks can hold occupied voxels.
  std::vector<char> used(super_count, unknown_occupied ? 1 : 0);
  if (!unknown_occupied)
    for (const Leaf& l : leaves)
    {
      int s0[3], s1[3];
      for (int a = 0; a < 3; ++a)
      {
        s0[a] = (l.key[a] - key_min_[a]) / kSuper;
        s1[a] = (l.key[a] + l.size - 1 - key_min_[a]) / kSuper;
      }
      for (int z = s0[2]; z <= s1[2]; ++z)
        for (int y = s0[1]; y <= s1[1]; ++y)
          for (int x = s0[0]; x <= s1[0]; ++x)
            used[superIndex(x, y, z)] = 1;
    }
  const std::size_t used_count = static_cast<std::size_t>(std::count(used.begin(), used.end(), 1));
  const double total_bytes = super_bytes + static_cast<double>(used_count) * kBricksPerSuper * sizeof(std::uint64_t);
  if (total_bytes > limit)
    throw ConfigError("max_grid_mib",
                      "the world needs " + mib(total_bytes) + " of grid (limit " + mib(limit) + ")");

  masks_.assign(super_count, 0);
  bases_.assign(super_count, 0);
  bricks_.assign(used_count * kBricksPerSuper, unknown_occupied ? ~std::uint64_t(0) : std::uint64_t(0));
  std::uint32_t next = 0;
  for (std::size_t i = 0; i < super_count; ++i)
    if (used[i])
    {
      bases_[i] = next;
      next += kBricksPerSuper;
    }

  // Pass 2: set occupied leaves (free policy) or clear free leaves (occupied policy; occupied
  // leaves are already set because the grid starts full).
  auto brickAt = [&](int bx, int by, int bz) -> std::uint64_t& {
    return bricks_[bases_[superIndex(bx >> 2, by >> 2, bz >> 2)] + ((bx & 3) | ((by & 3) << 2) | ((bz & 3) << 4))];
  };
  for (const Leaf& l : leaves)
  {
    if (l.occupied == unknown_occupied)
      continue;
    const bool set = l.occupied;
    const int g[3] = { l.key[0] - key_min_[0], l.key[1] - key_min_[1], l.key[2] - key_min_[2] };
    if (l.size >= kBrick)
    {
      const std::uint64_t word = set ? ~std::uint64_t(0) : 0;
      for (int z = g[2] / kBrick; z < (g[2] + l.size) / kBrick; ++z)
        for (int y = g[1] / kBrick; y < (g[1] + l.size) / kBrick; ++y)
          for (int x = g[0] / kBrick; x < (g[0] + l.size) / kBrick; ++x)
            brickAt(x, y, z) = word;
      continue;
    }
    for (int z = g[2]; z < g[2] + l.size; ++z)
      for (int y = g[1]; y < g[1] + l.size; ++y)
        for (int x = g[0]; x < g[0] + l.size; ++x)
        {
          const std::uint64_t bit = std::uint64_t(1) << ((x & 3) | ((y & 3) << 2) | ((z & 3) << 4));
          std::uint64_t& w = brickAt(x >> 2, y >> 2, z >> 2);
          w = set ? (w | bit) : (w & ~bit);
        }
  }

  // Masks, then drop the bricks of superblocks that turned out empty (and compact the rest).
  std::vector<std::uint64_t> compact;
  compact.reserve(bricks_.size());
  super_bits_.assign((super_count + 63) / 64, 0);
  for (std::size_t i = 0; i < super_count; ++i)
  {
    if (!used[i])
      continue;
    std::uint64_t mask = 0;
    for (int b = 0; b < kBricksPerSuper; ++b)
      if (bricks_[bases_[i] + b] != 0)
        mask |= std::uint64_t(1) << b;
    if (mask == 0)
    {
      bases_[i] = 0;
      continue;
    }
    const std::uint32_t base = static_cast<std::uint32_t>(compact.size());
    compact.insert(compact.end(), bricks_.begin() + bases_[i], bricks_.begin() + bases_[i] + kBricksPerSuper);
    masks_[i] = mask;
    bases_[i] = base;
    super_bits_[i / 64] |= std::uint64_t(1) << (i % 64);
  }
  compact.shrink_to_fit();
  bricks_.swap(compact);
}

std::size_t RayCaster::memoryBytes() const
{
  return (super_bits_.capacity() + masks_.capacity() + bricks_.capacity()) * sizeof(std::uint64_t) +
         bases_.capacity() * sizeof(std::uint32_t);
}

std::size_t RayCaster::occupiedVoxelCount() const
{
  std::size_t count = 0;
  for (std::uint64_t w : bricks_)
    count += static_cast<std::size_t>(__builtin_popcountll(w));
  return count;
}

}  // namespace romeo
