#include "romeo/core/nmea.h"

namespace romeo
{
namespace nmea
{
namespace
{
const char kHex[] = "0123456789ABCDEF";

int hexValue(char c)
{
  if (c >= '0' && c <= '9')
    return c - '0';
  if (c >= 'A' && c <= 'F')
    return c - 'A' + 10;
  if (c >= 'a' && c <= 'f')
    return c - 'a' + 10;
  return -1;
}
}  // namespace

std::uint8_t checksum(const std::string& body)
{
  std::uint8_t sum = 0;
  for (char c : body)
    sum ^= static_cast<std::uint8_t>(c);
  return sum;
}

std::string frame(const std::string& body)
{
  const std::uint8_t sum = checksum(body);
  std::string out;
  out.reserve(body.size() + 6);
  out += '$';
  out += body;
  out += '*';
  out += kHex[sum >> 4];
  out += kHex[sum & 0x0F];
  out += "\r\n";
  return out;
}

LineSplitter::LineSplitter(std::size_t max_length) : max_length_(max_length)
{
  line_.reserve(max_length_);
}

void LineSplitter::reset()
{
  state_ = State::Hunting;
  line_.clear();
}

void LineSplitter::feed(const char* data, std::size_t size, std::vector<std::string>& bodies)
{
  for (std::size_t i = 0; i < size; ++i)
  {
    const char c = data[i];
    const auto u = static_cast<unsigned char>(c);
    if (c == '$')
    {
      // A '$' always starts a line: this is how every rejection resynchronises, and a line still
      // open when it arrives lost its end (receiver reset, dropped bytes). Right after a '$' nothing
      // was lost: "$$GNGGA,..." (ST Teseo prints it so) is one start.
      if (state_ == State::InLine && !line_.empty())
        ++stats_.truncated;
      line_.clear();
      state_ = State::InLine;
      continue;
    }
    if (c == '\r' || c == '\n')
    {
      if (state_ == State::InLine)
        endLine(bodies);
      state_ = State::Hunting;
      continue;
    }
    switch (state_)
    {
      case State::Hunting:
        ++stats_.garbage_bytes;
        break;
      case State::Skipping:
        break;  // the rest of a line already counted as rejected
      case State::InLine:
        if (u < 0x20 || u > 0x7E)
        {
          ++stats_.bad_character;
          line_.clear();
          state_ = State::Skipping;
        }
        else if (line_.size() + 1 >= max_length_)
        {
          // +1 for the '$' that is not stored: the cap holds for the whole line.
          ++stats_.too_long;
          line_.clear();
          state_ = State::Skipping;
        }
        else
        {
          line_ += c;
        }
        break;
    }
  }
}

void LineSplitter::endLine(std::vector<std::string>& bodies)
{
  const std::size_t n = line_.size();
  if (n < 3 || line_[n - 3] != '*')
  {
    ++stats_.malformed_checksum;
    line_.clear();
    return;
  }
  const int hi = hexValue(line_[n - 2]);
  const int lo = hexValue(line_[n - 1]);
  if (hi < 0 || lo < 0)
  {
    ++stats_.malformed_checksum;
    line_.clear();
    return;
  }
  line_.resize(n - 3);
  if (checksum(line_) != static_cast<std::uint8_t>(hi * 16 + lo))
  {
    ++stats_.bad_checksum;
    line_.clear();
    return;
  }
  ++stats_.lines;
  bodies.push_back(line_);
  line_.clear();
}

}  // namespace nmea
}  // namespace romeo
