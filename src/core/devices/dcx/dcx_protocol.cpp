#include "romeo/core/devices/dcx/dcx_protocol.h"

#include <cmath>
#include <limits>

#include "romeo/core/devices/ascii_fields.h"

namespace romeo
{
namespace dcx
{
namespace
{
bool readU32(const std::string& f, std::uint32_t& out)
{
  std::int64_t v = 0;
  if (f.empty() || f[0] == '-' || !ascii::parseInteger(f, v) || v > std::numeric_limits<std::uint32_t>::max())
    return false;
  out = static_cast<std::uint32_t>(v);
  return true;
}

bool readDouble(const std::string& f, double& out)
{
  return ascii::parseDecimal(f, out);
}

bool readStatus(const std::string& f, std::uint16_t& out)
{
  // Exactly four upper-case hex digits, as encodeFeedback prints them.
  if (f.size() != 4)
    return false;
  const int hi = line_framing::hexByte(f[0], f[1], line_framing::HexCase::Upper);
  const int lo = line_framing::hexByte(f[2], f[3], line_framing::HexCase::Upper);
  if (hi < 0 || lo < 0)
    return false;
  out = static_cast<std::uint16_t>(hi * 256 + lo);
  return true;
}

// Finite and short enough to print: bounds the line length and keeps every printed digit exact.
bool printable(double v)
{
  return std::isfinite(v) && std::fabs(v) < kMaxMagnitude;
}

DecodeStatus decodeSetpoint(const std::vector<std::string>& f, Setpoint& s)
{
  if (f.size() != 5)
    return DecodeStatus::BadFieldCount;
  if (f[2] != "C" && f[2] != "A")
    return DecodeStatus::BadField;
  s.kind = static_cast<SteeringKind>(f[2][0]);
  if (!readU32(f[1], s.seq) || !readDouble(f[3], s.speed) || !readDouble(f[4], s.steering))
    return DecodeStatus::BadField;
  return DecodeStatus::Decoded;
}

DecodeStatus decodeFeedback(const std::vector<std::string>& f, Feedback& b)
{
  if (f.size() != 9)
    return DecodeStatus::BadFieldCount;
  std::int64_t steer = 0;
  const bool ok = readU32(f[1], b.seq) && readDouble(f[2], b.time) && readDouble(f[3], b.speed) &&
                  readDouble(f[4], b.steering_angle) && readDouble(f[5], b.curvature) &&
                  ascii::parseInteger(f[6], b.traction_count) && ascii::parseInteger(f[7], steer) &&
                  steer >= std::numeric_limits<std::int32_t>::min() &&
                  steer <= std::numeric_limits<std::int32_t>::max() && readStatus(f[8], b.status);
  if (!ok)
    return DecodeStatus::BadField;
  b.steering_count = static_cast<std::int32_t>(steer);
  return DecodeStatus::Decoded;
}
}  // namespace

std::string encodeSetpoint(const Setpoint& s)
{
  if (!printable(s.speed) || !printable(s.steering))
    return std::string();
  std::string body = "DCXSP," + std::to_string(s.seq) + "," + static_cast<char>(s.kind) + "," +
                     ascii::formatFixed(s.speed, 3) + "," + ascii::formatFixed(s.steering, 5);
  return line_framing::frame(body);
}

std::string encodeFeedback(const Feedback& b)
{
  if (!printable(b.time) || !printable(b.speed) || !printable(b.steering_angle) || !printable(b.curvature))
    return std::string();
  std::string status;
  line_framing::appendHex(status, static_cast<std::uint8_t>(b.status >> 8));
  line_framing::appendHex(status, static_cast<std::uint8_t>(b.status & 0xFF));
  std::string body = "DCXFB," + std::to_string(b.seq) + "," + ascii::formatFixed(b.time, 3) + "," +
                     ascii::formatFixed(b.speed, 4) + "," + ascii::formatFixed(b.steering_angle, 5) + "," +
                     ascii::formatFixed(b.curvature, 5) + "," + std::to_string(b.traction_count) + "," +
                     std::to_string(b.steering_count) + "," + status;
  return line_framing::frame(body);
}

DecodeStatus decodeBody(const std::string& body, Message& out)
{
  const std::vector<std::string> f = ascii::splitFields(body);
  if (f[0] == "DCXSP")
  {
    Setpoint s;
    const DecodeStatus st = decodeSetpoint(f, s);
    if (st == DecodeStatus::Decoded)
      out = s;
    return st;
  }
  if (f[0] == "DCXFB")
  {
    Feedback b;
    const DecodeStatus st = decodeFeedback(f, b);
    if (st == DecodeStatus::Decoded)
      out = b;
    return st;
  }
  return DecodeStatus::Ignored;
}

Parser::Parser() : lines_(kMaxLineLength)
{
}

std::vector<Message> Parser::feed(const char* data, std::size_t size)
{
  return lines_.feed(data, size, [](const std::string& body, Message& m) { return decodeBody(body, m); });
}

}  // namespace dcx
}  // namespace romeo
