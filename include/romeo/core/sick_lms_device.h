// The SICK LMS 2xx's command side as its emulator runs it: the sensor's state (line speed, operating
// mode, scan variant, configuration block with measuring mode and range units) and the answer to
// each host telegram, ACK 0x06 then the reply, or NAK 0x15 (docs/protocols.md, "Replies the emulator
// sends"). Answers what sicktoolbox, Player's sicklms200, MRPT's CSickLaserSerial and our own
// SickLmsDriver send at start-up. ROS-free; time is passed in (seconds on any clock that only
// matters for the reset's restart delay).
#ifndef ROMEO_CORE_SICK_LMS_DEVICE_H
#define ROMEO_CORE_SICK_LMS_DEVICE_H

#include <cstdint>
#include <string>
#include <vector>

#include "romeo/core/sick_lms.h"
#include "romeo/core/sick_lms_commands.h"

namespace romeo
{

/// What the emulated sensor says about itself; field names are the ROS parameter names.
struct SickLmsDeviceConfig
{
  std::string type = "LMS200;30106";  ///< type designation of 0xBA (and the power-on telegram's text)
  double reset_time = 1.0;            ///< s from the reset confirmation 0x91 to the power-on telegram 0x90

  /// Throws ConfigError naming the first offending parameter.
  void validate() const;
};

/// What the device has refused or ignored, for the emulator's log.
struct SickLmsDeviceStats
{
  std::uint64_t answered = 0;        ///< ACK and a reply
  std::uint64_t naks = 0;            ///< unknown command, wrong data size, unknown mode byte
  std::uint64_t refused = 0;         ///< acknowledged but refused (wrong password, write outside installation, ...)
  std::uint64_t while_resetting = 0; ///< telegrams that arrived while the sensor was restarting (no answer)
  std::uint8_t last_nak_command = 0; ///< command byte of the last telegram answered with NAK
};

class SickLmsDevice
{
public:
  /// What to send back, a line speed to switch to once it is sent (0: none), and whether a single
  /// scan (0x30) was asked for: the emulator sends one 0xB0 after these bytes.
  struct Answer
  {
    sick_lms::Bytes bytes;
    int baud_after = 0;
    bool scan = false;
  };

  /// Power-up state: 9600 baud, values on request (0x25), 180 deg at 0.5 deg, measuring mode 0x00, cm.
  /// config must have passed validate().
  explicit SickLmsDevice(const SickLmsDeviceConfig& config = SickLmsDeviceConfig());

  /// Answers one telegram from the host at time now_s (s) and changes state as it asks.
  Answer handle(const sick_lms::Telegram& request, double now_s);
  /// After a reset, once reset_time has passed: the power-on telegram at 9600 (empty otherwise).
  Answer poll(double now_s);
  /// A power cycle: back to the power-up state, the configuration block too.
  void powerUp();

  int baud() const { return sick_lms::baudRate(baud_); }
  /// Operating mode byte: 0x00 installation, 0x24 continuous output, 0x25 values on request.
  std::uint8_t operatingMode() const { return mode_; }
  bool streaming() const { return mode_ == sick_lms::kModeContinuous && !resetting_; }
  bool resetting() const { return resetting_; }
  int angle() const { return angle_; }
  sick_lms::Resolution resolution() const { return resolution_; }
  sick_lms::Units units() const { return sick_lms::unitsOf(config_); }
  const sick_lms::ConfigBlock& config() const { return config_; }
  /// The range field of the configured measuring mode (0x1FFF, 0x3FFF or 0x7FFF).
  std::uint16_t rangeMask() const { return sick_lms::rangeMaskOf(sick_lms::measuringModeOf(config_)); }
  /// Values per scan of the current variant.
  int valueCount() const { return sick_lms::valueCount(angle_, resolution_); }
  /// The 0xB0 telegram of a scan, ranges in metres (REP-117: +Inf and NaN become "no return",
  /// -Inf, too close, becomes 0), in the configured units and measuring mode.
  sick_lms::Bytes scanTelegram(const std::vector<float>& ranges_m) const;
  const SickLmsDeviceStats& stats() const { return stats_; }

  static constexpr const char* kPassword = "SICK_LMS";

private:
  Answer nak(std::uint8_t command);
  bool writeConfig(const sick_lms::ConfigBlock& block, std::size_t size);

  SickLmsDeviceConfig cfg_;
  sick_lms::Baud baud_;
  std::uint8_t mode_;
  int angle_;
  sick_lms::Resolution resolution_;
  sick_lms::ConfigBlock config_;
  bool resetting_ = false;
  double reset_at_ = 0.0;
  SickLmsDeviceStats stats_;
};

}  // namespace romeo

#endif  // ROMEO_CORE_SICK_LMS_DEVICE_H
