// The rounds of a fleet's lockstep over several managers: a step at time t is complete once every manager
// of the fleet has reported it (its vehicles stepped to t, its consumers within the lag), and a robot id
// belongs to one manager only. The clock of a split fleet (ros/sim/fleet_lockstep.h) feeds the managers'
// reports in and advances a step when it is complete. ROS-free; times are seconds of simulated time.
#ifndef ROMEO_CORE_TIME_LOCKSTEP_ROUNDS_H
#define ROMEO_CORE_TIME_LOCKSTEP_ROUNDS_H

#include <map>
#include <set>
#include <string>
#include <vector>

namespace romeo
{

/// Not thread-safe (the caller holds its lock).
class LockstepRounds
{
public:
  /// Throws ConfigError("managers") for an empty list or a name given twice (what a configuration that
  /// lists the managers must pass).
  static void checkManagers(const std::vector<std::string>& managers);
  /// managers: the node names of the fleet's managers, the clock's first; checked by checkManagers.
  explicit LockstepRounds(std::vector<std::string> managers);

  /// A manager reports t with the robot ids of its vehicles. Returns "" if accepted, or why not: a
  /// manager outside the fleet, or a robot id another manager has reported too (both named).
  std::string report(const std::string& manager, double t, const std::vector<int>& ids);
  /// Every manager has reported t.
  bool complete(double t) const;
  /// The managers that have not reported t, in the fleet's order.
  std::vector<std::string> missing(double t) const;
  /// Forgets the rounds up to t.
  void drop(double t);

  const std::vector<std::string>& managers() const { return managers_; }

private:
  std::vector<std::string> managers_;
  std::map<double, std::set<std::string>> reported_;  ///< by time
  std::map<int, std::string> owner_of_;               ///< robot id -> manager
};

}  // namespace romeo

#endif  // ROMEO_CORE_TIME_LOCKSTEP_ROUNDS_H
