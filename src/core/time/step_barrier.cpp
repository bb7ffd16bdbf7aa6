#include "romeo/core/time/step_barrier.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace romeo
{

StepBarrier::Member* StepBarrier::findLocked(int id)
{
  if (id < 0 || static_cast<std::size_t>(id) >= members_.size() || !members_[id].present)
    return nullptr;
  return &members_[id];
}

double StepBarrier::thresholdLocked(const Member& m) const
{
  // Producers must have finished the target step; consumers of a group with producers may trail it by
  // `lag`; consumers of a group without producers wait for nothing and never hold the clock.
  if (m.role == Role::Producer)
    return target_t_;
  // An external participant owes the last time of its grid at or before target - its lag (none before it
  // joined); its grid, not the step, so that a guidance answering every 0.05 s is waited for at those times.
  if (m.role == Role::External)
  {
    const double k = std::floor((target_t_ - m.external_lag) / m.period + 1e-9);
    if (k < static_cast<double>(m.next_k))
      return -std::numeric_limits<double>::infinity();
    return k * m.period - 1e-9;
  }
  if (*m.group_producers == 0)
    return -std::numeric_limits<double>::infinity();
  return target_t_ - target_lag_ - 1e-9;
}

bool StepBarrier::behindLocked(const Member& m) const
{
  if (!m.present)
    return false;
  if (m.role == Role::Periodic)
    return !m.outstanding.empty() && m.outstanding.front() < target_t_ - target_lag_ - 1e-9;
  return m.progress < thresholdLocked(m);
}

void StepBarrier::recountLocked()
{
  pending_ = 0;
  for (const Member& m : members_)
    if (behindLocked(m))
      ++pending_;
}

int StepBarrier::reserveLocked(Member m)
{
  const int id = static_cast<int>(members_.size());
  m.present = false;
  m.reserved = true;
  m.group_producers = &producers_per_group_[m.group];
  members_.push_back(std::move(m));
  return id;
}

void StepBarrier::activateLocked(int id, std::function<void(double)> handler)
{
  Member& m = members_[id];
  m.reserved = false;
  m.present = true;
  m.on_tick = std::move(handler);
  // It has completed the current time (a periodic member: its first time is the next multiple of its period
  // not before it).
  m.progress = time_;
  if (m.role == Role::Periodic || m.role == Role::External)
    m.next_k = static_cast<std::int64_t>(std::ceil(time_ / m.period - 1e-9));
  if (m.role == Role::External)
    m.progress = -std::numeric_limits<double>::infinity();  // it has answered nothing yet
  m.reported_at = SteadyClock::now();
  if (m.role == Role::Producer)
  {
    ++producers_per_group_[m.group];
    producers_.push_back(id);
  }
  else if (m.role == Role::Periodic)
    periodic_.push_back(id);
  // A participant outside the manager joins when it is ready, and its own component reports it.
  if (running_ && m.role != Role::External)
  {
    m.late = true;
    late_.push_back(LateJoin{ m.name, time_, members_at_start_ });
  }
  ++present_;
  // A new producer can make its group's consumers hold; anyone else only counts for itself.
  if (m.role == Role::Producer)
    recountLocked();
  else if (behindLocked(m))
    ++pending_;
}

int StepBarrier::reserve(const std::string& name, Role role, const std::string& group, QueueProbe queue)
{
  std::lock_guard<std::mutex> lock(mutex_);
  Member m;
  m.name = name;
  m.role = role;
  m.group = group;
  m.queue = std::move(queue);
  return reserveLocked(std::move(m));
}

int StepBarrier::reservePeriodic(const std::string& name, const std::string& group, double period, QueueProbe queue)
{
  std::lock_guard<std::mutex> lock(mutex_);
  Member m;
  m.name = name;
  m.role = Role::Periodic;
  m.group = group;
  m.period = period;
  m.queue = std::move(queue);
  return reserveLocked(std::move(m));
}

void StepBarrier::activate(int id, std::function<void(double)> handler)
{
  std::lock_guard<std::mutex> lock(mutex_);
  if (id >= 0 && static_cast<std::size_t>(id) < members_.size() && members_[id].reserved)
    activateLocked(id, std::move(handler));
}

int StepBarrier::join(const std::string& name, Role role, const std::string& group, std::function<void(double)> on_tick,
                      QueueProbe queue)
{
  std::lock_guard<std::mutex> lock(mutex_);
  Member m;
  m.name = name;
  m.role = role;
  m.group = group;
  m.queue = std::move(queue);
  const int id = reserveLocked(std::move(m));
  activateLocked(id, std::move(on_tick));
  return id;
}

int StepBarrier::joinExternal(const std::string& name, double period, double lag)
{
  std::lock_guard<std::mutex> lock(mutex_);
  Member m;
  m.name = name;
  m.role = Role::External;
  m.period = period;
  m.external_lag = lag;
  const int id = reserveLocked(std::move(m));
  activateLocked(id, {});
  return id;
}

int StepBarrier::joinPeriodic(const std::string& name, const std::string& group, double period,
                              std::function<void(double)> handler, QueueProbe queue)
{
  std::lock_guard<std::mutex> lock(mutex_);
  Member m;
  m.name = name;
  m.role = Role::Periodic;
  m.group = group;
  m.period = period;
  m.queue = std::move(queue);
  const int id = reserveLocked(std::move(m));
  activateLocked(id, std::move(handler));
  return id;
}

void StepBarrier::finish(int id, double t)
{
  std::lock_guard<std::mutex> lock(mutex_);
  Member* m = findLocked(id);
  if (!m)
    return;
  const bool was_behind = behindLocked(*m);
  m->reported_at = SteadyClock::now();
  while (!m->outstanding.empty() && m->outstanding.front() <= t + 1e-12)
    m->outstanding.pop_front();
  if (was_behind && !behindLocked(*m) && --pending_ == 0)
    changed_.notify_all();
}

void StepBarrier::dispatch(double t)
{
  std::lock_guard<std::mutex> lock(mutex_);
  const SteadyClock::time_point now = SteadyClock::now();
  for (int id : periodic_)
  {
    Member& m = members_[id];
    // Times are k * period from the index, so every run hands out exactly the same times.
    while (static_cast<double>(m.next_k) * m.period <= t + 1e-9)
    {
      const double e = static_cast<double>(m.next_k) * m.period;
      ++m.next_k;
      m.outstanding.push_back(e);
      if (m.on_tick)
      {
        m.handed_t = e;
        m.handed_at = now;
        m.on_tick(e);
      }
    }
  }
  recountLocked();
}

void StepBarrier::begin(int id, double t)
{
  std::lock_guard<std::mutex> lock(mutex_);
  if (Member* m = findLocked(id))
    m->begun_t = std::max(m->begun_t, t);
}

void StepBarrier::leave(int id)
{
  std::lock_guard<std::mutex> lock(mutex_);
  if (id >= 0 && static_cast<std::size_t>(id) < members_.size() && members_[id].reserved)
  {
    members_[id].reserved = false;  // it never took part
    return;
  }
  Member* m = findLocked(id);
  if (!m)
    return;
  const bool was_behind = behindLocked(*m);
  m->present = false;
  m->on_tick = nullptr;
  m->queue = nullptr;
  m->outstanding.clear();
  --present_;
  auto& list = m->role == Role::Producer ? producers_ : periodic_;
  list.erase(std::remove(list.begin(), list.end(), id), list.end());
  if (m->role == Role::Producer)
  {
    --producers_per_group_[m->group];
    recountLocked();  // its group's consumers may no longer hold
  }
  else if (was_behind)
    --pending_;
  changed_.notify_all();
}

void StepBarrier::report(int id, double t)
{
  std::lock_guard<std::mutex> lock(mutex_);
  Member* m = findLocked(id);
  if (!m || m->role == Role::Periodic || !(t > m->progress))
    return;
  const double threshold = thresholdLocked(*m);
  const bool was_behind = m->progress < threshold;
  m->progress = t;
  m->reported_at = SteadyClock::now();
  // O(1) per report: only the member that brings the count of laggards to zero wakes the clock.
  if (was_behind && m->progress >= threshold && --pending_ == 0)
    changed_.notify_all();
}

void StepBarrier::setTime(double t)
{
  std::lock_guard<std::mutex> lock(mutex_);
  time_ = t;
}

void StepBarrier::start(double t0)
{
  std::lock_guard<std::mutex> lock(mutex_);
  time_ = t0;
  running_ = true;
  members_at_start_ = present_;
  for (Member& m : members_)
  {
    if (m.role == Role::External)
      continue;  // it owes its answers from its first due time on, start or not
    m.progress = std::max(m.progress, t0);
    if (m.role == Role::Periodic)
      m.next_k = std::max(m.next_k, static_cast<std::int64_t>(std::ceil(t0 / m.period - 1e-9)));
  }
  recountLocked();
}

void StepBarrier::restart(double t0)
{
  std::lock_guard<std::mutex> lock(mutex_);
  time_ = t0;
  running_ = false;
  late_.clear();
  for (Member& m : members_)
  {
    if (!m.present)
      continue;
    m.outstanding.clear();
    m.handed_t = -1.0;
    m.begun_t = -1.0;
    if (m.role == Role::Periodic || m.role == Role::External)
      m.next_k = static_cast<std::int64_t>(std::ceil(t0 / m.period - 1e-9));
    m.progress = m.role == Role::External ? -std::numeric_limits<double>::infinity() : t0;
  }
  target_t_ = t0;
  recountLocked();
}

double StepBarrier::time() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return time_;
}

void StepBarrier::setTickHandler(int id, std::function<void(double)> handler)
{
  std::lock_guard<std::mutex> lock(mutex_);
  if (Member* m = findLocked(id))
    m->on_tick = std::move(handler);
}

void StepBarrier::claim()
{
  std::lock_guard<std::mutex> lock(mutex_);
  claimed_ = true;
}

bool StepBarrier::claimed() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return claimed_;
}

std::vector<StepBarrier::LateJoin> StepBarrier::takeLateJoins()
{
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<LateJoin> out;
  out.swap(late_);
  return out;
}

void StepBarrier::tick(double t)
{
  // Handlers only enqueue work, so calling them under the lock keeps a member from leaving mid-call.
  std::lock_guard<std::mutex> lock(mutex_);
  const SteadyClock::time_point now = SteadyClock::now();
  for (int id : producers_)
  {
    Member& m = members_[id];
    // A producer that joined at t has completed t: its first step is the next one.
    if (m.on_tick && m.progress < t)
    {
      m.handed_t = t;
      m.handed_at = now;
      m.on_tick(t);
    }
  }
}

void StepBarrier::setTargetLocked(double t, double lag)
{
  if (t != target_t_ || lag != target_lag_)
  {
    target_t_ = t;
    target_lag_ = lag;
    recountLocked();
  }
}

bool StepBarrier::clear(double t, double lag)
{
  std::lock_guard<std::mutex> lock(mutex_);
  setTargetLocked(t, lag);
  return pending_ == 0;
}

bool StepBarrier::waitClear(double t, double lag, double timeout_s)
{
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(timeout_s));
  std::unique_lock<std::mutex> lock(mutex_);
  setTargetLocked(t, lag);
  // Rather than sleep until the members are done, do some of their work: the steps just handed out, a
  // sensor, a message.
  while (pending_ != 0 && helper_)
  {
    const std::function<bool()> help = helper_;
    lock.unlock();
    const bool helped = help();
    lock.lock();
    if (!helped || std::chrono::steady_clock::now() > deadline)
      break;
  }
  return changed_.wait_until(lock, deadline, [&] { return pending_ == 0; });
}

void StepBarrier::setHelper(std::function<bool()> helper)
{
  std::lock_guard<std::mutex> lock(mutex_);
  helper_ = std::move(helper);
}

std::size_t StepBarrier::size() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return present_;
}

}  // namespace romeo
