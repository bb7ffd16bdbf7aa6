// Exact 3-D ray casting against an OctoMap world (ROS-free core).
//
// Grid: at construction the OcTree is flattened into a two-level bit grid over the map's bounds
// (rounded out to 1.6 m at 0.1 m voxels): 4x4x4-voxel bricks, one 64-bit word each (1 bit per
// voxel), grouped in 16x16x16-voxel superblocks that carry a 64-bit "non-empty brick" mask, plus a
// 1-bit-per-superblock summary. Bricks of empty superblocks are not stored, so memory is 1 bit per
// voxel where the world has structure and ~12 bytes per empty superblock elsewhere (campus: 5.4 MiB
// for 100 m x 100 m x 14 m). This is both the dense bit grid and the sparse block grid of the design.
//
// Traversal: rays are clipped to the grid and traced with a 3-D DDA (Amanatides-Woo) that mirrors
// octomap::OcTree::castRay (start voxel from coordToKey, its tMax/tDelta start values, ties broken
// towards the higher axis) and runs at three levels, so an empty brick or superblock costs one step.
// It hits the same voxel as castRay except where a ray passes within ~1e-10 m of a voxel edge, where
// castRay's own choice is decided by rounding noise.
//
// Frames and units: everything is in the world frame of the OcTree (ROMEO uses ENU), in metres.
#ifndef ROMEO_CORE_WORLD_RAY_CASTER_H
#define ROMEO_CORE_WORLD_RAY_CASTER_H

#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <octomap/OcTreeKey.h>

namespace octomap
{
class OcTree;
}

namespace romeo
{

/// How voxels that the OcTree does not store (unknown space) are treated by the caster.
enum class UnknownSpace
{
  Free,     ///< default: right for maps that store only occupied voxels
  Occupied  ///< for explored maps: anything not known to be free stops a ray
};

/// "free" / "occupied" -> UnknownSpace; throws ConfigError naming `param` otherwise.
UnknownSpace parseUnknownSpace(const std::string& param, const std::string& value);
/// UnknownSpace -> "free" / "occupied".
const char* toString(UnknownSpace policy);

/// Configuration of a RayCaster.
struct RayCasterConfig
{
  /// Policy for voxels the OcTree does not store.
  UnknownSpace unknown_space = UnknownSpace::Free;
  /// Refuse (ConfigError) to build a grid larger than this, in MiB.
  double max_grid_mib = 2048.0;

  /// Throws ConfigError naming the offending field.
  void validate() const;
};

/// Result of one ray.
struct RayHit
{
  /// True when an occupied voxel was entered within max_range.
  bool hit = false;
  /// Metres from the origin to where the ray enters the hit voxel (0 if the origin is inside it);
  /// +infinity when there is no hit.
  double range = std::numeric_limits<double>::infinity();
  /// OcTree key of the hit voxel (valid only when hit).
  octomap::OcTreeKey key;
  /// Centre of the hit voxel, world frame, metres (NaN when there is no hit).
  Eigen::Vector3d voxel_center = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
};

/// Exact, read-only ray caster over an OcTree snapshot; all methods are const and thread-safe.
class RayCaster
{
public:
  /// Longest range the caster handles (m, 2^20): hits farther from the origin are not reported.
  static constexpr double kMaxRange = 1048576.0;

  /// Builds the bit grid from `tree` (the tree is not referenced afterwards).
  /// Throws ConfigError if the config is invalid or the grid would exceed max_grid_mib.
  RayCaster(const octomap::OcTree& tree, const RayCasterConfig& config = RayCasterConfig());

  /// Casts one ray from `origin` (world frame, m) along `unit_dir` up to `max_range` (m).
  /// A hit is reported if the ray enters an occupied voxel at a range <= max_range (castRay instead
  /// compares the voxel's centre with its maxRange). With UnknownSpace::Occupied a ray that starts
  /// outside the map's known bounds hits at range 0, and one that leaves them hits the first voxel
  /// beyond. `unit_dir`
  /// should be unit length; vectors within 1e-6 of unit length are used as given (so that
  /// float-normalised directions trace exactly like octomap's castRay), others are normalised.
  /// A zero direction or max_range == 0 tests only the origin voxel; non-finite inputs or a
  /// negative max_range give no hit.
  RayHit cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& unit_dir, double max_range) const;

  /// As cast() but returns only the range (m): +infinity when there is no hit.
  double castRange(const Eigen::Vector3d& origin, const Eigen::Vector3d& unit_dir, double max_range) const;

  /// Casts `count` rays sharing one origin; writes out[i] for dirs[i].
  void castMany(const Eigen::Vector3d& origin, const Eigen::Vector3d* dirs, std::size_t count, double max_range,
                RayHit* out) const;
  /// Range-only batch: ranges[i] is castRange(origin, dirs[i], max_range).
  void castRanges(const Eigen::Vector3d& origin, const Eigen::Vector3d* dirs, std::size_t count, double max_range,
                  double* ranges) const;
  /// Convenience overload for vectors; resizes `ranges`.
  void castRanges(const Eigen::Vector3d& origin, const std::vector<Eigen::Vector3d>& dirs, double max_range,
                  std::vector<double>& ranges) const;

  /// True if the voxel containing `point` (world frame, m) counts as occupied for the caster
  /// (the unknown-space policy applies outside the grid).
  bool isOccupied(const Eigen::Vector3d& point) const;
  /// True if the voxel with this key counts as occupied.
  bool isOccupied(const octomap::OcTreeKey& key) const;

  /// Voxel edge length (m).
  double resolution() const { return resolution_; }
  /// Lower corner of the grid (world frame, m); the grid covers the map's bounds, rounded out to
  /// whole 16-voxel superblocks.
  Eigen::Vector3d gridMin() const;
  /// Upper corner of the grid (world frame, m).
  Eigen::Vector3d gridMax() const;
  /// Grid size in voxels per axis.
  Eigen::Vector3i gridSize() const { return Eigen::Vector3i(n_[0], n_[1], n_[2]); }
  /// Bytes of heap memory held by the grid.
  std::size_t memoryBytes() const;
  /// Number of voxels the grid marks occupied.
  std::size_t occupiedVoxelCount() const;
  /// The configuration the caster was built with.
  const RayCasterConfig& config() const { return config_; }

private:
  // Traces in grid indices; returns the entry range (>= 0) of the first occupied voxel and its
  // grid index in idx, or a negative value for no hit.
  double trace(const Eigen::Vector3d& origin, const Eigen::Vector3d& unit_dir, double max_range, int idx[3]) const;
  double traceOutside(const Eigen::Vector3d& origin, const double d[3], double max_range, int idx[3]) const;
  double march(const Eigen::Vector3d& origin, const double d[3], double t, double max_range, int idx[3]) const;
  bool voxel(int ix, int iy, int iz) const;
  bool inGrid(int ix, int iy, int iz) const
  {
    return static_cast<unsigned>(ix) < static_cast<unsigned>(n_[0]) &&
           static_cast<unsigned>(iy) < static_cast<unsigned>(n_[1]) &&
           static_cast<unsigned>(iz) < static_cast<unsigned>(n_[2]);
  }
  RayHit makeHit(double t, const int idx[3]) const;

  RayCasterConfig config_;
  double resolution_ = 0.0;
  double resolution_factor_ = 0.0;  // 1 / resolution, as octomap computes it
  int key_min_[3] = { 0, 0, 0 };    // OcTree key of grid voxel (0, 0, 0)
  int n_[3] = { 0, 0, 0 };          // voxels per axis, multiples of 16
  int ns_[3] = { 0, 0, 0 };         // superblocks per axis
  double grid_min_[3] = { 0.0, 0.0, 0.0 };
  std::vector<std::uint64_t> super_bits_;  // bit per superblock: has any occupied voxel
  std::vector<std::uint64_t> masks_;       // per superblock: bit b set if brick b has an occupied voxel
  std::vector<std::uint32_t> bases_;       // per superblock: index of its brick 0 in bricks_
  std::vector<std::uint64_t> bricks_;      // 4x4x4 voxels each, bit (x | y << 2 | z << 4)
};

}  // namespace romeo

#endif  // ROMEO_CORE_WORLD_RAY_CASTER_H
