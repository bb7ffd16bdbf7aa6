// Writes messages onto an emulated line no faster than the line's baud rate would carry them, from a
// thread of its own: a 361-value SICK scan at 38400 baud leaves over 0.19 s, as on the real wire, even
// though a pseudo-terminal would take it at once. ROS-free.
#ifndef ROMEO_CORE_SERIAL_PACED_WRITER_H
#define ROMEO_CORE_SERIAL_PACED_WRITER_H

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

namespace romeo
{

/// A bounded queue of messages drained by a writer thread in slices of about kSlice seconds of line
/// time each, scheduled on the steady clock so the mean rate is exactly baud / 10 bytes per second.
class PacedWriter
{
public:
  /// Line time per slice (s): the granularity with which bytes reach the reader.
  static constexpr double kSlice = 0.005;
  /// A writer this far behind its schedule (s; a stalled thread) starts afresh instead of bursting.
  static constexpr double kMaxLag = 0.02;

  /// Receives each slice when it is due (on the writer thread).
  using Sink = std::function<void(const char* data, std::size_t size)>;

  /// baud: bit/s (8N1, 10 bits a byte), > 0; queue_limit: messages waiting, >= 1.
  PacedWriter(Sink sink, int baud, std::size_t queue_limit);
  /// Stops the thread (within one slice) and drops what is queued.
  ~PacedWriter();
  /// The same, ahead of destruction: the sink is not called after stop() returns. Idempotent.
  void stop();
  PacedWriter(const PacedWriter&) = delete;
  PacedWriter& operator=(const PacedWriter&) = delete;

  /// Queues a message. baud_after > 0 becomes the line speed once its last byte is out (a device
  /// answering a baud change at the old rate). Returns false when the queue was full: the oldest
  /// waiting message was dropped to make room (counted in dropped()).
  bool push(std::string bytes, int baud_after = 0);
  /// Drops every waiting message (not the one on the wire).
  void clear();
  /// True while a message is waiting or on the wire.
  bool busy() const;
  /// Current line speed, bit/s.
  int baud() const { return baud_.load(); }
  /// Sets the line speed now.
  void setBaud(int baud);
  /// Messages dropped because the queue was full.
  std::uint64_t dropped() const;
  /// Bytes handed to the sink.
  std::uint64_t written() const;

private:
  struct Message
  {
    std::string bytes;
    int baud_after = 0;
  };
  void run();

  Sink sink_;
  std::size_t queue_limit_;
  std::atomic<int> baud_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<Message> queue_;
  bool writing_ = false;
  bool stop_ = false;
  std::uint64_t dropped_ = 0;
  std::uint64_t written_ = 0;
  std::thread thread_;
};

}  // namespace romeo

#endif  // ROMEO_CORE_SERIAL_PACED_WRITER_H
