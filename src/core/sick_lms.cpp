#include "romeo/core/sick_lms.h"

#include "romeo/core/config_check.h"

namespace romeo
{
namespace sick_lms
{

std::uint16_t crc16(const std::uint8_t* data, std::size_t size)
{
  // Not the textbook bitwise CRC-16: SICK's register advances one bit per *byte* and takes the
  // byte pair (previous << 8 | current) as input. Verified against every vector in docs/reference.md ("Laser").
  std::uint16_t crc = 0;
  std::uint16_t previous = 0;
  for (std::size_t i = 0; i < size; ++i)
  {
    const std::uint16_t current = data[i];
    const bool carry = (crc & 0x8000) != 0;
    crc = static_cast<std::uint16_t>(crc << 1);
    if (carry)
      crc ^= 0x8005;
    crc ^= static_cast<std::uint16_t>((previous << 8) | current);
    previous = current;
  }
  return crc;
}

std::optional<std::uint8_t> Telegram::status() const
{
  if (!fromSensor() || data.empty())
    return std::nullopt;
  return data.back();
}

Bytes encodeTelegram(std::uint8_t address, std::uint8_t command, const Bytes& data)
{
  const std::size_t length = data.size() + 1;
  Bytes out;
  out.reserve(length + 6);
  out.push_back(kStx);
  out.push_back(address);
  out.push_back(static_cast<std::uint8_t>(length & 0xFF));
  out.push_back(static_cast<std::uint8_t>((length >> 8) & 0xFF));
  out.push_back(command);
  out.insert(out.end(), data.begin(), data.end());
  const std::uint16_t crc = crc16(out);
  out.push_back(static_cast<std::uint8_t>(crc & 0xFF));
  out.push_back(static_cast<std::uint8_t>(crc >> 8));
  return out;
}

Bytes encodeTelegram(const Telegram& telegram)
{
  return encodeTelegram(telegram.address, telegram.command, telegram.data);
}

void ParserConfig::validate() const
{
  requireInRange("max_length", static_cast<double>(max_length), 1.0, 65535.0);
}

FrameParser::FrameParser(const ParserConfig& config) : config_(config)
{
  buffer_.reserve(config_.max_length + 6);
}

std::vector<Frame> FrameParser::feed(const std::uint8_t* data, std::size_t size)
{
  std::vector<Frame> out;
  buffer_.insert(buffer_.end(), data, data + size);
  parse(out, false);
  return out;
}

std::vector<Frame> FrameParser::idle()
{
  std::vector<Frame> out;
  parse(out, true);
  return out;
}

void FrameParser::parse(std::vector<Frame>& out, bool idle)
{
  // pos walks the buffer; consumed bytes are erased once at the end so that a long run of garbage
  // costs linear time.
  std::size_t pos = 0;
  while (pos < buffer_.size())
  {
    const std::uint8_t b = buffer_[pos];
    if (b != kStx)
    {
      if (config_.report_ack && (b == kAck || b == kNak))
      {
        Frame f;
        f.kind = (b == kAck) ? Frame::Kind::Ack : Frame::Kind::Nak;
        ++(b == kAck ? stats_.acks : stats_.naks);
        out.push_back(f);
      }
      else
      {
        ++stats_.garbage_bytes;
      }
      ++pos;
      continue;
    }
    const std::size_t avail = buffer_.size() - pos;
    std::size_t need = 2;
    bool reject = false;
    if (avail >= 2 && config_.address && buffer_[pos + 1] != *config_.address)
    {
      ++stats_.bad_address;
      reject = true;
    }
    std::size_t length = 0;
    if (!reject && avail >= 4)
    {
      length = buffer_[pos + 2] | (static_cast<std::size_t>(buffer_[pos + 3]) << 8);
      if (length == 0 || length > config_.max_length)
      {
        ++stats_.bad_length;
        reject = true;
      }
    }
    if (!reject)
      need = (avail >= 4) ? 4 + length + 2 : 4;
    if (!reject && avail < need)
    {
      if (!idle)
        break;  // wait for the rest
      // The line went quiet: this start will never complete, so it was a truncated telegram or a
      // stray STX; whatever follows it may still hold whole telegrams.
      ++stats_.truncated;
      reject = true;
    }
    if (!reject)
    {
      const std::uint16_t crc = crc16(&buffer_[pos], 4 + length);
      const std::uint16_t wire =
          static_cast<std::uint16_t>(buffer_[pos + 4 + length] | (buffer_[pos + 5 + length] << 8));
      if (crc != wire)
      {
        ++stats_.crc_errors;
        reject = true;
      }
    }
    if (reject)
    {
      ++pos;  // only the STX is spent: a real telegram may start inside the rejected bytes
      continue;
    }
    Frame f;
    f.telegram.address = buffer_[pos + 1];
    f.telegram.command = buffer_[pos + 4];
    f.telegram.data.assign(buffer_.begin() + static_cast<std::ptrdiff_t>(pos + 5),
                           buffer_.begin() + static_cast<std::ptrdiff_t>(pos + 4 + length));
    ++stats_.telegrams;
    out.push_back(std::move(f));
    pos += need;
  }
  buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(pos));
}

}  // namespace sick_lms
}  // namespace romeo
