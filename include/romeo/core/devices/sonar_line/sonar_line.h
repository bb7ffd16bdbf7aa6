// Sonar ring line protocol (our own, documented in docs/protocols.md "Sonar ring"): one reading per
// line, sensor index and range in millimetres with an NMEA-style checksum, CR-terminated like
// MaxBotix sensors:
//
//     S<ii>R<rrrrr>*<hh>\r        e.g. "S03R01234*hh\r"  sensor 3 at 1.234 m
//     S<ii>R-----*<hh>\r          no echo (nothing within range)
//
// ii: 2 decimal digits, 00..99. rrrrr: 5 decimal digits, millimetres, 00000..99999. hh: XOR of every
// byte from 'S' through the last range character, two upper-case hex digits. Every line is exactly
// 12 characters plus CR; LF is also accepted as a terminator (and ignored after CR). ROS-free.
#ifndef ROMEO_CORE_DEVICES_SONAR_LINE_SONAR_LINE_H
#define ROMEO_CORE_DEVICES_SONAR_LINE_SONAR_LINE_H

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "romeo/core/devices/line_framing.h"

namespace romeo
{
namespace sonar_line
{

constexpr std::size_t kLineLength = 12;    ///< characters before the terminator
constexpr int kMaxIndex = 99;
constexpr std::uint32_t kMaxRangeMm = 99999;

/// One reading.
struct Reading
{
  int index = 0;             ///< sensor in the ring, 0..99
  bool echo = false;         ///< false: no echo within range (range_m is +infinity)
  double range_m = 0.0;      ///< m, millimetre resolution
  std::uint32_t range_mm = 0;///< as on the wire (0 when no echo)
};

/// The line for sensor index (0..99, clamped) at range_m metres. A non-finite, negative or beyond
/// 99.999 m range is sent as no echo; otherwise rounded to the millimetre.
std::string encodeReading(int index, double range_m);
/// The no-echo line for sensor index.
std::string encodeNoEcho(int index);

/// Decodes one line without terminator; false unless it has the exact syntax and checksum.
bool decodeLine(const std::string& line, Reading& reading);

/// Rejections of Parser, each counting one line except garbage_bytes.
struct Stats
{
  std::uint64_t readings = 0;
  std::uint64_t garbage_bytes = 0;  ///< bytes outside a line (CR, LF not counted)
  std::uint64_t bad_syntax = 0;     ///< 12 characters that do not match the format
  std::uint64_t bad_checksum = 0;
  std::uint64_t too_long = 0;       ///< more than 12 characters before the terminator
  std::uint64_t truncated = 0;      ///< ended early, or a new 'S' arrived inside a line

  std::uint64_t errors() const { return bad_syntax + bad_checksum + too_long + truncated; }
};

/// Streaming parser: the one ingestion point for the sonar ring's byte stream. A line starts at
/// 'S' (which occurs nowhere else in a valid line), so every rejection resynchronises at the next
/// 'S' (line_framing::LineCutter). Holds at most 12 bytes.
class Parser
{
public:
  Parser();
  std::vector<Reading> feed(const char* data, std::size_t size);
  std::vector<Reading> feed(const std::string& bytes) { return feed(bytes.data(), bytes.size()); }
  void reset() { cutter_.reset(); }

  Stats stats() const;
  std::size_t buffered() const { return cutter_.buffered(); }

private:
  void endLine(const std::string& line, std::vector<Reading>& out);

  line_framing::LineCutter cutter_;
  std::uint64_t readings_ = 0, bad_syntax_ = 0, bad_checksum_ = 0, ended_early_ = 0;
};

}  // namespace sonar_line
}  // namespace romeo

#endif  // ROMEO_CORE_DEVICES_SONAR_LINE_SONAR_LINE_H
