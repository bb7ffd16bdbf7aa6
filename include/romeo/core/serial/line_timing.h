// Line timing: how long bytes take on an 8N1 line, and when each line of a received chunk arrived (a
// read can return several lines at once when the reader thread was busy, and stamping them all with
// the read's time would give equal stamps). ROS-free.
#ifndef ROMEO_CORE_SERIAL_LINE_TIMING_H
#define ROMEO_CORE_SERIAL_LINE_TIMING_H

#include <cstddef>
#include <cstring>


namespace romeo
{

/// Seconds `bytes` take on an 8N1 line (10 bits a byte) at baud bit/s.
inline double lineTime(std::size_t bytes, double baud) { return static_cast<double>(bytes) * 10.0 / baud; }

/// Cuts a chunk read at `arrival` (s) after each `terminator` and calls fn(data, size, end_time) for
/// every piece, end_time being when its last byte arrived: arrival less the line time of the bytes
/// after it at baud. The last piece may end without a terminator (a line continued in the next read).
template <typename Fn>
void forEachPiece(const char* data, std::size_t size, char terminator, double arrival, int baud, Fn fn)
{
  while (size > 0)
  {
    const char* end = static_cast<const char*>(std::memchr(data, terminator, size));
    const std::size_t n = end ? static_cast<std::size_t>(end - data) + 1 : size;
    fn(data, n, arrival - lineTime(size - n, baud));
    data += n;
    size -= n;
  }
}

}  // namespace romeo

#endif  // ROMEO_CORE_SERIAL_LINE_TIMING_H
