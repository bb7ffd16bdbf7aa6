#include "romeo/core/control/reset_hooks.h"

#include <exception>

namespace romeo
{

int ResetHooks::add(const std::string& name, Rebuild rebuild)
{
  std::lock_guard<std::mutex> lock(mutex_);
  const int id = next_id_++;
  hooks_.emplace(id, Hook{ name, std::move(rebuild) });
  return id;
}

void ResetHooks::remove(int id)
{
  std::lock_guard<std::mutex> lock(mutex_);
  hooks_.erase(id);
}

std::vector<std::string> ResetHooks::resetAll(const std::optional<std::uint64_t>& seed)
{
  std::lock_guard<std::mutex> lock(mutex_);
  if (seed)
    seed_ = seed;
  std::vector<std::string> failed;
  for (auto& kv : hooks_)
  {
    try
    {
      kv.second.rebuild(seed_);
    }
    catch (const std::exception& e)
    {
      failed.push_back(kv.second.name + ": " + e.what());
    }
  }
  return failed;
}

std::optional<std::uint64_t> ResetHooks::seed() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return seed_;
}

std::size_t ResetHooks::size() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return hooks_.size();
}

}  // namespace romeo
