#include "romeo/core/devices/sonar_line/sonar_line.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace romeo
{
namespace sonar_line
{
namespace
{
const char kHex[] = "0123456789ABCDEF";

std::uint8_t xorOf(const std::string& s, std::size_t n)
{
  std::uint8_t sum = 0;
  for (std::size_t i = 0; i < n; ++i)
    sum ^= static_cast<std::uint8_t>(s[i]);
  return sum;
}

std::string withChecksum(std::string payload)
{
  const std::uint8_t sum = xorOf(payload, payload.size());
  payload += '*';
  payload += kHex[sum >> 4];
  payload += kHex[sum & 0x0F];
  payload += '\r';
  return payload;
}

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

int hexDigit(char c)
{
  // Upper case only: the format is ours and says so, and strictness catches more corruption.
  if (c >= '0' && c <= '9')
    return c - '0';
  if (c >= 'A' && c <= 'F')
    return c - 'A' + 10;
  return -1;
}
}  // namespace

std::string encodeNoEcho(int index)
{
  return withChecksum("S" + twoDigits(index) + "R-----");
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
  return withChecksum("S" + twoDigits(index) + "R" + r);
}

bool decodeLine(const std::string& line, Reading& reading)
{
  if (line.size() != kLineLength || line[0] != 'S' || line[3] != 'R' || line[9] != '*')
    return false;
  std::uint32_t index = 0;
  if (!digits(line, 1, 2, index))
    return false;
  const int hi = hexDigit(line[10]);
  const int lo = hexDigit(line[11]);
  if (hi < 0 || lo < 0 || xorOf(line, 9) != static_cast<std::uint8_t>(hi * 16 + lo))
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

void Parser::reset()
{
  state_ = State::Hunting;
  line_.clear();
}

std::vector<Reading> Parser::feed(const char* data, std::size_t size)
{
  std::vector<Reading> out;
  for (std::size_t i = 0; i < size; ++i)
  {
    const char c = data[i];
    if (c == 'S')
    {
      if (state_ == State::InLine)
        ++stats_.truncated;
      line_.assign(1, c);
      state_ = State::InLine;
      continue;
    }
    if (c == '\r' || c == '\n')
    {
      if (state_ == State::InLine)
        endLine(out);
      line_.clear();
      state_ = State::Hunting;
      continue;
    }
    if (state_ == State::Hunting)
    {
      ++stats_.garbage_bytes;
    }
    else if (state_ == State::InLine)
    {
      if (line_.size() >= kLineLength)
      {
        ++stats_.too_long;
        line_.clear();
        state_ = State::Skipping;
      }
      else
      {
        line_ += c;
      }
    }
  }
  return out;
}

void Parser::endLine(std::vector<Reading>& out)
{
  if (line_.size() < kLineLength)
  {
    ++stats_.truncated;
    return;
  }
  Reading r;
  if (decodeLine(line_, r))
  {
    ++stats_.readings;
    out.push_back(r);
    return;
  }
  // Tell a checksum failure from a syntax error: the former hints at line noise, the latter at a
  // sender speaking another format.
  const bool shape = line_[0] == 'S' && line_[3] == 'R' && line_[9] == '*';
  Reading dummy;
  std::string fixed = line_;
  if (shape)
  {
    std::uint8_t sum = xorOf(fixed, 9);
    fixed[10] = kHex[sum >> 4];
    fixed[11] = kHex[sum & 0x0F];
  }
  if (shape && decodeLine(fixed, dummy))
    ++stats_.bad_checksum;
  else
    ++stats_.bad_syntax;
}

}  // namespace sonar_line
}  // namespace romeo
