// The SICK LMS 2xx's command side as its emulator runs it: the sensor's state (line speed, scan
// variant, configuration block with the range units, installation mode, continuous output) and the
// answer to each host telegram, ACK 0x06 then the reply, or NAK 0x15 (docs/protocols.md, "Replies the
// emulator sends"). ROS-free.
#ifndef ROMEO_CORE_SICK_LMS_DEVICE_H
#define ROMEO_CORE_SICK_LMS_DEVICE_H

#include <string>

#include "romeo/core/sick_lms.h"
#include "romeo/core/sick_lms_commands.h"

namespace romeo
{

class SickLmsDevice
{
public:
  /// What to send back, and a line speed to switch to once it is sent (0: none).
  struct Answer
  {
    sick_lms::Bytes bytes;
    int baud_after = 0;
  };

  /// Power-up state: 9600 baud, 180 deg at 0.5 deg, cm units, output stopped.
  SickLmsDevice();

  /// Answers one telegram from the host and changes state as it asks.
  Answer handle(const sick_lms::Telegram& request);
  /// A power cycle: back to the power-up state.
  void powerUp();

  int baud() const { return sick_lms::baudRate(baud_); }
  bool streaming() const { return streaming_; }
  int angle() const { return angle_; }
  sick_lms::Resolution resolution() const { return resolution_; }
  sick_lms::Units units() const { return sick_lms::unitsOf(config_); }
  /// Values per scan of the current variant.
  int valueCount() const { return sick_lms::valueCount(angle_, resolution_); }
  /// The 0xB0 telegram of a scan, ranges in metres (REP-117: +Inf and NaN become "no return",
  /// -Inf, too close, becomes 0), in the configured units.
  sick_lms::Bytes scanTelegram(const std::vector<float>& ranges_m) const;

  static constexpr const char* kPassword = "SICK_LMS";

private:
  sick_lms::Baud baud_;
  bool streaming_;
  bool installation_;
  int angle_;
  sick_lms::Resolution resolution_;
  sick_lms::ConfigBlock config_;
};

}  // namespace romeo

#endif  // ROMEO_CORE_SICK_LMS_DEVICE_H
