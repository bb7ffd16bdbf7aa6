// The worlds of one manager: one World per file and caster configuration, shared read-only by every
// caster of the manager instead of each loading its own copy. Owned by the ManagerContext.
#ifndef ROMEO_CORE_WORLD_WORLD_CACHE_H
#define ROMEO_CORE_WORLD_WORLD_CACHE_H

#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "romeo/core/world/world.h"

namespace romeo
{

/// Thread-safe.
class WorldCache
{
public:
  /// The World for config, loaded on first use; later callers get the same instance while anyone still
  /// holds it. Throws ConfigError / WorldError like World's constructor (a failed load is not cached, so
  /// a fixed file loads on the next try).
  std::shared_ptr<const World> acquire(const WorldConfig& config);

private:
  std::mutex mutex_;  ///< held while loading: a second caster asking for the same world waits
  std::map<std::string, std::weak_ptr<const World>> worlds_;
};

}  // namespace romeo

#endif  // ROMEO_CORE_WORLD_WORLD_CACHE_H
