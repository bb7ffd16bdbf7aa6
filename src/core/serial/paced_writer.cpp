#include "romeo/core/serial/paced_writer.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "romeo/core/serial/line_timing.h"

namespace romeo
{
namespace
{
using Clock = std::chrono::steady_clock;

Clock::duration seconds(double s)
{
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
}
}  // namespace

PacedWriter::PacedWriter(Sink sink, int baud, std::size_t queue_limit)
  : sink_(std::move(sink)), queue_limit_(std::max<std::size_t>(1, queue_limit)), baud_(std::max(1, baud))
{
  thread_ = std::thread([this] { run(); });
}

PacedWriter::~PacedWriter()
{
  stop();
}

void PacedWriter::stop()
{
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
    queue_.clear();
  }
  wake_.notify_all();
  if (thread_.joinable())
    thread_.join();
}

bool PacedWriter::push(std::string bytes, int baud_after)
{
  bool room = true;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (queue_.size() >= queue_limit_)
    {
      // The newest data is the most useful (a scan, a fix): the oldest waiting message goes.
      queue_.pop_front();
      ++dropped_;
      room = false;
    }
    queue_.push_back(Message{ std::move(bytes), baud_after });
  }
  wake_.notify_one();
  return room;
}

void PacedWriter::clear()
{
  std::lock_guard<std::mutex> lock(mutex_);
  queue_.clear();
}

bool PacedWriter::busy() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return writing_ || !queue_.empty();
}

void PacedWriter::setBaud(int baud)
{
  baud_ = std::max(1, baud);
}

std::uint64_t PacedWriter::dropped() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return dropped_;
}

std::uint64_t PacedWriter::written() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return written_;
}

void PacedWriter::run()
{
  Clock::time_point next = Clock::now();
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;)
  {
    wake_.wait(lock, [this] { return stop_ || !queue_.empty(); });
    if (stop_)
      return;
    Message m = std::move(queue_.front());
    queue_.pop_front();
    writing_ = true;
    lock.unlock();

    std::size_t offset = 0;
    while (offset < m.bytes.size())
    {
      const int baud = baud_.load();
      const std::size_t slice =
          std::min(m.bytes.size() - offset, static_cast<std::size_t>(std::max(1.0, std::floor(baud / 10.0 * kSlice))));
      const Clock::time_point now = Clock::now();
      if (next < now - seconds(kMaxLag))
        next = now;  // idle, or stalled: start the schedule from now rather than burst to catch up
      // A byte reaches the far end when its last bit has been sent: hand the slice over at the end
      // of its line time, so a message's last byte arrives lineTime after its first bit left.
      next += seconds(lineTime(slice, baud));
      std::this_thread::sleep_until(next);
      sink_(m.bytes.data() + offset, slice);
      offset += slice;
      lock.lock();
      written_ += slice;
      const bool stopping = stop_;
      lock.unlock();
      if (stopping)
        break;
    }
    if (m.baud_after > 0)
      baud_ = m.baud_after;
    lock.lock();
    writing_ = false;
  }
}

}  // namespace romeo
