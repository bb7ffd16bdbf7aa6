#include "romeo/core/sick_lms_status.h"

namespace romeo
{
namespace sick_lms
{
namespace
{
void putText(Bytes& b, std::size_t offset, const std::string& text, std::size_t size)
{
  for (std::size_t i = 0; i < size; ++i)
    b[offset + i] = static_cast<std::uint8_t>(i < text.size() ? text[i] : ' ');
}

void putLe16At(Bytes& b, std::size_t offset, unsigned v)
{
  b[offset] = static_cast<std::uint8_t>(v & 0xFF);
  b[offset + 1] = static_cast<std::uint8_t>((v >> 8) & 0xFF);
}

unsigned le16At(const Bytes& b, std::size_t offset)
{
  return b[offset] | (static_cast<unsigned>(b[offset + 1]) << 8);
}
}  // namespace

std::uint16_t statusBaudWord(Baud baud)
{
  return static_cast<std::uint16_t>(0x8000 | (1000000 / baudRate(baud) - 1));
}

Bytes encodeStatusReply(const StatusInfo& info, std::uint8_t status)
{
  Bytes d(kStatusSize, 0);
  putText(d, kStatusSoftwareVersion, info.software_version, 7);
  d[kStatusOperatingMode] = info.operating_mode;
  d[kStatusDeviceStatus] = info.device_status;
  d[kStatusMeasuringMode] = measuringModeOf(info.config);
  putLe16At(d, kStatusScanAngle, static_cast<unsigned>(info.angle_deg));
  putLe16At(d, kStatusResolution, static_cast<unsigned>(info.resolution));
  d[kStatusRestartMode] = info.config[kConfigRestartOffset];
  putLe16At(d, kStatusRestartTime, info.config[kConfigRestartTimeOffset]);
  putLe16At(d, kStatusBaud, statusBaudWord(info.baud));
  d[kStatusUnits] = static_cast<std::uint8_t>(unitsOf(info.config));
  putText(d, kStatusPromVersion, info.prom_version, 7);
  return encodeReply(kCmdStatus, d, status);
}

Bytes encodeTypeReply(const std::string& type, std::uint8_t status)
{
  return encodeReply(kCmdType, Bytes(type.begin(), type.end()), status);
}

Bytes encodeErrorsReply(const std::vector<std::pair<std::uint8_t, std::uint8_t>>& errors, std::uint8_t status)
{
  Bytes d;
  for (const auto& e : errors)
  {
    d.push_back(e.first);
    d.push_back(e.second);
  }
  return encodeReply(kCmdErrors, d, status);
}

Bytes encodeResetReply(std::uint8_t status)
{
  return encodeTelegram(kSensorAddress, kReplyReset, { status });
}

Bytes encodePowerOnTelegram(const std::string& text, std::uint8_t status)
{
  Bytes d(text.begin(), text.end());
  d.push_back(status);
  return encodeTelegram(kSensorAddress, kPowerOn, d);
}

bool decodeStatusReply(const Telegram& t, StatusInfo& info)
{
  if (!t.fromSensor() || t.command != (kCmdStatus | 0x80) || t.data.size() != kStatusSize + 1)
    return false;
  const Bytes& d = t.data;
  info.software_version.assign(d.begin() + kStatusSoftwareVersion, d.begin() + kStatusSoftwareVersion + 7);
  info.prom_version.assign(d.begin() + kStatusPromVersion, d.begin() + kStatusPromVersion + 7);
  info.operating_mode = d[kStatusOperatingMode];
  info.device_status = d[kStatusDeviceStatus];
  info.angle_deg = static_cast<int>(le16At(d, kStatusScanAngle));
  info.resolution = static_cast<Resolution>(le16At(d, kStatusResolution));
  const unsigned baud = le16At(d, kStatusBaud);
  for (Baud b : { Baud::B9600, Baud::B19200, Baud::B38400, Baud::B500000 })
    if (statusBaudWord(b) == baud)
      info.baud = b;
  info.config[kConfigMeasuringModeOffset] = d[kStatusMeasuringMode];
  info.config[kConfigUnitsOffset] = d[kStatusUnits];
  info.config[kConfigRestartOffset] = d[kStatusRestartMode];
  info.config[kConfigRestartTimeOffset] = static_cast<std::uint8_t>(le16At(d, kStatusRestartTime));
  return true;
}

bool decodeTypeReply(const Telegram& t, std::string& type)
{
  if (!t.fromSensor() || t.command != (kCmdType | 0x80) || t.data.empty())
    return false;
  type.assign(t.data.begin(), t.data.end() - 1);
  return true;
}

}  // namespace sick_lms
}  // namespace romeo
