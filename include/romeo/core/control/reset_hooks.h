// What a reset of the simulation rebuilds (docs/topics.md#run-time-control): every resettable component of a
// manager (each nodelet's ROS-layer object) registers how to build itself anew, exactly as its start built
// it, with a seed in place of the launch's `seed` when the reset gives one. The clock runs them all, in the
// order they registered (the order they were loaded), while nothing of the manager steps. ROS-free.
#ifndef ROMEO_CORE_CONTROL_RESET_HOOKS_H
#define ROMEO_CORE_CONTROL_RESET_HOOKS_H

#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace romeo
{

/// Thread-safe; remove() waits for a reset that is running.
class ResetHooks
{
public:
  /// Builds the component anew (seed: the base seed to use instead of the launch's; none: the launch's);
  /// throws std::exception when it cannot (the old component then stays).
  using Rebuild = std::function<void(const std::optional<std::uint64_t>& seed)>;

  /// Returns the hook's id (for remove()).
  int add(const std::string& name, Rebuild rebuild);
  void remove(int id);
  /// Runs every hook in the order added. seed: the new base seed; none: the one of the last reset that gave
  /// one (or the launch's). Returns the failures, "name: reason", empty when every component was rebuilt.
  std::vector<std::string> resetAll(const std::optional<std::uint64_t>& seed);
  /// The base seed in force: the last one a reset gave (none: the launch's).
  std::optional<std::uint64_t> seed() const;
  std::size_t size() const;

private:
  struct Hook
  {
    std::string name;
    Rebuild rebuild;
  };
  mutable std::mutex mutex_;
  std::map<int, Hook> hooks_;  ///< by id: ids grow, so this is the order added
  int next_id_ = 0;
  std::optional<std::uint64_t> seed_;
};

}  // namespace romeo

#endif  // ROMEO_CORE_CONTROL_RESET_HOOKS_H
