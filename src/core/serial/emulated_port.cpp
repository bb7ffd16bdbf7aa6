#include "romeo/core/serial/emulated_port.h"

#include <poll.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>

#include "romeo/core/common/config_check.h"
#include "romeo/core/serial/serial_port.h"

namespace romeo
{
namespace
{
// How long the reader waits in one poll (ms), and pauses while no host is there (it would spin on
// the hang-up otherwise).
constexpr int kPollMs = 20;
}  // namespace

void EmulatedPortConfig::validate() const
{
  requireBaud("baud", baud);
  if (queue_limit < 1 || queue_limit > 1000)
    throw ConfigError("queue_limit", "must be within [1, 1000] (got " + std::to_string(queue_limit) + ")");
  if (!port.empty() && port.front() != '/')
    throw ConfigError("port", "must be an absolute path (got '" + port + "')");
}

EmulatedPort::EmulatedPort(const EmulatedPortConfig& config, Receiver receiver)
  : config_(config), receiver_(std::move(receiver))
{
  writer_ = std::make_unique<PacedWriter>([this](const char* d, std::size_t n) { deliver(d, n); }, config_.baud,
                                          config_.queue_limit);
  reader_ = std::thread([this] { readLoop(); });
}

EmulatedPort::~EmulatedPort()
{
  // Both threads call back into this object (the writer's sink reads writer_->baud()): stop them
  // while everything they use still exists.
  stop_ = true;
  reader_.join();
  writer_->stop();
  close();
}

void EmulatedPort::open()
{
  auto pty = std::make_unique<PseudoTerminal>(config_.baud);
  if (!config_.port.empty())
    replaceSymlink(config_.port, pty->slavePath());
  std::lock_guard<std::mutex> lock(mutex_);
  pty_ = std::move(pty);
}

void EmulatedPort::close()
{
  std::unique_ptr<PseudoTerminal> old;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    old = std::move(pty_);
  }
  writer_->clear();
  if (old && !config_.port.empty())
    removeSymlinkTo(config_.port, old->slavePath());
  // `old` closes the master here: the host's next read sees the hang-up.
}

bool EmulatedPort::isOpen() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return pty_ != nullptr;
}

std::string EmulatedPort::slavePath() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return pty_ ? pty_->slavePath() : std::string();
}

bool EmulatedPort::listening() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return pty_ && pty_->listening();
}

bool EmulatedPort::send(std::string bytes, int baud_after)
{
  const bool room = writer_->push(std::move(bytes), baud_after);
  if (!room)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ++stats_.messages_dropped;
  }
  return room;
}

EmulatedPortStats EmulatedPort::stats() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return stats_;
}

bool EmulatedPort::hostMatches() const
{
  // A pty carries bytes at any speed; a real line garbles them when the two ends disagree. The
  // pair shares one termios, so the host's setting is visible here.
  return pty_->hostBaud() == writer_->baud();
}

void EmulatedPort::deliver(const char* data, std::size_t size)
{
  std::lock_guard<std::mutex> lock(mutex_);
  if (!pty_ || !pty_->listening())
  {
    stats_.bytes_unheard += size;  // nobody on the line: the bytes are lost, as on a real wire
    return;
  }
  if (!hostMatches())
  {
    stats_.bytes_garbled += size;
    return;
  }
  const ssize_t n = ::write(pty_->master(), data, size);
  const std::size_t sent = n > 0 ? static_cast<std::size_t>(n) : 0;
  stats_.bytes_sent += sent;
  stats_.bytes_unheard += size - sent;  // the host's buffer is full: it is not reading
}

void EmulatedPort::readLoop()
{
  char buffer[1024];
  while (!stop_)
  {
    int fd = -1;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (pty_)
        fd = pty_->master();
    }
    pollfd p{ fd, POLLIN, 0 };
    // With no terminal, poll() on -1 just waits; with no host, it returns at once with POLLHUP.
    const int r = poll(&p, 1, kPollMs);
    if (r > 0 && (p.revents & POLLIN) == 0)
      poll(nullptr, 0, kPollMs);
    if (r <= 0 || (p.revents & POLLIN) == 0)
      continue;
    std::size_t got = 0;
    bool garbled = false;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      // The terminal may have been replaced while we polled: read only from the current one.
      if (!pty_ || pty_->master() != fd)
        continue;
      const ssize_t n = ::read(fd, buffer, sizeof(buffer));
      if (n <= 0)
        continue;
      got = static_cast<std::size_t>(n);
      garbled = !hostMatches();
      (garbled ? stats_.bytes_garbled : stats_.bytes_received) += got;
    }
    if (!garbled && receiver_)
      receiver_(buffer, got);
  }
}

}  // namespace romeo
