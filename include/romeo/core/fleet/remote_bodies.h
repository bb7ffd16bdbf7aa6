// The vehicles of a fleet's other managers in this manager's FleetRegistry: their states as the other
// managers report them (FleetLockstep on simulated time, FleetShare on wall time) become bodies here, so
// that this manager's lasers and sonars see them as local vehicles. Not thread-safe: one thread (the clock's,
// or the share's queue) owns it. World frame `map`, seconds.
#ifndef ROMEO_CORE_FLEET_REMOTE_BODIES_H
#define ROMEO_CORE_FLEET_REMOTE_BODIES_H

#include <map>
#include <vector>

#include "romeo/core/fleet/fleet_registry.h"

namespace romeo
{

class RemoteBodies
{
public:
  /// fleet: this manager's registry (it outlives this).
  explicit RemoteBodies(FleetRegistry& fleet) : fleet_(fleet) {}
  /// Takes the bodies out of the registry again.
  ~RemoteBodies();
  RemoteBodies(const RemoteBodies&) = delete;
  RemoteBodies& operator=(const RemoteBodies&) = delete;

  /// Adds each owner not seen yet (with its box) and posts each state newer than the one it has.
  void take(const std::vector<OwnedState>& states);
  /// Takes every body out of the registry (a reset: the new run's reports add them again).
  void clear();
  /// True for a vehicle another manager reported.
  bool has(int owner) const { return remote_.count(owner) != 0; }

private:
  struct Remote
  {
    int handle;     ///< in the registry
    double last_t;  ///< s, the latest state posted
  };
  FleetRegistry& fleet_;
  std::map<int, Remote> remote_;  ///< by robot id
};

}  // namespace romeo

#endif  // ROMEO_CORE_FLEET_REMOTE_BODIES_H
