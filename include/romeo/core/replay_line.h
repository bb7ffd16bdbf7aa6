// A recorded capture (line_capture.h) played back as a line, so a driver reads it exactly as it read the
// live port (velodyne_driver's InputPCAP). What replay means (docs/protocols.md, "Replaying a capture"):
//  - open() starts the capture's next session (its next 'O' record); after the last one it throws
//    LineEnded. A 'C' record is the line lost at that point: read() throws SerialError, the driver
//    resets and reopens as it did live.
//  - read() returns the 'R' records, chunked as the live reads returned them, at their captured spacing
//    divided by `rate` (0: as fast as the driver reads), and times out (returns 0) where an 'I' record
//    says the live read did and nowhere else while streaming, so a parser's idle() runs where it ran
//    live, at any rate.
//  - The driver's writes go nowhere. During the start-up (until configured()), each 'W' and 'B' record
//    waits for the driver's own write or baud change, so replies follow the requests that caused them
//    whatever the pace; a write that differs from the recorded one is counted. After the start-up 'W'
//    and 'B' records are skipped (a DCX's set-points come from its own timer).
// POSIX, ROS-free.
#ifndef ROMEO_CORE_REPLAY_LINE_H
#define ROMEO_CORE_REPLAY_LINE_H

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "romeo/core/line_capture.h"
#include "romeo/core/serial_line.h"

namespace romeo
{

/// How a replay is going.
struct ReplayStats
{
  std::uint64_t records_total = 0;     ///< in the capture when the replay started
  std::uint64_t records_played = 0;    ///< passed so far, of every kind
  std::uint64_t bytes_delivered = 0;   ///< 'R' bytes handed to the driver
  std::uint64_t writes_discarded = 0;  ///< the driver's writes (sent nowhere)
  std::uint64_t write_mismatches = 0;  ///< start-up writes that differ from the recorded ones
  std::uint64_t baud_mismatches = 0;   ///< start-up baud changes that differ from the recorded ones
  bool finished = false;               ///< every record played
};

class ReplayLine : public SerialLine
{
public:
  /// Reads and checks the whole capture now (throws CaptureError naming the file and offset); plays
  /// the records it held at this moment. rate: >0 the captured pace times rate; 0 as fast as possible.
  ReplayLine(const std::string& capture_path, double rate);
  ~ReplayLine() override;

  bool isOpen() const override;
  const std::string& path() const override { return path_; }
  int baud() const override;
  void flushInput() override {}  // the capture holds only what was read after any flush
  std::string describe() const override { return "replay '" + path_ + "'"; }
  void interrupt() override;
  ReplayStats stats() const;
  double rate() const { return rate_; }

protected:
  void doOpen(const std::string& path, int baud) override;
  void doClose() override;
  void doSetBaud(int baud) override;
  std::size_t doRead(char* buffer, std::size_t size, double timeout_s) override;
  void doWrite(const char* data, std::size_t size, double timeout_s) override;
  void doConfigured() override;

private:
  using Clock = std::chrono::steady_clock;

  /// The record at the cursor, read on demand; nullptr at the end.
  const CaptureRecord* peek();
  void consume();
  /// Wall time at which a record of capture time t is due.
  Clock::time_point due(std::int64_t t_ns) const;
  void anchor(Clock::time_point wall, std::int64_t t_ns);
  /// Sleeps until `until` unless interrupted; false if interrupted.
  bool sleepUntil(Clock::time_point until);
  [[noreturn]] void ended();

  std::string path_;
  double rate_;
  std::unique_ptr<CaptureReader> reader_;
  std::optional<CaptureRecord> next_;
  bool at_end_ = false;

  mutable std::mutex mutex_;  ///< stats_, open_, baud_: read from other threads
  std::condition_variable wake_;
  bool interrupted_ = false;  ///< sticky: the session is stopping
  ReplayStats stats_;
  bool open_ = false;
  int baud_ = 0;

  // Reader thread only (the session's):
  bool streaming_ = false;           ///< configured(): 'W'/'B' records no longer wait
  std::deque<std::string> writes_;   ///< start-up writes not yet matched with a 'W' record
  std::deque<int> bauds_;            ///< start-up baud changes not yet matched with a 'B' record
  std::size_t chunk_pos_ = 0;        ///< bytes of the current 'R' record already delivered
  Clock::time_point anchor_wall_;
  std::int64_t anchor_ns_ = 0;
};

}  // namespace romeo

#endif  // ROMEO_CORE_REPLAY_LINE_H
