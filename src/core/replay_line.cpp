#include "romeo/core/replay_line.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <thread>

#include "romeo/core/config_check.h"

namespace romeo
{

ReplayLine::ReplayLine(const std::string& capture_path, double rate) : path_(capture_path), rate_(rate)
{
  if (!(std::isfinite(rate) && rate >= 0.0))
    throw ConfigError("replay_rate", "must be >= 0 (0: as fast as possible; got " + std::to_string(rate) + ")");
  // The whole file is checked before anything plays: a bad capture is refused at the start, with its
  // offset, rather than half-replayed. Records appended later (a capture still being written) are not played.
  const CaptureSummary summary = scanCapture(capture_path);
  if (summary.sessions == 0)
    throw CaptureError("capture '" + capture_path + "': holds no opened line ('O' record): nothing to replay");
  stats_.records_total = summary.records;
  reader_ = std::make_unique<CaptureReader>(capture_path, summary.size);
}

ReplayLine::~ReplayLine() = default;

bool ReplayLine::isOpen() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return open_;
}

int ReplayLine::baud() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return baud_;
}

ReplayStats ReplayLine::stats() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return stats_;
}

const CaptureRecord* ReplayLine::peek()
{
  if (!next_ && !at_end_)
  {
    try
    {
      next_ = reader_->next();
    }
    catch (const CaptureError& e)
    {
      // Only an I/O error can get here (the file was checked): the replay cannot go on.
      at_end_ = true;
      throw LineEnded(e.what());
    }
    at_end_ = !next_;
  }
  return next_ ? &*next_ : nullptr;
}

void ReplayLine::consume()
{
  next_.reset();
  std::lock_guard<std::mutex> lock(mutex_);
  ++stats_.records_played;
}

ReplayLine::Clock::time_point ReplayLine::due(std::int64_t t_ns) const
{
  if (rate_ <= 0.0)
    return Clock::time_point::min();
  // A clock stepped back on the recorder gives a negative gap: played at once.
  const double s = std::max<std::int64_t>(0, t_ns - anchor_ns_) * 1e-9 / rate_;
  return anchor_wall_ + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
}

void ReplayLine::anchor(Clock::time_point wall, std::int64_t t_ns)
{
  anchor_wall_ = wall;
  anchor_ns_ = t_ns;
}

void ReplayLine::ended()
{
  at_end_ = true;
  std::uint64_t played;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stats_.finished = true;
    open_ = false;
    played = stats_.records_played;
  }
  throw LineEnded(describe() + ": end of the capture (" + std::to_string(played) + " records played)");
}

void ReplayLine::doOpen(const std::string&, int)
{
  // The capture's next session: anything before its 'O' (the rest of a session the driver left) is skipped.
  for (;;)
  {
    const CaptureRecord* r = peek();
    if (!r)
      ended();
    if (r->kind == CaptureKind::Opened)
      break;
    consume();
  }
  const int baud = captureBaudOf(*next_);
  anchor(Clock::now(), next_->time_ns);
  consume();
  chunk_pos_ = 0;
  std::lock_guard<std::mutex> lock(mutex_);
  streaming_ = false;
  writes_.clear();
  bauds_.clear();
  open_ = true;
  baud_ = baud;
}

void ReplayLine::doClose()
{
  std::lock_guard<std::mutex> lock(mutex_);
  open_ = false;
}

void ReplayLine::doSetBaud(int baud)
{
  std::lock_guard<std::mutex> lock(mutex_);
  baud_ = baud;
  if (!streaming_)
    bauds_.push_back(baud);
}

void ReplayLine::doWrite(const char* data, std::size_t size, double)
{
  std::lock_guard<std::mutex> lock(mutex_);
  if (!open_)
    throw SerialError(describe() + ": not open");
  ++stats_.writes_discarded;
  if (!streaming_)
    writes_.emplace_back(data, size);
}

void ReplayLine::doConfigured()
{
  std::lock_guard<std::mutex> lock(mutex_);
  streaming_ = true;
}

void ReplayLine::interrupt()
{
  {
    std::lock_guard<std::mutex> lock(mutex_);
    interrupted_ = true;
  }
  wake_.notify_all();
}

bool ReplayLine::sleepUntil(Clock::time_point until)
{
  std::unique_lock<std::mutex> lock(mutex_);
  if (until <= Clock::now())  // also time_point::min() (as fast as possible), which wait_until would overflow
    return !interrupted_;
  return !wake_.wait_until(lock, until, [this] { return interrupted_; });
}

std::size_t ReplayLine::doRead(char* buffer, std::size_t size, double timeout_s)
{
  if (!isOpen())
    throw SerialError(describe() + ": not open");
  const Clock::time_point deadline =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout_s));
  for (;;)
  {
    const CaptureRecord* r = peek();
    if (!r)
      ended();
    switch (r->kind)
    {
      case CaptureKind::Opened:
        // A new session without a close (the recorder was killed): the line was lost here. Not consumed:
        // the next open() starts it.
        throw SerialError(describe() + ": the captured session ends at offset " + std::to_string(r->offset));
      case CaptureKind::Closed:
      {
        const std::string why = r->data.empty() ? std::string("closed") : r->data;
        const std::uint64_t at = r->offset;
        consume();
        throw SerialError(describe() + ": the line was lost here when recorded (" + why + ", offset " +
                          std::to_string(at) + ")");
      }
      case CaptureKind::Configured:
        consume();
        continue;
      case CaptureKind::Written:
      case CaptureKind::Baud:
      {
        const bool is_write = r->kind == CaptureKind::Written;
        bool matched = false;
        {
          std::lock_guard<std::mutex> lock(mutex_);
          if (is_write && !writes_.empty())
          {
            matched = true;
            stats_.write_mismatches += writes_.front() != r->data;
            writes_.pop_front();
          }
          else if (!is_write && !bauds_.empty())
          {
            matched = true;
            stats_.baud_mismatches += bauds_.front() != captureBaudOf(*r);
            bauds_.pop_front();
          }
        }
        // The start-up: the replies recorded after this request wait for the driver to send it; the
        // driver's own reply timeout runs meanwhile.
        if (!matched && !streaming_)
        {
          sleepUntil(deadline);
          return 0;
        }
        // Released by the driver's request: what follows is timed from now if the driver was late.
        if (matched && due(r->time_ns) < Clock::now())
          anchor(Clock::now(), r->time_ns);
        consume();
        continue;
      }
      case CaptureKind::Idle:
      case CaptureKind::Read:
        break;
    }
    // Streaming, a read waits for its record however long (the live read did not time out either). In
    // the start-up the driver's own timeouts run the exchange: a read gives up at its timeout.
    const Clock::time_point when = due(r->time_ns);
    const Clock::time_point until = streaming_ ? when : std::min(when, deadline);
    if (!sleepUntil(until) || until < when)
      return 0;
    if (r->kind == CaptureKind::Idle)
    {
      // The live read timed out here: so does this one.
      consume();
      return 0;
    }
    const std::size_t n = std::min(size, r->data.size() - chunk_pos_);
    std::memcpy(buffer, r->data.data() + chunk_pos_, n);
    chunk_pos_ += n;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stats_.bytes_delivered += n;
    }
    if (chunk_pos_ >= r->data.size())
    {
      chunk_pos_ = 0;
      consume();
    }
    if (n > 0)
      return n;
  }
}

}  // namespace romeo
