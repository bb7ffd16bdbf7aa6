#include "romeo/ros/sim/sim_clock.h"

#include <chrono>
#include <cmath>

#include <rosgraph_msgs/Clock.h>

#include "romeo/core/common/config_check.h"
#include "romeo/core/time/hold_report.h"
#include "romeo/core/time/step_barrier.h"
#include "romeo/ros/common/params.h"
#include "romeo/ros/participation/participation_params.h"

namespace romeo
{

void SimClockConfig::validate() const
{
  requireInRange("real_time_factor", real_time_factor, 0.0, 1e6);
  requireInRange("step", step, 1e-4, 1.0);
  requirePositive("start_time", start_time);
  requireNonNegative("lag", lag);
  requireInRange("clock_period", clock_period, 0.0, 10.0);
  if (wait_for < 0)
    throw ConfigError("wait_for", "must be >= 0");
  requirePositive("stall_report", fleet.stall_report);
  if (!fleet.managers.empty())
    fleet.validate();
  participation.validate(step);
}

SimClockConfig readSimClockConfig(const ros::NodeHandle& pnh)
{
  SimClockConfig c;
  readParam(pnh, "real_time_factor", c.real_time_factor);
  readParam(pnh, "step", c.step);
  readParam(pnh, "start_time", c.start_time);
  readParam(pnh, "lag", c.lag);
  readParam(pnh, "wait_for", c.wait_for);
  readParam(pnh, "autostart", c.autostart);
  readParam(pnh, "clock_period", c.clock_period);
  if (pnh.hasParam("managers") && !pnh.getParam("managers", c.fleet.managers))
    throw ConfigError("managers", "must be a list of manager node names, e.g. [/fleet_manager_a, /fleet_manager_b]");
  readParam(pnh, "join_timeout", c.fleet.join_timeout);
  readParam(pnh, "stall_report", c.fleet.stall_report);
  c.participation = readParticipationConfig(pnh, c.step);
  c.control = readRunControlConfig(pnh);
  c.validate();
  return c;
}

SimClock::SimClock(ros::NodeHandle pnh, ManagerContext& context, const SimClockConfig& config,
                   const std::string& log_name)
  : context_(context), barrier_(context.barrier), config_(config), control_(config.control), log_name_(log_name), started_(config.autostart)
{
  if (!config_.fleet.managers.empty())
    fleet_ = std::make_unique<FleetLockstep>(config_.fleet, context.fleet, ros::this_node::getName(), log_name,
                                             &context.actor_triggers);
  // Latched: a node that starts while time is held (or between thinned ticks) learns the time at once.
  // A split fleet has one /clock, its clock's.
  if (!fleet_ || fleet_->isClock())
    clock_pub_ = pnh.advertise<rosgraph_msgs::Clock>("/clock", 10, true);
  start_srv_ = pnh.advertiseService("start", &SimClock::startCb, this);
  if (!fleet_ || fleet_->isClock())
    participation_ = std::make_unique<Participation>(context, config_.participation, config_.step,
                                                     config_.fleet.join_timeout, config_.fleet.stall_report, log_name);
  if (!fleet_ || fleet_->isClock())
    services_ = std::make_unique<RunControlServices>(pnh, control_, config_.start_time, config_.step, log_name);
  else if (!config_.participation.topics.empty() || !config_.participation.participants.empty())
    ROS_WARN("[%s] wait_for_topics and participants are the fleet clock's (%s): ignored here", log_name.c_str(),
             config_.fleet.managers.front().c_str());
  thread_ = std::thread(&SimClock::run, this);
}

SimClock::~SimClock()
{
  stop_ = true;
  control_.shutdown();
  if (thread_.joinable())
    thread_.join();
  services_.reset();
}

bool SimClock::startCb(std_srvs::Empty::Request&, std_srvs::Empty::Response&)
{
  started_ = true;
  return true;
}

void SimClock::publish(double t)
{
  if (!clock_pub_)
    return;
  rosgraph_msgs::Clock::Ptr msg(new rosgraph_msgs::Clock);
  msg->clock.fromSec(t);
  clock_pub_.publish(msg);
}

void SimClock::run()
{
  using WallClock = std::chrono::steady_clock;
  StepBarrier& barrier = barrier_;
  barrier.claim();
  // Tick k is at start_time + k * step, computed from k (not accumulated) so that stamps are exact.
  std::int64_t k = 0;
  auto tickTime = [&](std::int64_t i) { return ros::Time(config_.start_time) + ros::Duration(config_.step * i); };
  // Members that join while time is held start at t0.
  barrier.setTime(tickTime(0).toSec());
  publish(tickTime(0).toSec());
  // A split fleet's other managers follow its clock, which holds them until it starts.
  const bool follower = fleet_ && !fleet_->isClock();
  while (!stop_ && ((!started_ && !follower) || barrier.size() < static_cast<std::size_t>(config_.wait_for)))
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  // Nodes outside: the simulation's own subscribers are in, the participants' come after them.
  if (participation_ && !participation_->begin(stop_))
    return;
  barrier.start(tickTime(0).toSec());
  ROS_INFO("[%s] simulated time starts at %.3f s, step %.4f s, real_time_factor %g (%zu barrier members)",
           log_name_.c_str(), config_.start_time, config_.step, config_.real_time_factor, barrier.size());
  auto wall_start = WallClock::now();
  const auto stall_report = std::chrono::duration_cast<WallClock::duration>(
      std::chrono::duration<double>(config_.fleet.stall_report));
  // /clock every `every` ticks, counted in simulated time so that the stream replays exactly.
  const std::int64_t every = std::max<std::int64_t>(1, std::llround(config_.clock_period / config_.step));
  while (!stop_ && ros::ok())
  {
    const double t = tickTime(k).toSec();
    reportLateJoins();
    // Run control: decided before anything of t leaves the clock, so that a split fleet's advance carries it.
    bool holds = (!fleet_ || fleet_->isClock()) && control_.decide(k);
    // Lockstep: the tick at t must be fully processed before time moves on.
    const auto held_since = WallClock::now();
    auto next_report = held_since + stall_report;
    while (!stop_ && !barrier.waitClear(t, config_.lag, 0.1))
    {
      const auto now = WallClock::now();
      if (participation_ && !participation_->held(t, config_.lag, std::chrono::duration<double>(now - held_since).count()))
        return;  // a FATAL said why: time stops
      if (now < next_report)
        continue;
      next_report = now + stall_report;
      std::size_t total = 0;
      const std::vector<StepBarrier::MemberStatus> who = barrier.laggards(t, config_.lag, 4, &total);
      ROS_WARN("[%s] %s", log_name_.c_str(),
               describeHold(t, std::chrono::duration<double>(now - held_since).count(), who, total).c_str());
    }
    // A split fleet: the other managers complete t too, and their vehicles at t join the registry.
    if (fleet_)
    {
      fleet_->done(t);
      if (!fleet_->advance(t, stop_, holds))
        break;
      holds = holds || fleet_->holds();
    }
    // A new run's first round is complete (every manager rebuilt): the reset answers at its hold.
    if (restart_problems_)
    {
      std::string problems = *restart_problems_;
      const std::string others = fleet_ ? fleet_->othersResetProblems() : "";
      if (!others.empty())
        problems += (problems.empty() ? "" : "; ") + others;
      control_.restarted(problems);
      restart_problems_.reset();
    }
    // Every vehicle has completed t: the sensors due at t can take it from the registry now.
    barrier.dispatch(t);
    if (participation_)
      participation_->dispatched(t, stop_);
    if (holds)
    {
      const RunControl::Release release = holdAfter(k, t);
      if (release == RunControl::Release::Stop)
        break;
      if (release == RunControl::Release::Reset)
      {
        // The new run starts as the first did: time at start_time, every member having completed it, the
        // sensors' times from it on handed out by the next pass of this loop (tick 0: no step).
        startOver(tickTime(0).toSec());
        k = 0;
        wall_start = WallClock::now();
        continue;
      }
      // Paced from the release: a held clock does not catch up the wall time it was held for.
      wall_start = WallClock::now() - std::chrono::duration_cast<WallClock::duration>(std::chrono::duration<double>(
                                          config_.real_time_factor > 0.0 ? config_.step * k / config_.real_time_factor : 0.0));
    }
    ++k;
    if (config_.real_time_factor > 0.0 && (!fleet_ || fleet_->isClock()))
      std::this_thread::sleep_until(wall_start + std::chrono::duration_cast<WallClock::duration>(std::chrono::duration<double>(
                                                     config_.step * k / config_.real_time_factor)));
    const double next = tickTime(k).toSec();
    barrier.setTime(next);
    // Every node of the graph listens to /clock: with many of them, a message every tick can cost more
    // than the simulation itself (the steps go to this process's vehicles directly, below).
    if (k % every == 0)
      publish(next);
    barrier.tick(next);
  }
}

RunControl::Release SimClock::holdAfter(std::int64_t k, double t)
{
  if (fleet_ && !fleet_->isClock())
    return fleet_->waitRelease(t, stop_);
  // What t caused in this manager (sensor casts, odometry, consumers) is published before the pause answers.
  while (!stop_ && !barrier_.waitIdle(0.1))
  {
  }
  const RunControl::Release release = control_.hold(k, stop_);
  if (release == RunControl::Release::Run && fleet_)
    fleet_->release(t);
  return release;
}

void SimClock::startOver(double t0)
{
  // The participants answer what they were told of the old run first: nothing of theirs is then on its way
  // to a vehicle of the new one.
  if (participation_)
    participation_->settle(stop_);
  const bool clock = !fleet_ || fleet_->isClock();
  const std::optional<std::uint64_t> asked = clock ? control_.resetSeed() : fleet_->resetSeed();
  if (fleet_ && clock)
    fleet_->releaseReset(asked);  // the other managers start over alongside this one
  barrier_.restart(t0);
  context_.actor_triggers.reset();  // a trigger asked in the old run does not fire in the new one
  // Every resettable component is built anew (the vehicles post their start poses at t0), in load order.
  const auto rebuild_start = std::chrono::steady_clock::now();
  const std::vector<std::string> failed = context_.resets.resetAll(asked);
  const double rebuild_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - rebuild_start).count();
  std::string problems;
  for (const std::string& f : failed)
    problems += (problems.empty() ? "" : "; ") + f;
  if (!problems.empty())
    ROS_ERROR("[%s] reset: not rebuilt (they keep their state): %s", log_name_.c_str(), problems.c_str());
  if (fleet_)
    fleet_->restarted(problems);
  if (participation_)
    participation_->restart(t0);
  barrier_.setTime(t0);
  publish(t0);
  barrier_.start(t0);
  const std::optional<std::uint64_t> seed = context_.resets.seed();
  ROS_INFO("[%s] simulated time starts over at %.3f s (%zu components rebuilt in %.0f ms of wall time, seed %s)",
           log_name_.c_str(), t0, context_.resets.size() - failed.size(), rebuild_ms,
           seed ? std::to_string(*seed).c_str() : "of the launch");
  if (clock)
    restart_problems_ = problems;  // the reset answers once the new run's first round is complete
}

void SimClock::reportLateJoins()
{
  for (const StepBarrier::LateJoin& j : barrier_.takeLateJoins())
    ROS_WARN("[%s] %s joined the lockstep at %.3f s, after simulated time started with %zu members (wait_for %d): "
             "what it publishes starts at a time that depends on how long loading took, so the run does not replay; "
             "count it in wait_for",
             log_name_.c_str(), j.name.c_str(), j.t, j.members_at_start, config_.wait_for);
}

}  // namespace romeo
