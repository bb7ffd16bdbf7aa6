#include "romeo/core/sick_lms_commands.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace romeo
{
namespace sick_lms
{
namespace
{
void putLe16(Bytes& b, unsigned v)
{
  b.push_back(static_cast<std::uint8_t>(v & 0xFF));
  b.push_back(static_cast<std::uint8_t>((v >> 8) & 0xFF));
}

unsigned le16(const Bytes& b, std::size_t i)
{
  return b[i] | (static_cast<unsigned>(b[i + 1]) << 8);
}

Bytes request(std::uint8_t command, const Bytes& data)
{
  return encodeTelegram(kHostAddress, command, data);
}

bool isReply(const Telegram& t, std::uint8_t request_command, std::size_t data_size)
{
  return t.fromSensor() && t.command == (request_command | 0x80) && t.data.size() == data_size;
}
}  // namespace

std::uint8_t baudCode(Baud baud)
{
  switch (baud)
  {
    case Baud::B9600:
      return 0x42;
    case Baud::B19200:
      return 0x41;
    case Baud::B38400:
      return 0x40;
    case Baud::B500000:
      return 0x48;
  }
  return 0x42;
}

int baudRate(Baud baud)
{
  switch (baud)
  {
    case Baud::B9600:
      return 9600;
    case Baud::B19200:
      return 19200;
    case Baud::B38400:
      return 38400;
    case Baud::B500000:
      return 500000;
  }
  return 9600;
}

bool baudFromRate(int rate, Baud& baud)
{
  for (Baud b : { Baud::B9600, Baud::B19200, Baud::B38400, Baud::B500000 })
    if (baudRate(b) == rate)
    {
      baud = b;
      return true;
    }
  return false;
}

double unitMetres(Units units)
{
  return units == Units::Millimetres ? 0.001 : 0.01;
}

int valueCount(int angle_deg, Resolution resolution)
{
  return angle_deg * 100 / static_cast<int>(resolution) + 1;
}

bool supportedVariant(int angle_deg, Resolution resolution)
{
  if (angle_deg == 100)
    return true;
  return angle_deg == 180 && resolution != Resolution::Quarter;
}

std::uint16_t rangeMaskOf(std::uint8_t measuring_mode)
{
  // sicktoolbox's _extractSickMeasurementValues and the Robotics Library's SickLms200 agree on these.
  if (measuring_mode <= 0x02)
    return 0x1FFF;
  if (measuring_mode <= 0x04)
    return 0x3FFF;
  if (measuring_mode <= 0x06)
    return 0x7FFF;
  return 0;
}

ConfigBlock defaultConfigBlock(Units units)
{
  ConfigBlock block{};
  setUnits(block, units);
  return block;
}

void setUnits(ConfigBlock& block, Units units)
{
  block[kConfigUnitsOffset] = static_cast<std::uint8_t>(units);
}

Units unitsOf(const ConfigBlock& block)
{
  return block[kConfigUnitsOffset] == 1 ? Units::Millimetres : Units::Centimetres;
}

Bytes encodeStatusRequest()
{
  return request(kCmdStatus, {});
}

Bytes encodeSetBaud(Baud baud)
{
  return request(kCmdChangeMode, { baudCode(baud) });
}

Bytes encodeStartContinuous()
{
  return request(kCmdChangeMode, { kModeContinuous });
}

Bytes encodeStopContinuous()
{
  return request(kCmdChangeMode, { kModeRequestOnly });
}

Bytes encodeInstallationMode(const std::string& password)
{
  // The password field is exactly 8 bytes; pad or cut so the telegram always has the right size.
  Bytes data{ kModeInstallation };
  for (std::size_t i = 0; i < 8; ++i)
    data.push_back(i < password.size() ? static_cast<std::uint8_t>(password[i]) : 0x20);
  return request(kCmdChangeMode, data);
}

Bytes encodeSetVariant(int angle_deg, Resolution resolution)
{
  Bytes data;
  putLe16(data, static_cast<unsigned>(angle_deg));
  putLe16(data, static_cast<unsigned>(resolution));
  return request(kCmdVariant, data);
}

Bytes encodeReadConfig()
{
  return request(kCmdReadConfig, {});
}

Bytes encodeWriteConfig(const ConfigBlock& block)
{
  return request(kCmdWriteConfig, Bytes(block.begin(), block.end()));
}

Bytes encodeSetUnits(ConfigBlock current, Units units)
{
  setUnits(current, units);
  return encodeWriteConfig(current);
}

Bytes encodeSetUnits(ConfigBlock current, Units units, std::uint8_t measuring_mode)
{
  current[kConfigMeasuringModeOffset] = measuring_mode;
  return encodeSetUnits(current, units);
}

Bytes encodeReset()
{
  return request(kCmdReset, {});
}

Bytes encodeScanRequest()
{
  return request(kCmdRequestScan, { kScanAllValues });
}

Bytes encodeErrorsRequest()
{
  return request(kCmdErrors, {});
}

Bytes encodeTypeRequest()
{
  return request(kCmdType, {});
}

Request decodeRequest(const Telegram& t)
{
  Request r;
  if (t.fromSensor())
    return r;
  const Bytes& d = t.data;
  switch (t.command)
  {
    case kCmdReset:
      if (d.empty())
        r.kind = Request::Kind::Reset;
      break;
    case kCmdRequestScan:
      if (d.size() == 1 && d[0] == kScanAllValues)
        r.kind = Request::Kind::RequestScan;
      break;
    case kCmdStatus:
      if (d.empty())
        r.kind = Request::Kind::Status;
      break;
    case kCmdErrors:
      if (d.empty())
        r.kind = Request::Kind::Errors;
      break;
    case kCmdType:
      if (d.empty())
        r.kind = Request::Kind::Type;
      break;
    case kCmdChangeMode:
      if (d.size() == 1 && d[0] == kModeContinuous)
        r.kind = Request::Kind::StartContinuous;
      else if (d.size() == 1 && d[0] == kModeRequestOnly)
        r.kind = Request::Kind::StopContinuous;
      else if (d.size() == 9 && d[0] == kModeInstallation)
      {
        r.kind = Request::Kind::Installation;
        r.password.assign(d.begin() + 1, d.end());
      }
      else if (d.size() == 1)
      {
        for (Baud b : { Baud::B9600, Baud::B19200, Baud::B38400, Baud::B500000 })
          if (d[0] == baudCode(b))
          {
            r.kind = Request::Kind::SetBaud;
            r.baud = b;
          }
      }
      break;
    case kCmdVariant:
      if (d.size() == 4)
      {
        r.kind = Request::Kind::SetVariant;
        r.angle_deg = static_cast<int>(le16(d, 0));
        r.resolution = static_cast<std::uint16_t>(le16(d, 2));
      }
      break;
    case kCmdReadConfig:
      if (d.empty())
        r.kind = Request::Kind::ReadConfig;
      break;
    case kCmdWriteConfig:
      if (!d.empty() && d.size() <= r.config.size())
      {
        r.kind = Request::Kind::WriteConfig;
        r.config_size = d.size();
        std::copy(d.begin(), d.end(), r.config.begin());
      }
      break;
    default:
      break;
  }
  return r;
}

Bytes encodeReply(std::uint8_t request_command, const Bytes& data, std::uint8_t status)
{
  Bytes d;
  d.reserve(data.size() + 1);  // (a copy-then-push_back trips GCC 12's -Warray-bounds false positive)
  d.insert(d.end(), data.begin(), data.end());
  d.push_back(status);
  return encodeTelegram(kSensorAddress, static_cast<std::uint8_t>(request_command | 0x80), d);
}

Bytes encodeModeReply(bool done, std::uint8_t status)
{
  return encodeReply(kCmdChangeMode, { static_cast<std::uint8_t>(done ? 0x00 : 0x01) }, status);
}

Bytes encodeVariantReply(bool accepted, int angle_deg, Resolution resolution, std::uint8_t status)
{
  Bytes d{ static_cast<std::uint8_t>(accepted ? 0x01 : 0x00) };
  putLe16(d, static_cast<unsigned>(angle_deg));
  putLe16(d, static_cast<unsigned>(resolution));
  return encodeReply(kCmdVariant, d, status);
}

Bytes encodeConfigReply(const ConfigBlock& block, std::uint8_t status)
{
  return encodeReply(kCmdReadConfig, Bytes(block.begin(), block.end()), status);
}

Bytes encodeWriteConfigReply(bool accepted, const ConfigBlock& block, std::uint8_t status)
{
  // Built by reserve + push_back: GCC 12 warns falsely (-Warray-bounds) on insert into a 1-element vector.
  Bytes d;
  d.reserve(1 + block.size());
  d.push_back(static_cast<std::uint8_t>(accepted ? 0x01 : 0x00));
  d.insert(d.end(), block.begin(), block.end());
  return encodeReply(kCmdWriteConfig, d, status);
}

bool decodeModeReply(const Telegram& t, bool& done)
{
  if (!isReply(t, kCmdChangeMode, 2))
    return false;
  done = (t.data[0] == 0x00);
  return true;
}

bool decodeVariantReply(const Telegram& t, bool& accepted, int& angle_deg, std::uint16_t& resolution)
{
  if (!isReply(t, kCmdVariant, 6))
    return false;
  accepted = (t.data[0] == 0x01);
  angle_deg = static_cast<int>(le16(t.data, 1));
  resolution = static_cast<std::uint16_t>(le16(t.data, 3));
  return true;
}

bool decodeConfigReply(const Telegram& t, ConfigBlock& block)
{
  if (!isReply(t, kCmdReadConfig, block.size() + 1))
    return false;
  std::copy(t.data.begin(), t.data.begin() + static_cast<std::ptrdiff_t>(block.size()), block.begin());
  return true;
}

bool decodeWriteConfigReply(const Telegram& t, bool& accepted, ConfigBlock& block)
{
  if (!isReply(t, kCmdWriteConfig, block.size() + 2))
    return false;
  accepted = (t.data[0] == 0x01);
  std::copy(t.data.begin() + 1, t.data.begin() + 1 + static_cast<std::ptrdiff_t>(block.size()), block.begin());
  return true;
}

bool decodeScan(const Telegram& t, Scan& scan, std::uint16_t range_mask)
{
  const Bytes& d = t.data;
  if (!t.fromSensor() || t.command != kReplyScan || d.size() < 3)
    return false;
  const std::size_t count = d[0] + 256u * (d[1] & 0x03u);
  // Exactly count words plus the status byte: a mismatch means a format we did not configure
  // (e.g. real-time indices) and must not be guessed at.
  if (d.size() != 2 + 2 * count + 1)
    return false;
  scan.units = ((d[1] >> 6) & 0x03) == 1 ? Units::Millimetres : Units::Centimetres;
  scan.partial_index = static_cast<std::uint8_t>((d[1] >> 3) & 0x03);
  scan.status = d.back();
  scan.ranges.resize(count);
  scan.flags.resize(count);
  unsigned shift = 0;
  while (shift < 16 && ((range_mask >> shift) & 1u))
    ++shift;
  for (std::size_t i = 0; i < count; ++i)
  {
    const unsigned word = le16(d, 2 + 2 * i);
    scan.ranges[i] = static_cast<std::uint16_t>(word & range_mask);
    scan.flags[i] = static_cast<std::uint8_t>((word & ~static_cast<unsigned>(range_mask) & 0xFFFFu) >> shift);
  }
  return true;
}

Bytes encodeScan(const std::vector<std::uint16_t>& ranges, Units units, std::uint8_t status,
                 std::uint8_t partial_index, std::uint16_t range_mask)
{
  const std::size_t count = std::min<std::size_t>(ranges.size(), 1023);
  Bytes d;
  d.reserve(2 + 2 * count + 1);
  d.push_back(static_cast<std::uint8_t>(count & 0xFF));
  d.push_back(static_cast<std::uint8_t>(((count >> 8) & 0x03) | ((partial_index & 0x03) << 3) |
                                        (static_cast<unsigned>(units) << 6)));
  for (std::size_t i = 0; i < count; ++i)
    putLe16(d, std::min<unsigned>(ranges[i], range_mask));
  d.push_back(status);
  return encodeTelegram(kSensorAddress, kReplyScan, d);
}

std::uint16_t rangeToCounts(double range_m, Units units, std::uint16_t range_mask)
{
  if (!std::isfinite(range_m) || range_m < 0.0)
    return range_mask;
  const double counts = std::round(range_m / unitMetres(units));
  if (counts > maxRangeCounts(range_mask))
    return range_mask;
  return static_cast<std::uint16_t>(counts);
}

double countsToRange(std::uint16_t counts, Units units, std::uint16_t range_mask)
{
  if (counts > maxRangeCounts(range_mask))
    return std::numeric_limits<double>::infinity();
  return counts * unitMetres(units);
}

}  // namespace sick_lms
}  // namespace romeo
