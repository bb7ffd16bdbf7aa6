// The lockstep of one fleet over several managers (on one host or many, one ROS master): each manager's
// SimClock steps its own vehicles; once this manager has completed t (vehicles stepped, consumers within
// the lag) it publishes its vehicles' states at t on /fleet_clock/done, and it goes on only when the clock
// (the first of `managers`) publishes /fleet_clock/advance for t, which carries every manager's states at
// t. The others' vehicles enter this manager's FleetRegistry before its sensors cast at t (casts take the
// states strictly before their time), so lasers and sonars see every vehicle of the fleet as one manager
// would. The actors' topic triggers ride along (TriggerRequests): each report carries what its manager heard
// since its last, and every manager triggers the actors of all reports at t. A reset (run control) is the
// clock's release of a hold that tells every manager to start over: each rebuilds its own components, and
// the new run's first round is complete once every manager has reported its start (with what it could not
// rebuild); messages carry their run, so nothing of the old run reaches the new one. ROS messages on the shared
// master, nothing else; each report is repeated until answered, so a manager that connects late loses nothing. Times: seconds of simulated time; timeouts in wall seconds.
#ifndef ROMEO_ROS_SIM_FLEET_LOCKSTEP_H
#define ROMEO_ROS_SIM_FLEET_LOCKSTEP_H

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <ros/callback_queue.h>
#include <ros/ros.h>

#include "romeo/FleetAdvance.h"
#include "romeo/FleetStep.h"
#include "romeo/core/actors/trigger_requests.h"
#include "romeo/core/control/run_control.h"
#include "romeo/core/fleet/fleet_registry.h"
#include "romeo/core/fleet/remote_bodies.h"
#include "romeo/core/time/lockstep_rounds.h"

namespace romeo
{

/// The SimClock parameters of a split fleet.
struct FleetLockstepConfig
{
  std::vector<std::string> managers;  ///< `managers`: node names of the fleet's managers, the clock's first
  double join_timeout = 60.0;         ///< s the clock waits at the start for every manager's first report
  double stall_report = 3.0;          ///< s without a report before the missing manager is named (again)

  void validate() const;
};

class FleetLockstep
{
public:
  /// self: this manager's node name, one of config.managers; fleet: this manager's registry; triggers: its
  /// actors' topic triggers (relayed from now on; null: none). Throws ConfigError if managers does not name
  /// self, std::runtime_error if another clock already advances /fleet_clock on this master.
  FleetLockstep(const FleetLockstepConfig& config, FleetRegistry& fleet, const std::string& self,
                const std::string& log_name, TriggerRequests* triggers = nullptr);
  ~FleetLockstep();
  FleetLockstep(const FleetLockstep&) = delete;
  FleetLockstep& operator=(const FleetLockstep&) = delete;

  bool isClock() const { return self_ == config_.managers.front(); }
  /// This manager has completed t: its own vehicles' states at t go to the clock.
  void done(double t);
  /// Waits until the fleet has completed t (the clock: every manager reported it, then it advances the
  /// fleet); the others' states at t are then in the registry. False if stopped, or if the fleet cannot go
  /// on (a FATAL has said why: a manager that never joined, a robot id in two managers, a second clock).
  /// hold (the clock's): the fleet holds once t is complete (run control), carried in the advance.
  bool advance(double t, const std::atomic<bool>& stop, bool hold = false);
  /// The advance of t just taken says that the fleet holds once t is complete (the others' managers).
  bool holds() const { return holds_; }
  /// The clock, held at t, lets the fleet go on: the advance of t again, with hold false.
  void release(double t);
  /// The other managers, held at t: waits for the clock's release of t. Run: go on; Reset: start over
  /// (resetSeed(), then restarted()); Stop: stopped or failed.
  RunControl::Release waitRelease(double t, const std::atomic<bool>& stop);

  // --- reset (the fleet's clock only, when the run control says Reset at a hold) ---
  /// The clock, held: every manager starts over (seed: the new base seed, none: the one in force). From now
  /// on the fleet's rounds are the new run's: this manager's, once restarted(), and the others' reports.
  void releaseReset(const std::optional<std::uint64_t>& seed);
  /// The other managers, after waitRelease() said Reset: the seed the clock's reset asked for.
  std::optional<std::uint64_t> resetSeed() const;
  /// This manager has rebuilt its components for the new run (problems: what it could not, "" when
  /// everything): its first report says so.
  void restarted(const std::string& problems);
  /// The clock, after the new run's first round: what the other managers could not rebuild ("manager:
  /// problems; ...", "" when everything was).
  std::string othersResetProblems() const;

private:
  void doneCb(const FleetStep::ConstPtr& m);
  void advanceCb(const FleetAdvance::ConstPtr& m);
  void fail(const std::string& why);  ///< call with mutex_ held
  void take(const FleetAdvance& a);   ///< the others' states into the registry (clock thread)
  std::string absent(const std::vector<std::string>& managers) const;
  void restartLocked(std::uint32_t run);  ///< the protocol's state of a new run (call with mutex_ held)
  std::vector<std::string> advancers() const;  ///< the nodes publishing /fleet_clock/advance, but this one

  FleetLockstepConfig config_;
  FleetRegistry& fleet_;
  TriggerRequests* triggers_;
  RemoteBodies remote_;  ///< the other managers' vehicles (clock thread)
  std::string self_, log_name_;
  FleetStep last_done_;        ///< repeated until the fleet advances past it

  mutable std::mutex mutex_;
  std::condition_variable wake_;
  LockstepRounds rounds_;                                   ///< the clock's
  std::map<double, std::map<std::string, FleetStep>> reports_;  ///< the clock's: by time, by manager
  std::map<double, FleetAdvance::ConstPtr> advances_;       ///< received, not yet taken
  FleetAdvance::ConstPtr last_advance_;                     ///< the clock's, repeated until the next
  double advanced_t_ = -1.0;                                ///< the last time the fleet completed
  double released_t_ = -1.0;                                ///< the last hold the clock released
  bool holds_ = false;                                      ///< the advance taken last says hold (clock thread)
  std::string failure_;
  std::uint32_t run_ = 0;                                   ///< the run this manager is in
  std::uint32_t reset_to_ = 0;                              ///< the others': the run a reset release asked for
  std::optional<std::uint64_t> reset_seed_;                 ///< the others': its seed
  std::string reset_problems_;                              ///< this manager's, reported with the run's rounds
  std::string others_problems_;                             ///< the clock's: the others', from the run's first round

  ros::NodeHandle nh_;
  ros::CallbackQueue queue_;  ///< its own, so that the clock thread's waits never hold a worker
  ros::Publisher done_pub_, advance_pub_;
  ros::Subscriber done_sub_, advance_sub_;
  std::unique_ptr<ros::AsyncSpinner> spinner_;
};

}  // namespace romeo

#endif  // ROMEO_ROS_SIM_FLEET_LOCKSTEP_H
