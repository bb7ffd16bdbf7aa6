#include "romeo/core/sick_lms_device.h"

#include <cmath>

namespace romeo
{

using namespace sick_lms;

SickLmsDevice::SickLmsDevice()
{
  powerUp();
}

void SickLmsDevice::powerUp()
{
  baud_ = Baud::B9600;
  streaming_ = false;
  installation_ = false;
  angle_ = 180;
  resolution_ = Resolution::Half;
  config_ = defaultConfigBlock(Units::Centimetres);
}

SickLmsDevice::Answer SickLmsDevice::handle(const Telegram& telegram)
{
  const Request r = decodeRequest(telegram);
  Answer a;
  Bytes reply;
  switch (r.kind)
  {
    case Request::Kind::SetBaud:
      reply = encodeModeReply(true);
      // Answered at the old rate; the new one applies once the reply is out.
      a.baud_after = baudRate(r.baud);
      baud_ = r.baud;
      break;
    case Request::Kind::StartContinuous:
      streaming_ = true;
      reply = encodeModeReply(true);
      break;
    case Request::Kind::StopContinuous:
      streaming_ = false;
      reply = encodeModeReply(true);
      break;
    case Request::Kind::Installation:
      installation_ = r.password == kPassword;
      reply = encodeModeReply(installation_);
      break;
    case Request::Kind::SetVariant:
    {
      const auto res = static_cast<Resolution>(r.resolution);
      const bool known = r.resolution == 25 || r.resolution == 50 || r.resolution == 100;
      // 0.25 deg needs interlaced partial scans, which the emulator does not produce.
      const bool ok = known && res != Resolution::Quarter && supportedVariant(r.angle_deg, res);
      if (ok)
      {
        angle_ = r.angle_deg;
        resolution_ = res;
      }
      reply = encodeVariantReply(ok, angle_, resolution_);
      break;
    }
    case Request::Kind::ReadConfig:
      reply = encodeConfigReply(config_);
      break;
    case Request::Kind::WriteConfig:
      if (installation_)
        config_ = r.config;
      reply = encodeWriteConfigReply(installation_, config_);
      break;
    case Request::Kind::Status:  // the 0xB1 status reply is not modelled (docs/protocols.md)
    case Request::Kind::Unknown:
      a.bytes = { kNak };
      return a;
  }
  a.bytes.push_back(kAck);
  a.bytes.insert(a.bytes.end(), reply.begin(), reply.end());
  return a;
}

Bytes SickLmsDevice::scanTelegram(const std::vector<float>& ranges_m) const
{
  const Units u = units();
  std::vector<std::uint16_t> counts;
  counts.reserve(ranges_m.size());
  for (float r : ranges_m)
    counts.push_back(std::isinf(r) && r < 0.0f ? 0 : rangeToCounts(r, u));
  return encodeScan(counts, u);
}

}  // namespace romeo
