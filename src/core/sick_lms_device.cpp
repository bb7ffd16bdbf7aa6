#include "romeo/core/sick_lms_device.h"

#include <algorithm>
#include <cmath>

#include "romeo/core/config_check.h"
#include "romeo/core/sick_lms_status.h"

namespace romeo
{

using namespace sick_lms;

void SickLmsDeviceConfig::validate() const
{
  if (type.empty() || type.size() > 40)
    throw ConfigError("type", "must be 1 to 40 characters (e.g. LMS200;30106)");
  for (char c : type)
    if (c < 0x20 || c > 0x7E)
      throw ConfigError("type", "must be printable ASCII");
  requireInRange("reset_time", reset_time, 0.0, 60.0);
}

SickLmsDevice::SickLmsDevice(const SickLmsDeviceConfig& config) : cfg_(config)
{
  powerUp();
}

void SickLmsDevice::powerUp()
{
  baud_ = Baud::B9600;
  mode_ = kModeRequestOnly;
  angle_ = 180;
  resolution_ = Resolution::Half;
  config_ = defaultConfigBlock(Units::Centimetres);
  resetting_ = false;
}

SickLmsDevice::Answer SickLmsDevice::nak(std::uint8_t command)
{
  ++stats_.naks;
  stats_.last_nak_command = command;
  Answer a;
  a.bytes = { kNak };
  return a;
}

bool SickLmsDevice::writeConfig(const ConfigBlock& block, std::size_t size)
{
  // A partial write (Player sends the first 7 bytes) changes those and keeps the rest.
  ConfigBlock next = config_;
  std::copy(block.begin(), block.begin() + static_cast<std::ptrdiff_t>(size), next.begin());
  const bool real_time_indices = (next[kConfigAvailabilityOffset] & kAvailabilityRealTimeIndices) != 0;
  const bool ok = mode_ == kModeInstallation && rangeMaskOf(measuringModeOf(next)) != 0 &&
                  next[kConfigUnitsOffset] <= 1 && !real_time_indices;
  if (ok)
    config_ = next;
  return ok;
}

SickLmsDevice::Answer SickLmsDevice::handle(const Telegram& telegram, double now_s)
{
  Answer a;
  if (resetting_)
  {
    // The sensor is restarting: nothing on the line answers.
    ++stats_.while_resetting;
    return a;
  }
  const Request r = decodeRequest(telegram);
  Bytes reply;
  bool refused = false;
  switch (r.kind)
  {
    case Request::Kind::Reset:
      // Confirmed at the current rate; the restart drops the line to 9600, the power-on telegram
      // follows after reset_time (poll). The configuration block survives (it is in EEPROM).
      reply = encodeResetReply();
      resetting_ = true;
      reset_at_ = now_s;
      a.baud_after = baud_ == Baud::B9600 ? 0 : 9600;
      baud_ = Baud::B9600;
      break;
    case Request::Kind::RequestScan:
      a.scan = true;
      break;
    case Request::Kind::Status:
    {
      StatusInfo info;
      info.operating_mode = mode_;
      info.angle_deg = angle_;
      info.resolution = resolution_;
      info.baud = baud_;
      info.config = config_;
      reply = encodeStatusReply(info);
      break;
    }
    case Request::Kind::Errors:
      reply = encodeErrorsReply();
      break;
    case Request::Kind::Type:
      reply = encodeTypeReply(cfg_.type);
      break;
    case Request::Kind::SetBaud:
      reply = encodeModeReply(true);
      // Answered at the old rate; the new one applies once the reply is out.
      a.baud_after = baudRate(r.baud);
      baud_ = r.baud;
      break;
    case Request::Kind::StartContinuous:
      mode_ = kModeContinuous;
      reply = encodeModeReply(true);
      break;
    case Request::Kind::StopContinuous:
      mode_ = kModeRequestOnly;
      reply = encodeModeReply(true);
      break;
    case Request::Kind::Installation:
      refused = r.password != kPassword;
      if (!refused)
        mode_ = kModeInstallation;
      reply = encodeModeReply(!refused);
      break;
    case Request::Kind::SetVariant:
    {
      const auto res = static_cast<Resolution>(r.resolution);
      const bool known = r.resolution == 25 || r.resolution == 50 || r.resolution == 100;
      refused = !(known && supportedVariant(r.angle_deg, res));
      if (!refused)
      {
        angle_ = r.angle_deg;
        resolution_ = res;
      }
      reply = encodeVariantReply(!refused, angle_, resolution_);
      break;
    }
    case Request::Kind::ReadConfig:
      reply = encodeConfigReply(config_);
      break;
    case Request::Kind::WriteConfig:
      refused = !writeConfig(r.config, r.config_size);
      reply = encodeWriteConfigReply(!refused, config_);
      break;
    case Request::Kind::Unknown:
      return nak(telegram.command);
  }
  ++(refused ? stats_.refused : stats_.answered);
  a.bytes.push_back(kAck);
  a.bytes.insert(a.bytes.end(), reply.begin(), reply.end());
  return a;
}

SickLmsDevice::Answer SickLmsDevice::poll(double now_s)
{
  Answer a;
  if (!resetting_ || now_s - reset_at_ < cfg_.reset_time)
    return a;
  const ConfigBlock kept = config_;
  powerUp();
  config_ = kept;
  a.bytes = encodePowerOnTelegram(cfg_.type);
  return a;
}

Bytes SickLmsDevice::scanTelegram(const std::vector<float>& ranges_m) const
{
  const Units u = units();
  const std::uint16_t mask = rangeMask();
  std::vector<std::uint16_t> counts;
  counts.reserve(ranges_m.size());
  for (float r : ranges_m)
    counts.push_back(std::isinf(r) && r < 0.0f ? 0 : rangeToCounts(r, u, mask));
  return encodeScan(counts, u, kDefaultStatus, 0, mask);
}

}  // namespace romeo
