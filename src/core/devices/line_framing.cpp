#include "romeo/core/devices/line_framing.h"

namespace romeo
{
namespace line_framing
{
namespace
{
const char kHex[] = "0123456789ABCDEF";
}  // namespace

std::uint8_t checksum(const char* data, std::size_t size)
{
  std::uint8_t sum = 0;
  for (std::size_t i = 0; i < size; ++i)
    sum ^= static_cast<std::uint8_t>(data[i]);
  return sum;
}

int hexDigit(char c, HexCase accept)
{
  if (c >= '0' && c <= '9')
    return c - '0';
  if (c >= 'A' && c <= 'F')
    return c - 'A' + 10;
  if (accept == HexCase::Any && c >= 'a' && c <= 'f')
    return c - 'a' + 10;
  return -1;
}

int hexByte(char hi, char lo, HexCase accept)
{
  const int h = hexDigit(hi, accept);
  const int l = hexDigit(lo, accept);
  return h < 0 || l < 0 ? -1 : h * 16 + l;
}

void appendHex(std::string& out, std::uint8_t value)
{
  out += kHex[value >> 4];
  out += kHex[value & 0x0F];
}

std::string withChecksum(std::string payload, const char* terminator)
{
  const std::uint8_t sum = checksum(payload);
  payload += '*';
  appendHex(payload, sum);
  payload += terminator;
  return payload;
}

std::string frame(const std::string& body)
{
  return '$' + withChecksum(body, "\r\n");
}

Check checkTail(const std::string& line, HexCase accept)
{
  const std::size_t n = line.size();
  if (n < 3 || line[n - 3] != '*')
    return Check::Malformed;
  const int sum = hexByte(line[n - 2], line[n - 1], accept);
  if (sum < 0)
    return Check::Malformed;
  return checksum(line.data(), n - 3) == static_cast<std::uint8_t>(sum) ? Check::Ok : Check::BadChecksum;
}

LineCutter::LineCutter(const CutterConfig& config) : config_(config)
{
  line_.reserve(config_.max_length);
}

void LineCutter::reset()
{
  state_ = State::Hunting;
  line_.clear();
}

bool LineCutter::next(const char*& data, std::size_t& size)
{
  if (state_ == State::Done)
    reset();
  // The start byte counts towards the length whether or not it is held.
  const std::size_t unheld = config_.keep_start ? 0 : 1;
  while (size > 0)
  {
    const char c = *data++;
    --size;
    const auto u = static_cast<unsigned char>(c);
    if (c == config_.start)
    {
      // A start always starts a line: this is how every rejection resynchronises, and a line still
      // open when it arrives lost its end (sender reset, dropped bytes).
      if (state_ == State::InLine && !line_.empty())
        ++stats_.truncated;
      line_.clear();
      if (config_.keep_start)
        line_ += c;
      state_ = State::InLine;
      continue;
    }
    if (c == '\r' || c == '\n')
    {
      if (state_ == State::InLine)
      {
        state_ = State::Done;
        return true;
      }
      line_.clear();
      state_ = State::Hunting;
      continue;
    }
    switch (state_)
    {
      case State::Hunting:
      case State::Done:
        ++stats_.garbage_bytes;
        break;
      case State::Skipping:
        break;  // the rest of a line already counted as rejected
      case State::InLine:
        if (config_.reject_control && (u < 0x20 || u > 0x7E))
        {
          ++stats_.bad_character;
          line_.clear();
          state_ = State::Skipping;
        }
        else if (line_.size() + unheld >= config_.max_length)
        {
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
  return false;
}

LineSplitter::LineSplitter(std::size_t max_length) : cutter_(CutterConfig{ '$', false, max_length, true })
{
}

void LineSplitter::feed(const char* data, std::size_t size, std::vector<std::string>& bodies)
{
  while (cutter_.next(data, size))
  {
    std::string& line = cutter_.line();
    switch (checkTail(line, HexCase::Any))
    {
      case Check::Malformed:
        ++malformed_checksum_;
        break;
      case Check::BadChecksum:
        ++bad_checksum_;
        break;
      case Check::Ok:
        ++lines_;
        line.resize(line.size() - 3);
        bodies.push_back(line);
        break;
    }
  }
}

SplitterStats LineSplitter::stats() const
{
  SplitterStats s;
  const CutterStats& c = cutter_.stats();
  s.lines = lines_;
  s.garbage_bytes = c.garbage_bytes;
  s.bad_checksum = bad_checksum_;
  s.malformed_checksum = malformed_checksum_;
  s.too_long = c.too_long;
  s.truncated = c.truncated;
  s.bad_character = c.bad_character;
  return s;
}

void FramedStats::count(DecodeStatus status)
{
  switch (status)
  {
    case DecodeStatus::Decoded:
      ++decoded;
      break;
    case DecodeStatus::Ignored:
      ++ignored;
      break;
    case DecodeStatus::BadAddress:
      ++bad_address;
      break;
    case DecodeStatus::BadFieldCount:
      ++bad_field_count;
      break;
    case DecodeStatus::BadField:
      ++bad_field;
      break;
  }
}

}  // namespace line_framing
}  // namespace romeo
