// One World per process (i.e. per nodelet manager) for each file and caster configuration: every
// caster in the manager shares it read-only instead of loading its own copy.
#ifndef ROMEO_CORE_WORLD_WORLD_CACHE_H
#define ROMEO_CORE_WORLD_WORLD_CACHE_H

#include <memory>

#include "romeo/core/world/world.h"

namespace romeo
{

/// Returns the World for config, loading it on first use; later callers get the same instance while
/// anyone still holds it. Thread-safe. Throws ConfigError / WorldError like World's constructor
/// (a failed load is not cached, so a fixed file loads on the next try).
std::shared_ptr<const World> acquireWorld(const WorldConfig& config);

}  // namespace romeo

#endif  // ROMEO_CORE_WORLD_WORLD_CACHE_H
