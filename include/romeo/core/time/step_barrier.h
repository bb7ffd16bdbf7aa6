// Lockstep between a simulated clock and the heartbeat of the simulation in one nodelet manager (its
// ManagerContext). Producers (MotionSimulators) must have finished the step at time t before the clock may pass
// t; consumers (sensor simulators, odometry, ...) may trail their group's producers by at most `lag`
// seconds. With the clock held back this way, no step is skipped and no message is dropped, so a run
// replays bit-identically at any real-time factor. Times are seconds of simulated time.
#ifndef ROMEO_CORE_TIME_STEP_BARRIER_H
#define ROMEO_CORE_TIME_STEP_BARRIER_H

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <limits>
#include <map>
#include <mutex>
#include <string>
#include <vector>

namespace romeo
{

/// The gate of one manager (its ManagerContext); thread-safe.
class StepBarrier
{
public:
  enum class Role
  {
    Producer,  ///< steps the model: the clock waits until it has completed the current step
    Consumer,  ///< processes a producer's output: the clock waits until it is within lag of it
    Periodic,  ///< called by the clock at its own period (joinPeriodic)
    External   ///< a node outside the manager (joinExternal): its answers must keep within its own lag
  };

  /// What a hold report says about a member (MemberStatus) needs the member's callback queue: a probe
  /// returns how many callbacks wait in it (-1: unknown).
  using QueueProbe = std::function<long()>;

  /// Adds a participant of `group` (e.g. the robot namespace) that is ready to take part: its progress
  /// starts at the clock's current time T (it has completed T), and a producer is handed every tick after
  /// T through on_tick (from the clock's thread; it should queue the step and return), set in the same
  /// call so that no tick can fall between joining and being reachable. Returns its id.
  int join(const std::string& name, Role role, const std::string& group, std::function<void(double)> on_tick = {},
           QueueProbe queue = {});
  /// The same in two parts, for a member whose handler needs its id: reserve() gives the id of a member
  /// that does not take part yet (the clock neither waits for it nor counts it); activate() makes it take
  /// part, with its handler (a producer's tick handler, a periodic member's), exactly as join() would.
  int reserve(const std::string& name, Role role, const std::string& group, QueueProbe queue = {});
  int reservePeriodic(const std::string& name, const std::string& group, double period, QueueProbe queue = {});
  void activate(int id, std::function<void(double)> handler = {});
  /// Adds a consumer that the in-process clock calls at its own period (s): handler(t) for each time
  /// t = k * period once every producer has completed t (from the clock's thread: it should hand the
  /// work to its own thread and return). Each call must be answered by finish(id, t); the clock does not
  /// pass t + lag before it is. Returns its id.
  int joinPeriodic(const std::string& name, const std::string& group, double period,
                   std::function<void(double)> handler, QueueProbe queue = {});
  /// Adds a participant outside the manager (a guidance node, docs/fleets.md): it owes an answer for every
  /// time k * period (s) from the current time on, and the clock may pass t only once it has answered
  /// (report()) the last such time at or before t - lag. It has answered nothing yet; it is never late
  /// (its own component names it). Returns its id.
  int joinExternal(const std::string& name, double period, double lag);
  /// A member's callback for time t (a tick, or a periodic time) has begun to run (for hold reports).
  void begin(int id, double t);
  /// A periodic consumer has processed time t.
  void finish(int id, double t);
  /// Called by the clock once every producer has completed t: hands out the periodic times <= t.
  void dispatch(double t);
  /// Removes a participant (e.g. an unloaded nodelet).
  void leave(int id);
  /// The participant has processed everything up to time t (s).
  void report(int id, double t);
  /// The clock's current time (s); new participants start there.
  void setTime(double t);
  /// The clock begins at t0 (s): members that joined earlier have nothing to do before it. Members that
  /// join after this are late (lateJoins()).
  void start(double t0);
  /// A reset (docs/topics.md#run-time-control): the clock starts over at t0 (s), as before start(). Every
  /// member still present has completed t0 and nothing is handed out; an external participant owes its
  /// answers again from its first time at or after t0. Members that join before the next start() (the
  /// rebuilt components) are not late. Call while the manager is idle and the clock holds.
  void restart(double t0);
  /// Members that joined after start(), since the last call: their streams begin at a time that depends
  /// on how long loading took, so the clock reports them.
  struct LateJoin
  {
    std::string name;
    double t;                 ///< s, the time it joined at
    std::size_t members_at_start;
  };
  std::vector<LateJoin> takeLateJoins();
  /// The clock's current time (s), exact (the process's ROS time follows /clock, which may be thinned).
  double time() const;

  /// A producer's way to be stepped by an in-process clock: called with each new time t (s), from the
  /// clock's thread; the handler should hand the step to its own thread and return at once.
  void setTickHandler(int id, std::function<void(double)> handler);
  /// Called by the in-process clock: from now on it drives the producers (they stop their own timers).
  void claim();
  /// True once an in-process clock drives the producers.
  bool claimed() const;
  /// Calls the tick handler of every producer that has not completed t yet (the clock's thread).
  void tick(double t);

  /// True when every producer has progress >= t and every consumer of a group with producers has
  /// progress >= t - lag. Consumers of groups without producers never hold. Makes (t, lag) the target
  /// that report() counts against.
  bool clear(double t, double lag);
  /// Waits up to timeout_s of wall time for clear(t, lag); returns it. While it waits it runs the helper's
  /// work, if there is a helper and work.
  bool waitClear(double t, double lag, double timeout_s);
  /// What a thread waiting in waitClear() may do meanwhile: run some pending work of the process (e.g. a
  /// worker pool's next queue) and return true, or return false when there is none. Empty: just wait.
  void setHelper(std::function<bool()> helper);
  /// The name of a participant holding the clock at (t, lag), or "" (for diagnostics).
  std::string holder(double t, double lag);
  /// What a member holding the clock last did, for the hold report (hold_report.h).
  struct MemberStatus
  {
    std::string name;
    Role role;
    double progress;          ///< s: producers and consumers, the last time reported (or joined at);
                              ///< external participants, the last time answered (-inf: none yet)
    double due;               ///< s: what it must reach (a tick, the target less the lag, a periodic time;
                              ///< external: the time it owes, less 1e-9)
    bool handler;             ///< producers and periodic members: a tick handler is set
    double handed_t;          ///< s: the last tick or periodic time handed to it (NaN: none yet)
    double handed_ago;        ///< wall s since it was handed (NaN: none)
    double begun_t;           ///< s: the last tick or periodic time whose callback began (NaN: none)
    double report_ago;        ///< wall s since its last report or finish, or since it joined
    long queue;               ///< callbacks waiting in its queue (-1: unknown)
    bool late;                ///< joined after the clock started
  };
  /// The members holding the clock at (t, lag), at most max of them (in joining order), and how many there
  /// are in all.
  std::vector<MemberStatus> laggards(double t, double lag, std::size_t max, std::size_t* total = nullptr);
  /// What laggards() says of one member: true (and *out filled) if it holds the clock at (t, lag).
  bool status(int id, double t, double lag, MemberStatus* out);
  /// True when no member with a queue probe has a callback waiting or running: everything handed out so
  /// far (ticks, periodic times) and all it caused in the manager is done (members without a probe and
  /// external ones are not asked).
  bool idle();
  /// Waits up to timeout_s of wall time for idle(), running the helper's work meanwhile; returns idle().
  bool waitIdle(double timeout_s);
  /// Participants joined so far and still present.
  std::size_t size() const;

private:
  using SteadyClock = std::chrono::steady_clock;
  struct Member
  {
    std::string name;
    Role role;
    std::string group;
    const int* group_producers = nullptr;  ///< its group's count in producers_per_group_ (map nodes do not move)
    double progress = 0.0;
    bool present = true;             ///< takes part; false once it left (ids index members_, so it stays in place)
    bool reserved = false;           ///< reserved, not activated yet
    std::function<void(double)> on_tick;
    double period = 0.0;             ///< Periodic, External: s
    std::int64_t next_k = 0;         ///< Periodic: index of the next time to hand out; External: of its first due
    double external_lag = 0.0;       ///< External: s
    std::deque<double> outstanding;  ///< Periodic: handed out, not finished
    // For hold reports only (never read by the lockstep itself).
    QueueProbe queue;
    double handed_t = -1.0;
    SteadyClock::time_point handed_at{};
    double begun_t = -1.0;
    SteadyClock::time_point reported_at{};
    bool late = false;
  };
  Member* findLocked(int id);
  int reserveLocked(Member m);
  void activateLocked(int id, std::function<void(double)> handler);
  bool behindLocked(const Member& m) const;
  MemberStatus statusLocked(const Member& m, std::chrono::steady_clock::time_point now) const;
  double thresholdLocked(const Member& m) const;
  void recountLocked();
  void setTargetLocked(double t, double lag);

  // Every tick walks the members a few times (a thousand vehicles are several thousand members), so a
  // member is found by index and its group's producers through a pointer: no lookup by name per tick.
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::function<bool()> helper_;
  std::vector<Member> members_;  ///< indexed by id
  std::vector<int> producers_;   ///< ids of present producers, in joining order
  std::vector<int> periodic_;    ///< ids of present periodic members, in joining order
  std::size_t present_ = 0;
  double time_ = 0.0;
  bool claimed_ = false;
  bool running_ = false;  ///< start() was called: later joins are late
  std::size_t members_at_start_ = 0;
  std::vector<LateJoin> late_;
  std::map<std::string, int> producers_per_group_;
  double target_t_ = -std::numeric_limits<double>::infinity();
  double target_lag_ = 0.0;
  std::size_t pending_ = 0;  ///< members below their threshold for the current target
};

}  // namespace romeo

#endif  // ROMEO_CORE_TIME_STEP_BARRIER_H
