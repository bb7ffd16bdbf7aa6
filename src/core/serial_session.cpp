#include "romeo/core/serial_session.h"

#include <chrono>
#include <cstdio>
#include <stdexcept>

#include "romeo/core/config_check.h"

namespace romeo
{
namespace
{
using Clock = std::chrono::steady_clock;

std::string retryText(double s)
{
  char buf[48];
  std::snprintf(buf, sizeof(buf), "; retrying in %.1f s", s);
  return buf;
}
}  // namespace

void SerialSessionConfig::validate() const
{
  requireNonEmpty("port", port);
  requireBaud("baud", baud);
  backoff.validate();
  requireNonNegative("data_timeout", data_timeout);
  requireNonNegative("open_grace", open_grace);
  requirePositive("error_repeat", error_repeat);
  requireInRange("read_timeout", read_timeout, 0.001, 1.0);
  if (data_timeout > 0.0 && data_timeout < read_timeout)
    throw ConfigError("data_timeout", "must be 0 (never) or >= read_timeout");
}

SerialSession::SerialSession(const SerialSessionConfig& config, SerialDevice& device, Reporter reporter)
  : config_(config), device_(device), reporter_(std::move(reporter))
{
}

SerialSession::~SerialSession()
{
  stop();
}

void SerialSession::start()
{
  if (thread_.joinable())
    return;
  stop_ = false;
  started_ = Clock::now();
  thread_ = std::thread([this] { run(); });
}

void SerialSession::stop()
{
  {
    std::lock_guard<std::mutex> lock(wait_mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable())
    thread_.join();
}

bool SerialSession::write(const std::string& bytes)
{
  std::lock_guard<std::mutex> lock(port_mutex_);
  if (!connected_ || !port_.isOpen())
    return false;
  try
  {
    // Short: a controller's set-point is worth nothing late; the reader notices a dead line.
    port_.write(bytes, 0.1);
    return true;
  }
  catch (const SerialError&)
  {
    return false;
  }
}

bool SerialSession::pause(double s)
{
  std::unique_lock<std::mutex> lock(wait_mutex_);
  return !wake_.wait_for(lock, std::chrono::duration<double>(s), [this] { return stop_.load(); });
}

void SerialSession::report(SessionEvent event, const std::string& message, double retry_in)
{
  if (reporter_)
    reporter_(event, message, retry_in);
}

void SerialSession::run()
{
  Backoff backoff(config_.backoff);
  while (!stop_)
  {
    const double retry_in = session(backoff);
    {
      std::lock_guard<std::mutex> lock(port_mutex_);
      connected_ = false;
      port_.close();
    }
    device_.reset();
    if (retry_in > 0.0)
      pause(retry_in);
  }
}

// One attempt: open, configure, read until the line dies or the session stops. Returns the back-off
// delay to wait before the next attempt (0 when stopping).
double SerialSession::session(Backoff& backoff)
{
  try
  {
    std::lock_guard<std::mutex> lock(port_mutex_);
    port_.open(config_.port, config_.baud);
  }
  catch (const SerialError& e)
  {
    const double d = backoff.next();
    // Before the first connection and within the grace, a missing port is the emulator still starting.
    const bool early = connections_ == 0 && Clock::now() - started_ < std::chrono::duration<double>(config_.open_grace);
    report(early ? SessionEvent::Waiting : SessionEvent::OpenFailed, e.what() + retryText(d), d);
    return d;
  }
  try
  {
    device_.configure(port_, stop_);
  }
  catch (const std::exception& e)
  {
    if (stop_)
      return 0.0;
    const double d = backoff.next();
    report(SessionEvent::ConfigureFailed,
           "port '" + config_.port + "': device did not come up: " + e.what() + retryText(d), d);
    return d;
  }
  connected_ = true;
  ++connections_;
  report(SessionEvent::Connected,
         "port '" + config_.port + "': connected at " + std::to_string(port_.baud()) + " baud", 0.0);
  char buffer[4096];
  Clock::time_point last_data = Clock::now();
  bool healthy = false;
  while (!stop_)
  {
    std::size_t n = 0;
    try
    {
      n = port_.read(buffer, sizeof(buffer), config_.read_timeout);
    }
    catch (const SerialError& e)
    {
      const double d = backoff.next();
      report(SessionEvent::Lost, e.what() + retryText(d), d);
      return d;
    }
    const Clock::time_point now = Clock::now();
    if (n > 0)
    {
      // Data is the evidence of a working line: only then may the next failure retry quickly.
      if (!healthy)
        backoff.reset();
      healthy = true;
      last_data = now;
      device_.receive(buffer, n);
      continue;
    }
    device_.idle();
    if (config_.data_timeout > 0.0 && now - last_data > std::chrono::duration<double>(config_.data_timeout))
    {
      const double d = backoff.next();
      char what[96];
      std::snprintf(what, sizeof(what), "no data for %.1f s (wrong baud rate? device off?); reopening in %.1f s",
                    config_.data_timeout, d);
      report(SessionEvent::Silent, "port '" + config_.port + "': " + what, d);
      return d;
    }
  }
  return 0.0;
}

}  // namespace romeo
