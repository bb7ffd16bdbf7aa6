// Run-time control of a simulated clock that ticks in steps: pause, resume and step N (docs/topics.md#run-time-control).
// ROS-free. Ticks are counted (tick k is the clock's time start_time + k * step), so a hold and a step are
// exact: `step N` from a hold at tick h holds at tick h + N, at any real-time factor. The clock's thread asks
// decide(k) before anything of tick k leaves it (for a split fleet: before the fleet hears of k) and, when it
// said so, calls hold(k) once tick k is complete; the requests come from other threads (the services) and
// wait for the hold they asked for. Timeouts are wall seconds without the clock making progress.
#ifndef ROMEO_CORE_CONTROL_RUN_CONTROL_H
#define ROMEO_CORE_CONTROL_RUN_CONTROL_H

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <limits>
#include <mutex>
#include <optional>
#include <string>

namespace romeo
{

/// Parameters of the run control (the clock's private namespace).
struct RunControlConfig
{
  double control_timeout = 10.0;  ///< wall s a pause or step waits while the clock makes no progress
                                  ///< before it answers failure (the request stays in effect)
  void validate() const;
};

/// The state machine; thread-safe.
class RunControl
{
public:
  /// What a request answers. Ticks are -1 when not known.
  struct Answer
  {
    bool ok = false;
    std::string message;       ///< why not (ok false), or what happened
    std::int64_t from = -1;    ///< step: the tick the steps count from (the hold, or the first tick a running clock
                               ///< can hold at); resume: the tick it was held at
    std::int64_t held = -1;    ///< the tick the clock holds at now (ok true)
  };

  explicit RunControl(const RunControlConfig& config = RunControlConfig());

  // --- the clock's thread ---
  /// How a hold ends.
  enum class Release
  {
    Run,    ///< resume() or step(): go on with the next tick
    Reset,  ///< reset(): start over (resetSeed()), then restarted()
    Stop    ///< stop or shutdown()
  };
  /// Tick k (0, 1, 2, ... in order) is about to go out: true if the clock must hold once k is complete.
  bool decide(std::int64_t k);
  /// Tick k, which decide(k) said to hold after, is complete (everything of it published): answers the
  /// waiting requests and waits until resume(), step() or reset() releases the clock, or until stop or
  /// shutdown(). Polls stop every 50 ms of wall time.
  Release hold(std::int64_t k, const std::atomic<bool>& stop);
  /// After hold() said Reset: the seed the reset asked for (none: keep the one in force).
  std::optional<std::uint64_t> resetSeed() const;
  /// The clock has started over at tick 0 (problems: what did not reset, "" when everything did): it holds
  /// once tick 0 is complete, and the reset request answers then. Ticks count from 0 again.
  void restarted(const std::string& problems);

  // --- requests (any other thread) ---
  /// Holds the clock at the first tick it can (the next one decided) and waits for that hold.
  Answer pause();
  /// Lets a held clock run free (also cancels the hold a pause or step asked for).
  Answer resume();
  /// Holds n ticks after the hold (held: the tick held at; running: the tick a pause would hold at) and waits for it.
  Answer step(std::int64_t n);
  /// Holds the clock (as pause()), starts the run over at tick 0 (seed: the new base seed, none: the one in
  /// force) and waits until it holds at tick 0 of the new run. Answer.held is 0.
  Answer reset(const std::optional<std::uint64_t>& seed);
  /// Wakes every waiting request and the clock for good (the clock is going away).
  void shutdown();

  /// True while the clock is held (hold() waiting).
  bool held() const;
  /// The tick the clock will hold after, as asked by a pause or step (-1: none asked; it runs free).
  std::int64_t holdsAt() const;

private:
  using SteadyClock = std::chrono::steady_clock;
  static constexpr std::int64_t kFree = std::numeric_limits<std::int64_t>::max();
  /// The first tick a hold can happen at now (called with mutex_ held).
  std::int64_t nextHoldableLocked() const;
  /// Waits until the clock holds at target, the request is superseded (stop_at_ no longer target), the clock
  /// makes no progress for control_timeout, or shutdown (called with the lock held).
  Answer waitHeldLocked(std::unique_lock<std::mutex>& lock, std::int64_t target, std::int64_t from);
  /// The wait of every request: until settled(answer) says it is decided (filling it in), shutdown, or
  /// control_timeout without progress (then the answer says so, and what `stays` requested).
  template <typename Settled>
  Answer waitLocked(std::unique_lock<std::mutex>& lock, const std::string& stays, Settled settled);

  RunControlConfig config_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::int64_t stop_at_ = kFree;   ///< the clock holds after the first tick >= this one
  std::int64_t decided_ = -1;      ///< the last tick decided
  bool held_ = false;              ///< hold() is waiting, at held_at_
  std::int64_t held_at_ = -1;
  bool shutdown_ = false;
  SteadyClock::time_point progress_at_;  ///< wall time of the clock's last decide() or hold()
  bool reset_asked_ = false;             ///< a reset waits for the clock's hold
  std::optional<std::uint64_t> reset_seed_;
  std::uint64_t runs_ = 0;               ///< restarts so far
  std::string reset_problems_;           ///< what the last restart could not reset
};

}  // namespace romeo

#endif  // ROMEO_CORE_CONTROL_RUN_CONTROL_H
