// The SICK LMS 2xx's information telegrams, both directions: the 152-byte status block (0x31 ->
// 0xB1), the type designation (0x3A -> 0xBA, e.g. "LMS200;30106"), the error list (0x32 -> 0xB2),
// the reset confirmation (0x10 -> 0x91) and the power-on telegram (0x90). ROS-free.
//
// Offsets below are into the reply's data (the byte after the command is offset 0); sicktoolbox's
// _getSickStatus and Player's sicklms200 count from the command byte, so their indices are one
// higher (the scan angle at their 107 is our 106). docs/protocols.md lists which fields are exact.
#ifndef ROMEO_CORE_SICK_LMS_STATUS_H
#define ROMEO_CORE_SICK_LMS_STATUS_H

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "romeo/core/sick_lms.h"
#include "romeo/core/sick_lms_commands.h"

namespace romeo
{
namespace sick_lms
{

constexpr std::size_t kStatusSize = 152;  ///< data bytes of 0xB1 before the status byte
// Field offsets in the status block (data index; + 1 for sicktoolbox's and Player's payload index).
constexpr std::size_t kStatusSoftwareVersion = 0;  ///< 7 ASCII characters
constexpr std::size_t kStatusOperatingMode = 7;    ///< 0x00 installation, 0x24 streaming, 0x25 on request, ...
constexpr std::size_t kStatusDeviceStatus = 8;     ///< 0 ok
constexpr std::size_t kStatusVariantType = 17;     ///< 0 standard LMS 2xx type 6
constexpr std::size_t kStatusMeasuringMode = 101;
constexpr std::size_t kStatusScanAngle = 106;      ///< LE word, deg
constexpr std::size_t kStatusResolution = 108;     ///< LE word, 1/100 deg
constexpr std::size_t kStatusRestartMode = 110;
constexpr std::size_t kStatusRestartTime = 111;    ///< LE word
constexpr std::size_t kStatusBaud = 115;           ///< LE word, statusBaudWord()
constexpr std::size_t kStatusPermanentBaud = 118;  ///< 0: back to 9600 at power-up
constexpr std::size_t kStatusAddress = 119;
constexpr std::size_t kStatusUnits = 121;          ///< 0 cm, 1 mm
constexpr std::size_t kStatusLaserOff = 122;       ///< 0: laser on
constexpr std::size_t kStatusPromVersion = 123;    ///< 7 ASCII characters

/// What the status block reports; every field it does not name is zero.
struct StatusInfo
{
  std::string software_version = "V02.30 ";  ///< 7 characters (padded or cut)
  std::string prom_version = "V01.00 ";      ///< 7 characters
  std::uint8_t operating_mode = kModeRequestOnly;
  std::uint8_t device_status = 0;
  int angle_deg = 180;
  Resolution resolution = Resolution::Half;
  Baud baud = Baud::B9600;
  ConfigBlock config = defaultConfigBlock();  ///< measuring mode, units, restart mode and time
};

/// The baud-rate word of the status block: 0x8000 | (1 MHz / rate - 1), i.e. 0x8067 9600, 0x8033
/// 19200, 0x8019 38400, 0x8001 500 k (the values GearBox's sickacfr driver decodes).
std::uint16_t statusBaudWord(Baud baud);

/// 0xB1: the 152-byte block, then the status byte.
Bytes encodeStatusReply(const StatusInfo& info, std::uint8_t status = kDefaultStatus);
/// 0xBA: the type designation in ASCII, e.g. "LMS200;30106" (sicktoolbox matches it by substring).
Bytes encodeTypeReply(const std::string& type, std::uint8_t status = kDefaultStatus);
/// 0xB2: (error type, error code) pairs; none when the sensor has nothing to report.
Bytes encodeErrorsReply(const std::vector<std::pair<std::uint8_t, std::uint8_t>>& errors = {},
                        std::uint8_t status = kDefaultStatus);
/// 0x91: the reset is confirmed; the sensor restarts at 9600 after it.
Bytes encodeResetReply(std::uint8_t status = kDefaultStatus);
/// 0x90: the sensor is up (after a reset or at power-up), with a text (ours: the type designation).
Bytes encodePowerOnTelegram(const std::string& text, std::uint8_t status = kDefaultStatus);

/// Host-side decoders; false if the telegram is not that reply or has the wrong size.
bool decodeStatusReply(const Telegram& telegram, StatusInfo& info);
bool decodeTypeReply(const Telegram& telegram, std::string& type);

}  // namespace sick_lms
}  // namespace romeo

#endif  // ROMEO_CORE_SICK_LMS_STATUS_H
