#include "romeo/core/devices/sonar_line/sonar_line.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "romeo/core/devices/line_framing.h"

namespace romeo
{
namespace sonar_line
{
namespace
{
std::string twoDigits(int index)
{
  index = std::clamp(index, 0, kMaxIndex);
  return std::string{ static_cast<char>('0' + index / 10), static_cast<char>('0' + index % 10) };
}

bool digits(const std::string& s, std::size_t from, std::size_t n, std::uint32_t& value)
{
  std::uint32_t v = 0;
  for (std::size_t i = from; i < from + n; ++i)
  {
    if (s[i] < '0' || s[i] > '9')
      return false;
    v = v * 10 + static_cast<std::uint32_t>(s[i] - '0');
  }
  value = v;
  return true;
}

}  // namespace

std::string encodeNoEcho(int index)
{
  return line_framing::withChecksum("S" + twoDigits(index) + "R-----", "\r");
}

std::string encodeReading(int index, double range_m)
{
  if (!std::isfinite(range_m) || range_m < 0.0)
    return encodeNoEcho(index);
  const double mm = std::round(range_m * 1000.0);
  if (mm > kMaxRangeMm)
    return encodeNoEcho(index);
  const auto v = static_cast<std::uint32_t>(mm);
  std::string r(5, '0');
  std::uint32_t x = v;
  for (int i = 4; i >= 0; --i, x /= 10)
    r[static_cast<std::size_t>(i)] = static_cast<char>('0' + x % 10);
  return line_framing::withChecksum("S" + twoDigits(index) + "R" + r, "\r");
}

bool decodeLine(const std::string& line, Reading& reading)
{
  if (line.size() != kLineLength || line[0] != 'S' || line[3] != 'R' || line[9] != '*')
    return false;
  std::uint32_t index = 0;
  if (!digits(line, 1, 2, index))
    return false;
  // Upper case only: the format is ours and says so, and strictness catches more corruption.
  if (line_framing::checkTail(line, line_framing::HexCase::Upper) != line_framing::Check::Ok)
    return false;
  Reading r;
  r.index = static_cast<int>(index);
  if (line.compare(4, 5, "-----") == 0)
  {
    r.echo = false;
    r.range_m = std::numeric_limits<double>::infinity();
  }
  else
  {
    if (!digits(line, 4, 5, r.range_mm))
      return false;
    r.echo = true;
    r.range_m = r.range_mm / 1000.0;
  }
  reading = r;
  return true;
}

Parser::Parser() : cutter_(line_framing::CutterConfig{ 'S', true, kLineLength, false })
{
}

std::vector<Reading> Parser::feed(const char* data, std::size_t size)
{
  std::vector<Reading> out;
  while (cutter_.next(data, size))
    endLine(cutter_.line(), out);
  return out;
}

void Parser::endLine(const std::string& line, std::vector<Reading>& out)
{
  if (line.size() < kLineLength)
  {
    ++ended_early_;
    return;
  }
  Reading r;
  if (decodeLine(line, r))
  {
    ++readings_;
    out.push_back(r);
    return;
  }
  // Tell a checksum failure from a syntax error: the former hints at line noise, the latter at a
  // sender speaking another format.
  const bool shape = line[0] == 'S' && line[3] == 'R' && line[9] == '*';
  Reading dummy;
  std::string fixed = line.substr(0, 10);
  line_framing::appendHex(fixed, line_framing::checksum(fixed.data(), 9));
  if (shape && decodeLine(fixed, dummy))
    ++bad_checksum_;
  else
    ++bad_syntax_;
}

Stats Parser::stats() const
{
  const line_framing::CutterStats& c = cutter_.stats();
  Stats s;
  s.readings = readings_;
  s.garbage_bytes = c.garbage_bytes;
  s.bad_syntax = bad_syntax_;
  s.bad_checksum = bad_checksum_;
  s.too_long = c.too_long;
  s.truncated = c.truncated + ended_early_;
  return s;
}

}  // namespace sonar_line
}  // namespace romeo
