#include "romeo/core/control/run_control.h"

#include <algorithm>

#include "romeo/core/common/config_check.h"

namespace romeo
{

void RunControlConfig::validate() const
{
  requireInRange("control_timeout", control_timeout, 0.1, 3600.0);
}

RunControl::RunControl(const RunControlConfig& config) : config_(config), progress_at_(SteadyClock::now())
{
  config_.validate();
}

bool RunControl::decide(std::int64_t k)
{
  std::lock_guard<std::mutex> lock(mutex_);
  decided_ = k;
  progress_at_ = SteadyClock::now();
  changed_.notify_all();
  return k >= stop_at_ || reset_asked_;
}

RunControl::Release RunControl::hold(std::int64_t k, const std::atomic<bool>& stop)
{
  std::unique_lock<std::mutex> lock(mutex_);
  held_ = true;
  held_at_ = k;
  progress_at_ = SteadyClock::now();
  changed_.notify_all();
  // A resume that came between decide(k) and here releases the clock at once.
  while ((stop_at_ <= k || reset_asked_) && !shutdown_ && !stop)
  {
    if (reset_asked_)
      return Release::Reset;  // still held: restarted() ends the hold
    changed_.wait_for(lock, std::chrono::milliseconds(50));
  }
  held_ = false;
  // The clock leaves the hold now: a request's wait for progress starts here, not at the hold.
  progress_at_ = SteadyClock::now();
  changed_.notify_all();
  return shutdown_ || stop ? Release::Stop : Release::Run;
}

std::optional<std::uint64_t> RunControl::resetSeed() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return reset_seed_;
}

void RunControl::restarted(const std::string& problems)
{
  std::lock_guard<std::mutex> lock(mutex_);
  reset_asked_ = false;
  reset_problems_ = problems;
  ++runs_;
  held_ = false;
  held_at_ = -1;
  decided_ = -1;
  stop_at_ = 0;  // the new run holds once its first tick is complete
  progress_at_ = SteadyClock::now();
  changed_.notify_all();
}

RunControl::Answer RunControl::reset(const std::optional<std::uint64_t>& seed)
{
  std::unique_lock<std::mutex> lock(mutex_);
  const std::uint64_t run = runs_;
  reset_asked_ = true;
  reset_seed_ = seed;
  changed_.notify_all();
  return waitLocked(lock, "the reset stays requested", [&](Answer& a) {
    if (runs_ > run && held_ && held_at_ == 0)
    {
      a.ok = reset_problems_.empty();
      a.held = 0;
      a.message = a.ok ? "started over" : "started over, but " + reset_problems_;
      return true;
    }
    if (runs_ > run && stop_at_ != 0)
    {
      a.message = "started over, but superseded before the new run's first tick held";
      return true;
    }
    return false;
  });
}

std::int64_t RunControl::nextHoldableLocked() const
{
  if (held_)
    return held_at_;
  // The last decided tick holds already if it was decided so; otherwise it is on its way out.
  return decided_ >= stop_at_ ? decided_ : decided_ + 1;
}

RunControl::Answer RunControl::pause()
{
  std::unique_lock<std::mutex> lock(mutex_);
  if (held_ && stop_at_ <= held_at_)
  {
    Answer a;
    a.ok = true;
    a.held = held_at_;
    a.message = "already held";
    return a;
  }
  const std::int64_t target = nextHoldableLocked();
  stop_at_ = std::min(stop_at_, target);
  changed_.notify_all();
  return waitHeldLocked(lock, stop_at_, -1);
}

RunControl::Answer RunControl::resume()
{
  std::lock_guard<std::mutex> lock(mutex_);
  Answer a;
  a.ok = true;
  if (held_)
  {
    a.message = "resumed from tick " + std::to_string(held_at_);
    a.from = held_at_;
  }
  else if (stop_at_ != kFree)
    a.message = "running; the hold asked for at tick " + std::to_string(stop_at_) + " is cancelled";
  else
    a.message = "already running";
  stop_at_ = kFree;
  changed_.notify_all();
  return a;
}

RunControl::Answer RunControl::step(std::int64_t n)
{
  std::unique_lock<std::mutex> lock(mutex_);
  if (n < 0)
  {
    Answer a;
    a.message = "steps must be >= 0";
    return a;
  }
  const std::int64_t from = nextHoldableLocked();
  stop_at_ = from + n;
  changed_.notify_all();
  return waitHeldLocked(lock, from + n, from);
}

RunControl::Answer RunControl::waitHeldLocked(std::unique_lock<std::mutex>& lock, std::int64_t target,
                                              std::int64_t from)
{
  Answer answer = waitLocked(lock, "the hold at tick " + std::to_string(target) + " stays requested", [&](Answer& a) {
    if (held_ && held_at_ == target && stop_at_ == target)
    {
      a.ok = true;
      a.held = target;
      return true;
    }
    if (stop_at_ != target)
    {
      a.message = "superseded before tick " + std::to_string(target) + " was reached: " +
                  (stop_at_ == kFree ? std::string("resumed") : "now holding at tick " + std::to_string(stop_at_));
      return true;
    }
    return false;
  });
  answer.from = from;
  return answer;
}

template <typename Settled>
RunControl::Answer RunControl::waitLocked(std::unique_lock<std::mutex>& lock, const std::string& stays,
                                          Settled settled)
{
  Answer a;
  const auto timeout = std::chrono::duration_cast<SteadyClock::duration>(
      std::chrono::duration<double>(config_.control_timeout));
  const auto asked = SteadyClock::now();
  while (true)
  {
    if (shutdown_)
    {
      a.message = "the clock is shutting down";
      return a;
    }
    if (settled(a))
      return a;
    if (SteadyClock::now() - std::max(progress_at_, asked) > timeout)
    {
      a.message = "the clock has made no progress for " + std::to_string(config_.control_timeout) +
                  " s (control_timeout; time not started yet, or held by a member of the lockstep: its hold report "
                  "names it); " + stays;
      return a;
    }
    changed_.wait_for(lock, std::chrono::milliseconds(50));
  }
}

void RunControl::shutdown()
{
  std::lock_guard<std::mutex> lock(mutex_);
  shutdown_ = true;
  changed_.notify_all();
}

bool RunControl::held() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return held_;
}

std::int64_t RunControl::holdsAt() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return stop_at_ == kFree ? -1 : stop_at_;
}

}  // namespace romeo
