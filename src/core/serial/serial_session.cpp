#include "romeo/core/serial/serial_session.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <stdexcept>

#include "romeo/core/common/config_check.h"
#include "romeo/core/serial/serial_port.h"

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
  if (!(std::isfinite(replay_rate) && replay_rate >= 0.0))
    throw ConfigError("replay_rate", "must be >= 0 (1: the captured timing, 0: as fast as possible)");
  if (!capture.empty() && !replay.empty())
    throw ConfigError("capture", "cannot record a replay: set either capture or replay");
  if (wait_for_subscribers && replay.empty())
    throw ConfigError("wait_for_subscribers", "applies to a replay only (set replay, or leave it false)");
}

SerialSession::SerialSession(const SerialSessionConfig& config, SerialDevice& device, Reporter reporter)
  : config_(config), device_(device), reporter_(std::move(reporter))
{
  if (!config_.replay.empty())
  {
    auto replay = std::make_unique<ReplayLine>(config_.replay, config_.replay_rate);
    replay_ = replay.get();
    line_ = std::move(replay);
  }
  else
  {
    line_ = std::make_unique<SerialPort>();
  }
  if (!config_.capture.empty())
  {
    capture_ = std::make_unique<CaptureWriter>(expandCapturePath(config_.capture, std::time(nullptr)),
                                               "port=" + config_.port + " baud=" + std::to_string(config_.baud));
    line_->setCapture(capture_.get());
  }
  line_path_ = replay_ ? config_.replay : config_.port;
  describe_ = replay_ ? line_->describe() : "port '" + config_.port + "'";
}

SerialSession::~SerialSession()
{
  stop();
  line_->setCapture(nullptr);
}

SessionStatus SerialSession::status() const
{
  SessionStatus s;
  {
    std::lock_guard<std::mutex> lock(status_mutex_);
    s = status_;
  }
  s.connections = connections_.load();
  s.bytes_read = line_->bytesRead();
  s.bytes_written = line_->bytesWritten();
  const std::int64_t last = last_data_ns_.load();
  if (last >= 0 && s.state == LineState::Connected)
    s.since_data = std::chrono::duration<double>(Clock::now().time_since_epoch() - std::chrono::nanoseconds(last)).count();
  return s;
}

std::optional<ModemLines> SerialSession::modemLines()
{
  std::lock_guard<std::mutex> lock(port_mutex_);
  return line_->isOpen() ? line_->modemLines() : std::nullopt;
}

std::optional<CaptureStatus> SerialSession::capture() const
{
  if (!capture_)
    return std::nullopt;
  CaptureStatus c;
  c.path = capture_->path();
  c.records = capture_->records();
  c.bytes = capture_->bytes();
  c.error = capture_->error();
  return c;
}

std::optional<ReplayStats> SerialSession::replay() const
{
  if (!replay_)
    return std::nullopt;
  return replay_->stats();
}

void SerialSession::setState(LineState state)
{
  std::lock_guard<std::mutex> lock(status_mutex_);
  status_.state = state;
}

void SerialSession::start(std::function<bool()> ready)
{
  if (thread_.joinable())
    return;
  ready_ = config_.wait_for_subscribers ? std::move(ready) : std::function<bool()>();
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
  line_->interrupt();
  if (thread_.joinable())
    thread_.join();
}

bool SerialSession::write(const std::string& bytes)
{
  std::lock_guard<std::mutex> lock(port_mutex_);
  if (!connected_ || !line_->isOpen())
    return false;
  try
  {
    // Short: a controller's set-point is worth nothing late; the reader notices a dead line.
    line_->write(bytes, 0.1);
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
  {
    std::lock_guard<std::mutex> lock(status_mutex_);
    status_.message = message;
    status_.retry_in = retry_in;
    switch (event)
    {
      case SessionEvent::Waiting:
        status_.state = LineState::Waiting;
        break;
      case SessionEvent::Connected:
        status_.state = LineState::Connected;
        status_.failures = 0;
        break;
      case SessionEvent::Finished:
        status_.state = LineState::Finished;
        break;
      case SessionEvent::Lost:
      case SessionEvent::Silent:
        ++status_.losses;
        [[fallthrough]];
      case SessionEvent::OpenFailed:
      case SessionEvent::ConfigureFailed:
        status_.state = LineState::Retrying;
        status_.last_failure = event;
        ++status_.failures;
        break;
    }
  }
  if (reporter_)
    reporter_(event, message, retry_in);
}

void SerialSession::run()
{
  if (ready_)
    while (!ready_())
      if (!pause(0.02))
        return;
  Backoff backoff(config_.backoff);
  while (!stop_)
  {
    const double retry_in = session(backoff);
    {
      std::lock_guard<std::mutex> lock(port_mutex_);
      connected_ = false;
      last_data_ns_ = -1;
      std::string why;
      {
        std::lock_guard<std::mutex> status_lock(status_mutex_);
        why = stop_ ? std::string("stopped") : status_.message;
        status_.baud = 0;
      }
      line_->close(why);
    }
    device_.reset();
    if (finished_)
      break;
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
    line_->open(config_.port, config_.baud);
  }
  catch (const LineEnded& e)
  {
    finished_ = true;
    report(SessionEvent::Finished, e.what(), 0.0);
    return 0.0;
  }
  catch (const SerialError& e)
  {
    const double d = backoff.next();
    // Before the first connection and within the grace, a missing port is the emulator still starting.
    const bool early = connections_ == 0 && Clock::now() - started_ < std::chrono::duration<double>(config_.open_grace);
    report(early ? SessionEvent::Waiting : SessionEvent::OpenFailed, e.what() + retryText(d), d);
    return d;
  }
  {
    std::lock_guard<std::mutex> lock(status_mutex_);
    status_.state = LineState::Configuring;
    status_.baud = line_->baud();
  }
  try
  {
    device_.configure(*line_, stop_);
    line_->configured();
  }
  catch (const LineEnded& e)
  {
    finished_ = true;
    report(SessionEvent::Finished, e.what(), 0.0);
    return 0.0;
  }
  catch (const std::exception& e)
  {
    if (stop_)
      return 0.0;
    const double d = backoff.next();
    report(SessionEvent::ConfigureFailed, describe_ + ": device did not come up: " + e.what() + retryText(d), d);
    return d;
  }
  connected_ = true;
  ++connections_;
  {
    std::lock_guard<std::mutex> lock(status_mutex_);
    status_.baud = line_->baud();
  }
  report(SessionEvent::Connected, describe_ + ": connected at " + std::to_string(line_->baud()) + " baud", 0.0);
  char buffer[4096];
  Clock::time_point last_data = Clock::now();
  bool healthy = false;
  while (!stop_)
  {
    std::size_t n = 0;
    try
    {
      n = line_->read(buffer, sizeof(buffer), config_.read_timeout);
    }
    catch (const LineEnded& e)
    {
      finished_ = true;
      report(SessionEvent::Finished, e.what(), 0.0);
      return 0.0;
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
      last_data_ns_ = std::chrono::duration_cast<std::chrono::nanoseconds>(now.time_since_epoch()).count();
      device_.receive(buffer, n);
      continue;
    }
    device_.idle();
    // A replay's silences are the recorded ones, with their 'C' record where the live line was reopened.
    if (config_.data_timeout > 0.0 && !replay_ &&
        now - last_data > std::chrono::duration<double>(config_.data_timeout))
    {
      const double d = backoff.next();
      char what[96];
      std::snprintf(what, sizeof(what), "no data for %.1f s (wrong baud rate? device off?); reopening in %.1f s",
                    config_.data_timeout, d);
      report(SessionEvent::Silent, describe_ + ": " + what, d);
      return d;
    }
  }
  return 0.0;
}

}  // namespace romeo
