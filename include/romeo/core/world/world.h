// The simulated world: an OctoMap OcTree loaded once and shared read-only by every caster.
// Frames: the OcTree's frame is the world frame (ROMEO: ENU, metres).
#ifndef ROMEO_CORE_WORLD_WORLD_H
#define ROMEO_CORE_WORLD_WORLD_H

#include <memory>
#include <stdexcept>
#include <string>

#include "romeo/core/world/ray_caster.h"

namespace octomap
{
class OcTree;
}

namespace romeo
{

/// A world file that cannot be used; what() is "world file '<path>': <reason>".
class WorldError : public std::runtime_error
{
public:
  WorldError(const std::string& path, const std::string& reason);
  /// The file as given by the caller.
  const std::string& path() const { return path_; }
  /// Why it was rejected, e.g. "cannot open (No such file or directory)".
  const std::string& reason() const { return reason_; }

private:
  std::string path_;
  std::string reason_;
};

/// Loads an OctoMap file as an OcTree. Both formats are recognised by their header line, not by
/// the file name: binary `.bt` ("# Octomap OcTree binary file") and full `.ot` ("# Octomap OcTree
/// file", which must hold an OcTree, not e.g. a ColorOcTree). The data is checked for structure
/// (node codes, depth, node count, truncation) before octomap parses it.
/// Throws WorldError naming the file and the reason.
std::shared_ptr<const octomap::OcTree> loadOcTree(const std::string& path);

/// As loadOcTree(), from the file's bytes; `name` is used in error messages.
std::shared_ptr<const octomap::OcTree> parseOcTree(const std::string& bytes, const std::string& name);

/// Configuration of a World.
struct WorldConfig
{
  /// OctoMap file (.bt or .ot).
  std::string path;
  /// Grid and unknown-space policy of the world's caster.
  RayCasterConfig caster;

  /// Throws ConfigError naming the offending field ("world", "unknown_space", ...).
  void validate() const;
};

/// An immutable world: the OcTree and the ray caster built from it. Share one instance (through
/// std::shared_ptr<const World>) between every sensor that needs it; all methods are const and
/// thread-safe.
class World
{
public:
  /// Loads config.path and builds the caster. Throws ConfigError or WorldError.
  explicit World(const WorldConfig& config);
  /// Wraps an OcTree already in memory (e.g. built from a Scene).
  World(std::shared_ptr<const octomap::OcTree> tree, const RayCasterConfig& caster_config);

  /// The file it came from (empty for in-memory trees).
  const std::string& path() const { return path_; }
  /// The OcTree (world frame, metres).
  const std::shared_ptr<const octomap::OcTree>& tree() const { return tree_; }
  /// The exact caster over the tree.
  const RayCaster& caster() const { return caster_; }

private:
  std::string path_;
  std::shared_ptr<const octomap::OcTree> tree_;
  RayCaster caster_;
};

}  // namespace romeo

#endif  // ROMEO_CORE_WORLD_WORLD_H
