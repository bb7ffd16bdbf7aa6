#include "romeo/core/world/world_cache.h"

namespace romeo
{

std::shared_ptr<const World> WorldCache::acquire(const WorldConfig& config)
{
  const std::string key = config.path + '\n' + toString(config.caster.unknown_space) + '\n' +
                          std::to_string(config.caster.max_grid_mib);
  std::lock_guard<std::mutex> lock(mutex_);
  if (std::shared_ptr<const World> w = worlds_[key].lock())
    return w;
  auto w = std::make_shared<const World>(config);
  worlds_[key] = w;
  return w;
}

}  // namespace romeo
