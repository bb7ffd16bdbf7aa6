#include "romeo/ros/sim/fleet_lockstep.h"

#include <algorithm>
#include <chrono>
#include <set>
#include <stdexcept>

#include <ros/master.h>

#include "romeo/core/common/config_check.h"
#include "romeo/ros/common/node_ping.h"
#include "romeo/ros/sim/fleet_step.h"

namespace romeo
{
namespace
{
using SteadyClock = std::chrono::steady_clock;
constexpr double kRepeat = 0.5;     // s between repeats of an unanswered report
constexpr double kJoinReport = 5.0;  // s between "waiting for ... to join" lines
constexpr double kPingTimeout = 2.0;  // s a registered clock has to answer before it counts as dead

double seconds(SteadyClock::duration d)
{
  return std::chrono::duration<double>(d).count();
}

SteadyClock::duration after(double s)
{
  return std::chrono::duration_cast<SteadyClock::duration>(std::chrono::duration<double>(s));
}

std::string listed(const std::vector<std::string>& names)
{
  std::string s;
  for (const std::string& n : names)
    s += (s.empty() ? "'" : ", '") + n + "'";
  return s;
}
}  // namespace

void FleetLockstepConfig::validate() const
{
  LockstepRounds::checkManagers(managers);
  requirePositive("join_timeout", join_timeout);
  requirePositive("stall_report", stall_report);
}

FleetLockstep::FleetLockstep(const FleetLockstepConfig& config, FleetRegistry& fleet, const std::string& self,
                             const std::string& log_name, TriggerRequests* triggers)
  : config_(config)
  , fleet_(fleet)
  , triggers_(triggers)
  , remote_(fleet)
  , self_(self)
  , log_name_(log_name)
  , rounds_(config.managers)
{
  config_.validate();
  if (std::find(config_.managers.begin(), config_.managers.end(), self_) == config_.managers.end())
    throw ConfigError("managers", "does not name this manager '" + self_ + "' (" + listed(config_.managers) + ")");
  if (triggers_)
    triggers_->setRelayed(true);
  nh_.setCallbackQueue(&queue_);
  const ros::TransportHints fast = ros::TransportHints().tcpNoDelay();
  if (isClock())
  {
    // One clock per master: another node already advancing /fleet_clock is another fleet's clock, unless
    // it is dead (killed with SIGKILL, its registration left behind): then this one takes over.
    std::vector<std::string> live;
    for (const std::string& other : advancers())
    {
      const std::string uri = lookupNode(other);
      if (!uri.empty() && nodeAnswers(uri, kPingTimeout))
      {
        live.push_back(other);
        continue;
      }
      const int removed = uri.empty() ? 0 : unregisterNode(other, uri);
      ROS_WARN("[%s] /fleet_clock/advance is still registered to '%s', which does not answer at %s within %.0f s "
               "(killed?): this clock takes over and removes its %d stale registrations, as rosnode cleanup would",
               log_name_.c_str(), other.c_str(), uri.empty() ? "(no URI)" : uri.c_str(), kPingTimeout, removed);
    }
    if (!live.empty())
      throw std::runtime_error("this fleet's clock '" + self_ + "' finds /fleet_clock/advance already published by " +
                               listed(live) + ", which is running: two fleets on one master would share one clock");
    advance_pub_ = nh_.advertise<FleetAdvance>("/fleet_clock/advance", 1000);
  }
  done_pub_ = nh_.advertise<FleetStep>("/fleet_clock/done", 1000);
  if (isClock())
    done_sub_ = nh_.subscribe("/fleet_clock/done", 1000, &FleetLockstep::doneCb, this, fast);
  // The clock listens too: an advance that is not its own is a second clock on this fleet's topics.
  advance_sub_ = nh_.subscribe("/fleet_clock/advance", 1000, &FleetLockstep::advanceCb, this, fast);
  spinner_ = std::make_unique<ros::AsyncSpinner>(1, &queue_);
  spinner_->start();
  ROS_INFO("[%s] lockstep over managers %s; the clock is '%s'%s", log_name_.c_str(), listed(config_.managers).c_str(),
           config_.managers.front().c_str(), isClock() ? " (this one)" : "");
}

FleetLockstep::~FleetLockstep()
{
  spinner_->stop();
}

void FleetLockstep::fail(const std::string& why)
{
  if (!failure_.empty())
    return;
  failure_ = why;
  ROS_FATAL("[%s] %s: the fleet's simulated time stops", log_name_.c_str(), why.c_str());
  wake_.notify_all();
}

void FleetLockstep::doneCb(const FleetStep::ConstPtr& m)
{
  std::lock_guard<std::mutex> lock(mutex_);
  if (m->run != run_ || m->t <= advanced_t_)
    return;  // a repeat of a step already advanced, or of a run the fleet has left
  const std::string refused = rounds_.report(m->manager, m->t, m->ids);
  if (!refused.empty())
  {
    fail(refused);
    return;
  }
  reports_[m->t][m->manager] = *m;
  wake_.notify_all();
}

void FleetLockstep::advanceCb(const FleetAdvance::ConstPtr& m)
{
  std::lock_guard<std::mutex> lock(mutex_);
  if (m->clock != config_.managers.front())
  {
    fail("an advance of the simulated time came from '" + m->clock + "', but this fleet's clock is '" +
         config_.managers.front() + "': two clocks on /fleet_clock");
    return;
  }
  if (isClock() || m->run < run_ || (m->run > run_ && !m->reset))
  {
    wake_.notify_all();
    return;  // its own, or a repeat of a run this manager has left
  }
  if (m->reset)
  {
    // The clock's reset, repeated until the new run's first round: taken once, by the hold (waitRelease).
    if (m->run > run_ && m->run > reset_to_)
    {
      reset_to_ = m->run;
      reset_seed_ = m->use_seed ? std::optional<std::uint64_t>(m->seed) : std::nullopt;
    }
    wake_.notify_all();
    return;
  }
  if (m->t == advanced_t_ && !m->hold)
    released_t_ = std::max(released_t_, m->t);  // the clock lets the fleet go on from a hold at t
  if (m->t <= advanced_t_)
  {
    wake_.notify_all();
    return;  // a repeat of one already taken
  }
  advances_[m->t] = m;
  wake_.notify_all();
}

void FleetLockstep::done(double t)
{
  last_done_ = toFleetStep(self_, t, fleet_.statesAt(t, [this](int owner) { return !remote_.has(owner); }));
  last_done_.run = run_;
  last_done_.reset_problems = reset_problems_;  // the run's first report (and its repeats) only
  reset_problems_.clear();
  if (triggers_)
    last_done_.triggers = triggers_->take();
  done_pub_.publish(last_done_);
}

std::vector<std::string> FleetLockstep::advancers() const
{
  XmlRpc::XmlRpcValue request, response, payload;
  request[0] = ros::this_node::getName();
  std::vector<std::string> out;
  if (!ros::master::execute("getSystemState", request, response, payload, false))
    return out;
  XmlRpc::XmlRpcValue& publishers = payload[0];
  for (int i = 0; i < publishers.size(); ++i)
    if (static_cast<std::string>(publishers[i][0]) == "/fleet_clock/advance")
      for (int j = 0; j < publishers[i][1].size(); ++j)
        if (static_cast<std::string>(publishers[i][1][j]) != self_)
          out.push_back(publishers[i][1][j]);
  return out;
}

std::string FleetLockstep::absent(const std::vector<std::string>& managers) const
{
  ros::V_string nodes;
  const bool known = ros::master::getNodes(nodes);
  std::string s;
  for (const std::string& m : managers)
  {
    s += (s.empty() ? "'" : ", '") + m + "'";
    if (known && std::find(nodes.begin(), nodes.end(), m) == nodes.end())
      s += " (not on the master)";
  }
  return s;
}

bool FleetLockstep::advance(double t, const std::atomic<bool>& stop, bool hold)
{
  const auto since = SteadyClock::now();
  const bool joining = advanced_t_ < 0.0;
  auto next_report = since + after(joining ? kJoinReport : config_.stall_report);
  auto next_repeat = since + after(kRepeat);
  FleetAdvance::ConstPtr taken;
  std::unique_lock<std::mutex> lock(mutex_);
  while (true)
  {
    if (!failure_.empty() || stop)
      return false;
    if (isClock() && rounds_.complete(t))
      break;
    if (!isClock())
    {
      const auto it = advances_.find(t);
      if (it != advances_.end())
      {
        taken = it->second;
        break;
      }
    }
    wake_.wait_for(lock, std::chrono::milliseconds(50));
    const auto now = SteadyClock::now();
    if (now >= next_repeat)
    {
      // Unanswered: a subscriber that connected after the first copy gets this one.
      lock.unlock();
      done_pub_.publish(last_done_);
      if (last_advance_ && advance_pub_)
        advance_pub_.publish(last_advance_);
      lock.lock();
      next_repeat = now + after(kRepeat);
    }
    if (now < next_report)
      continue;
    const double waited = seconds(now - since);
    if (isClock() && joining)
    {
      const std::vector<std::string> missing = rounds_.missing(t);
      if (waited >= config_.join_timeout)
      {
        fail("manager(s) " + absent(missing) + " did not join within " + std::to_string(config_.join_timeout) +
             " s (join_timeout)");
        return false;
      }
      ROS_WARN("[%s] waiting for manager(s) %s to join (%.0f s of join_timeout %.0f s)", log_name_.c_str(),
               absent(missing).c_str(), waited, config_.join_timeout);
      next_report = now + after(kJoinReport);
    }
    else
    {
      const std::string who = isClock() ? "no report from manager(s) " + absent(rounds_.missing(t)) :
                                          "no advance from the clock " + absent({ config_.managers.front() });
      ROS_ERROR("[%s] simulated time held at %.3f s: %s for %.1f s", log_name_.c_str(), t, who.c_str(), waited);
      next_report = now + after(config_.stall_report);
    }
  }
  if (isClock())
  {
    auto a = boost::make_shared<FleetAdvance>();
    a->clock = self_;
    a->t = t;
    a->hold = hold;
    a->run = run_;
    std::map<std::string, FleetStep>& round = reports_[t];
    for (const std::string& m : config_.managers)
    {
      a->steps.push_back(round[m]);
      if (m != self_ && !round[m].reset_problems.empty())
        others_problems_ += (others_problems_.empty() ? "" : "; ") + m + ": " + round[m].reset_problems;
    }
    reports_.erase(reports_.begin(), reports_.upper_bound(t));
    rounds_.drop(t);
    last_advance_ = a;
    taken = a;
  }
  advances_.erase(advances_.begin(), advances_.upper_bound(t));
  advanced_t_ = t;
  holds_ = taken->hold;
  lock.unlock();
  if (isClock())
    advance_pub_.publish(taken);
  take(*taken);
  return true;
}

void FleetLockstep::release(double t)
{
  auto a = boost::make_shared<FleetAdvance>();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!last_advance_ || last_advance_->t != t)
      return;
    *a = *last_advance_;
    a->hold = false;
    last_advance_ = a;  // what the clock repeats from now on
  }
  advance_pub_.publish(a);
}

RunControl::Release FleetLockstep::waitRelease(double t, const std::atomic<bool>& stop)
{
  // Held by the run control, not stalled: no hold report here (the clock's services say where it holds).
  std::unique_lock<std::mutex> lock(mutex_);
  while (released_t_ < t && reset_to_ <= run_)
  {
    if (!failure_.empty() || stop)
      return RunControl::Release::Stop;
    wake_.wait_for(lock, std::chrono::milliseconds(50));
  }
  if (reset_to_ <= run_)
    return RunControl::Release::Run;
  restartLocked(reset_to_);
  return RunControl::Release::Reset;
}

void FleetLockstep::releaseReset(const std::optional<std::uint64_t>& seed)
{
  auto a = boost::make_shared<FleetAdvance>();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    a->clock = self_;
    a->t = advanced_t_;
    a->run = run_ + 1;
    a->reset = true;
    a->use_seed = seed.has_value();
    a->seed = seed.value_or(0);
    restartLocked(a->run);
    others_problems_.clear();
    last_advance_ = a;  // repeated until the new run's first round: a manager that missed it hears it again
  }
  advance_pub_.publish(a);
}

std::optional<std::uint64_t> FleetLockstep::resetSeed() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return reset_seed_;
}

void FleetLockstep::restarted(const std::string& problems)
{
  std::lock_guard<std::mutex> lock(mutex_);
  reset_problems_ = problems;
}

std::string FleetLockstep::othersResetProblems() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return others_problems_;
}

void FleetLockstep::restartLocked(std::uint32_t run)
{
  // Reports and advances of the old run that are still on their way are dropped by their run number.
  run_ = run;
  reports_.clear();
  advances_.clear();
  rounds_ = LockstepRounds(config_.managers);
  advanced_t_ = -1.0;
  released_t_ = -1.0;
  holds_ = false;
  last_done_ = FleetStep();
  // The other managers' vehicles enter again with their start states, from the new run's first round.
  remote_.clear();
}

void FleetLockstep::take(const FleetAdvance& a)
{
  std::vector<std::string> triggered;  // every manager's, its own included: all trigger them at a.t
  for (const FleetStep& step : a.steps)
  {
    triggered.insert(triggered.end(), step.triggers.begin(), step.triggers.end());
    if (step.manager == self_)
      continue;
    try
    {
      remote_.take(fromFleetStep(step));
    }
    catch (const std::invalid_argument& e)
    {
      std::lock_guard<std::mutex> lock(mutex_);
      fail(e.what());
      return;
    }
  }
  if (triggers_)
    triggers_->deliver(triggered);
}

}  // namespace romeo
