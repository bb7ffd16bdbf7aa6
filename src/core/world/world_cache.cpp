#include "romeo/core/world/world_cache.h"

#include <map>
#include <mutex>
#include <string>

namespace romeo
{

std::shared_ptr<const World> acquireWorld(const WorldConfig& config)
{
  static std::mutex mutex;
  static std::map<std::string, std::weak_ptr<const World>> cache;
  const std::string key = config.path + '\n' + toString(config.caster.unknown_space) + '\n' +
                          std::to_string(config.caster.max_grid_mib);
  // Held while loading: a second caster asking for the same world waits instead of loading it twice.
  std::lock_guard<std::mutex> lock(mutex);
  if (std::shared_ptr<const World> w = cache[key].lock())
    return w;
  auto w = std::make_shared<const World>(config);
  cache[key] = w;
  return w;
}

}  // namespace romeo
