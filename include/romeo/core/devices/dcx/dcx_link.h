// The host's view of the DCX motion controller: send a set-point, poll feedback. The hardware side
// implements it; StreamDcxLink is the implementation over any byte stream (serial port, pty) that
// speaks the line protocol of dcx_protocol.h. ROS-free.
#ifndef ROMEO_CORE_DEVICES_DCX_DCX_LINK_H
#define ROMEO_CORE_DEVICES_DCX_DCX_LINK_H

#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <mutex>
#include <optional>
#include <string>

#include "romeo/core/devices/dcx/dcx_protocol.h"

namespace romeo
{

/// A connection to a DCX controller.
class DcxLink
{
public:
  virtual ~DcxLink() = default;
  /// Sends one set-point; false if it could not be sent (non-finite value, link down).
  virtual bool sendSetpoint(const dcx::Setpoint& setpoint) = 0;
  /// The oldest feedback received and not yet polled, if any; never blocks.
  virtual std::optional<dcx::Feedback> pollFeedback() = 0;
};

/// DcxLink over a byte stream. Writing goes through the writer given at construction; the reader
/// (typically a serial-port thread) hands every received chunk to receive(). receive() and
/// pollFeedback() may run on different threads; sendSetpoint() calls the writer on the caller's
/// thread without holding the internal lock.
class StreamDcxLink : public DcxLink
{
public:
  /// Writes all bytes or returns false.
  using Writer = std::function<bool(const std::string& bytes)>;

  /// queue_limit: feedback kept for polling; when full the oldest is dropped (and counted).
  explicit StreamDcxLink(Writer writer, std::size_t queue_limit = 64);

  bool sendSetpoint(const dcx::Setpoint& setpoint) override;
  std::optional<dcx::Feedback> pollFeedback() override;

  /// The ingestion point: bytes read from the stream, any chunking. Set-points echoed back or other
  /// sentences are counted as ignored.
  void receive(const char* data, std::size_t size);
  /// Drops a partial line and queued feedback, e.g. after the port was reopened.
  void reset();

  /// Parser counters (framing and decoding).
  dcx::Stats stats() const;
  /// Feedback dropped because the queue was full.
  std::uint64_t dropped() const;
  /// Set-points the writer refused or that could not be encoded.
  std::uint64_t sendFailures() const;

private:
  Writer writer_;
  std::size_t queue_limit_;
  mutable std::mutex mutex_;
  dcx::Parser parser_;
  std::deque<dcx::Feedback> queue_;
  std::uint64_t dropped_ = 0;
  std::uint64_t ignored_setpoints_ = 0;
  std::uint64_t send_failures_ = 0;
};

}  // namespace romeo

#endif  // ROMEO_CORE_DEVICES_DCX_DCX_LINK_H
