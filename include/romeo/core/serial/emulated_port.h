// The device end of an emulated serial line, as an emulator uses it: a pseudo-terminal with a stable
// symlink (e.g. /tmp/romeo1_gps -> /dev/pts/3) that a driver opens like a real port, output paced at
// the device's baud rate, and input read on a thread of its own. It can be unplugged (close) and
// plugged in again (open) to exercise a driver's reconnection. POSIX, ROS-free.
#ifndef ROMEO_CORE_SERIAL_EMULATED_PORT_H
#define ROMEO_CORE_SERIAL_EMULATED_PORT_H

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "romeo/core/serial/paced_writer.h"
#include "romeo/core/serial/pseudo_terminal.h"

namespace romeo
{

/// Line settings of an emulated device; field names are the ROS parameter names.
struct EmulatedPortConfig
{
  std::string port;              ///< symlink to the slave, the path the driver opens (empty: none)
  int baud = 9600;               ///< the device's line speed, bit/s (8N1): pacing, and what the host must set
  std::size_t queue_limit = 8;   ///< messages waiting for the line; beyond, the oldest is dropped

  /// Throws ConfigError naming the first offending parameter.
  void validate() const;
};

/// What happened to the bytes.
struct EmulatedPortStats
{
  std::uint64_t messages_dropped = 0;  ///< the line could not keep up (PacedWriter queue full)
  std::uint64_t bytes_sent = 0;        ///< written to the host
  std::uint64_t bytes_unheard = 0;     ///< lost: no host had the port open, or its buffer was full
  std::uint64_t bytes_received = 0;    ///< from the host, passed to the receiver
  std::uint64_t bytes_garbled = 0;     ///< either way while the host's baud differed from the device's
};

/// One emulated line.
class EmulatedPort
{
public:
  /// Called on the reader thread with the bytes the host sent.
  using Receiver = std::function<void(const char* data, std::size_t size)>;

  /// config must have passed validate(). Nothing is opened until open().
  EmulatedPort(const EmulatedPortConfig& config, Receiver receiver);
  /// Closes the line (removing the symlink) and joins the threads.
  ~EmulatedPort();
  EmulatedPort(const EmulatedPort&) = delete;
  EmulatedPort& operator=(const EmulatedPort&) = delete;

  /// Plugs the device in: a new pseudo-terminal and the symlink to it. Throws SerialError.
  void open();
  /// Unplugs it: the host sees a hang-up, the symlink goes, queued output is dropped.
  void close();
  bool isOpen() const;
  /// The slave's path (e.g. /dev/pts/3); empty while closed.
  std::string slavePath() const;
  /// True while a host has the port open.
  bool listening() const;

  /// Queues bytes for the host, paced at baud(); baud_after > 0 switches the device's speed after
  /// them. False when the line could not keep up and the oldest waiting message was dropped.
  bool send(std::string bytes, int baud_after = 0);
  /// True while output is waiting or on the wire (a device that skips data when busy asks this).
  bool busy() const { return writer_->busy(); }
  /// The device's line speed now, bit/s.
  int baud() const { return writer_->baud(); }
  EmulatedPortStats stats() const;

private:
  void deliver(const char* data, std::size_t size);  // writer thread
  void readLoop();                                    // reader thread
  bool hostMatches() const;                           // call with mutex_ held

  EmulatedPortConfig config_;
  Receiver receiver_;
  mutable std::mutex mutex_;
  std::unique_ptr<PseudoTerminal> pty_;
  EmulatedPortStats stats_;
  std::atomic<bool> stop_{ false };
  std::unique_ptr<PacedWriter> writer_;
  std::thread reader_;
};

}  // namespace romeo

#endif  // ROMEO_CORE_SERIAL_EMULATED_PORT_H
