#include "romeo/core/devices/dcx/dcx_link.h"

#include <utility>

namespace romeo
{

StreamDcxLink::StreamDcxLink(Writer writer, std::size_t queue_limit)
  : writer_(std::move(writer)), queue_limit_(queue_limit == 0 ? 1 : queue_limit)
{
}

bool StreamDcxLink::sendSetpoint(const dcx::Setpoint& setpoint)
{
  const std::string line = dcx::encodeSetpoint(setpoint);
  // The writer may block on a slow port; holding the lock there would stall the reader thread.
  const bool ok = !line.empty() && writer_ && writer_(line);
  if (!ok)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ++send_failures_;
  }
  return ok;
}

std::optional<dcx::Feedback> StreamDcxLink::pollFeedback()
{
  std::lock_guard<std::mutex> lock(mutex_);
  if (queue_.empty())
    return std::nullopt;
  dcx::Feedback f = queue_.front();
  queue_.pop_front();
  return f;
}

void StreamDcxLink::receive(const char* data, std::size_t size)
{
  std::lock_guard<std::mutex> lock(mutex_);
  for (dcx::Message& m : parser_.feed(data, size))
  {
    if (const auto* f = std::get_if<dcx::Feedback>(&m))
    {
      if (queue_.size() >= queue_limit_)
      {
        // Keep the newest: encoder counts are cumulative, so the latest sample loses no distance.
        queue_.pop_front();
        ++dropped_;
      }
      queue_.push_back(*f);
    }
    else
    {
      ++ignored_setpoints_;
    }
  }
}

void StreamDcxLink::reset()
{
  std::lock_guard<std::mutex> lock(mutex_);
  parser_.reset();
  queue_.clear();
}

dcx::Stats StreamDcxLink::stats() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  dcx::Stats s = parser_.stats();
  // A set-point arriving at the host (a looped-back line) is well-formed but not for us.
  s.decoded -= ignored_setpoints_;
  s.ignored += ignored_setpoints_;
  return s;
}

std::uint64_t StreamDcxLink::dropped() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return dropped_;
}

std::uint64_t StreamDcxLink::sendFailures() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return send_failures_;
}

}  // namespace romeo
