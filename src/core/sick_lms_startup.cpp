#include "romeo/core/sick_lms_startup.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include "romeo/core/config_check.h"

namespace romeo
{

using namespace sick_lms;

namespace
{
using Clock = std::chrono::steady_clock;

// The longest reply we wait for (0xF7 with its 34-byte block, plus ACK), for the wire-time budget.
constexpr std::size_t kLongestReply = 1 + 5 + 1 + 1 + 34 + 1 + 2;

class Exchange
{
public:
  Exchange(SickLmsLink& link, const SickLmsStartupConfig& config, const std::atomic<bool>* stop)
    : link_(link), config_(config), stop_(stop)
  {
  }

  /// Sends a request and returns the reply telegram (command `reply`); throws naming the step.
  std::optional<Telegram> request(const Bytes& bytes, std::uint8_t reply, const std::string& step, bool quiet = false)
  {
    link_.send(bytes);
    const double budget = config_.reply_timeout + wireTime(bytes.size() + kLongestReply, link_.baud());
    const Clock::time_point end = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                                     std::chrono::duration<double>(budget));
    bool acked = false;
    while (Clock::now() < end)
    {
      if (stop_ && stop_->load())
        throw SerialError("start-up interrupted");
      const double left = std::chrono::duration<double>(end - Clock::now()).count();
      const std::optional<Frame> f = link_.receive(std::min(left, 0.05));
      if (!f)
        continue;
      if (f->kind == Frame::Kind::Nak)
        throw SerialError(step + ": rejected (NAK)");
      if (f->kind == Frame::Kind::Ack)
        acked = true;
      else if (f->telegram.command == reply)
        return f->telegram;
      // Anything else is scan data still streaming from an earlier session: ignored.
    }
    if (quiet)
      return std::nullopt;
    throw SerialError(step + (acked ? ": acknowledged but no reply" : ": no answer") + " within " +
                      std::to_string(static_cast<int>(budget * 1000.0)) + " ms");
  }

private:
  SickLmsLink& link_;
  const SickLmsStartupConfig& config_;
  const std::atomic<bool>* stop_;
};

std::string variantText(int angle, Resolution r)
{
  char buf[48];
  std::snprintf(buf, sizeof(buf), "%d deg x %.2f deg", angle, static_cast<int>(r) / 100.0);
  return buf;
}
}  // namespace

void SickLmsStartupConfig::validate() const
{
  Baud b;
  if (!baudFromRate(baud, b))
    throw ConfigError("baud", "must be 9600, 19200, 38400 or 500000 (got " + std::to_string(baud) + ")");
  if (angle_deg != 100 && angle_deg != 180)
    throw ConfigError("angle", "must be 100 or 180 deg (got " + std::to_string(angle_deg) + ")");
  if (resolution_cdeg != 50 && resolution_cdeg != 100)
    throw ConfigError("resolution", "must be 50 or 100 (1/100 deg; got " + std::to_string(resolution_cdeg) + ")");
  requireInRange("reply_timeout", reply_timeout, 0.01, 10.0);
  if (password.size() != 8)
    throw ConfigError("password", "must be 8 characters");
}

SickLmsSetup startSickLms(SickLmsLink& link, const SickLmsStartupConfig& config, const std::atomic<bool>* stop)
{
  Exchange x(link, config, stop);
  SickLmsSetup s;
  bool done = false;

  // 1. Find the sensor: the power-up rate first, then the working rate, then the others. Stopping
  // the continuous output is harmless at any state and makes the line quiet for what follows.
  std::vector<int> rates = { 9600, config.baud, 19200, 38400, 500000 };
  std::vector<int> tried;
  for (int rate : rates)
  {
    if (std::find(tried.begin(), tried.end(), rate) != tried.end())
      continue;
    tried.push_back(rate);
    link.setBaud(rate);
    const auto reply = x.request(encodeStopContinuous(), 0xA0, "stop output", true);
    if (reply && decodeModeReply(*reply, done) && done)
    {
      s.found_baud = rate;
      break;
    }
  }
  if (s.found_baud == 0)
  {
    std::string list;
    for (int r : tried)
      list += (list.empty() ? "" : ", ") + std::to_string(r);
    throw SerialError("no answer from the sensor at " + list + " baud");
  }
  // 2. The working rate: the sensor answers at the old rate, then switches.
  if (s.found_baud != config.baud)
  {
    Baud b;
    baudFromRate(config.baud, b);
    const auto reply = x.request(encodeSetBaud(b), 0xA0, "set " + std::to_string(config.baud) + " baud");
    if (!decodeModeReply(*reply, done) || !done)
      throw SerialError("set " + std::to_string(config.baud) + " baud: refused");
    link.setBaud(config.baud);
  }
  s.baud = config.baud;
  // 3. Scan variant.
  const std::string variant = "set variant " + variantText(config.angle_deg, config.resolution());
  {
    const auto reply = x.request(encodeSetVariant(config.angle_deg, config.resolution()), 0xBB, variant);
    bool accepted = false;
    int angle = 0;
    std::uint16_t res = 0;
    if (!decodeVariantReply(*reply, accepted, angle, res) || !accepted)
      throw SerialError(variant + ": refused");
    s.angle_deg = angle;
    s.resolution = static_cast<Resolution>(res);
  }
  // 4. Units and measuring mode, in the configuration block: installation mode, read, write back if
  // they differ. The block is kept across power cycles, so a sensor another program set to the 16 m
  // or 32 m mode (MRPT's millimetre set-up uses 32 m) would send wider range fields than we decode.
  {
    const auto inst = x.request(encodeInstallationMode(config.password), 0xA0, "installation mode");
    if (!decodeModeReply(*inst, done) || !done)
      throw SerialError("installation mode: refused (wrong password?)");
    ConfigBlock block{};
    if (!decodeConfigReply(*x.request(encodeReadConfig(), 0xF4, "read configuration"), block))
      throw SerialError("read configuration: malformed reply");
    if (unitsOf(block) != config.units() || measuringModeOf(block) != kMeasuringMode8m)
    {
      bool accepted = false;
      ConfigBlock now{};
      const auto w = x.request(encodeSetUnits(block, config.units(), kMeasuringMode8m), 0xF7,
                               "write configuration (units)");
      if (!decodeWriteConfigReply(*w, accepted, now) || !accepted || unitsOf(now) != config.units() ||
          measuringModeOf(now) != kMeasuringMode8m)
        throw SerialError("write configuration (units): refused");
    }
    s.units = config.units();
  }
  // 5. Continuous output of every value.
  const auto start = x.request(encodeStartContinuous(), 0xA0, "start continuous output");
  if (!decodeModeReply(*start, done) || !done)
    throw SerialError("start continuous output: refused");
  return s;
}

void SerialSickLink::send(const Bytes& bytes)
{
  port_.write(reinterpret_cast<const char*>(bytes.data()), bytes.size(), 1.0);
}

void SerialSickLink::setBaud(int baud)
{
  port_.setBaud(baud);
  port_.flushInput();
  parser_.reset();
  pending_.clear();
}

std::optional<Frame> SerialSickLink::receive(double timeout_s)
{
  if (pending_.empty())
  {
    char buf[1024];
    const std::size_t n = port_.read(buf, sizeof(buf), timeout_s);
    pending_ = n > 0 ? parser_.feed(reinterpret_cast<const std::uint8_t*>(buf), n) : parser_.idle();
  }
  if (pending_.empty())
    return std::nullopt;
  Frame f = std::move(pending_.front());
  pending_.erase(pending_.begin());
  return f;
}

}  // namespace romeo
