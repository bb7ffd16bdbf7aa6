// SICK LMS 2xx start-up commands, the sensor's replies to them and continuous scan data (0xB0), both
// directions: the driver encodes requests and decodes replies; the emulator does the opposite.
// Every function returns or takes complete telegrams (sick_lms.h framing). ROS-free.
//
// Protocol facts used, and where they are uncertain, are listed in docs/protocols.md ("SICK LMS 2xx").
#ifndef ROMEO_CORE_SICK_LMS_COMMANDS_H
#define ROMEO_CORE_SICK_LMS_COMMANDS_H

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "romeo/core/sick_lms.h"

namespace romeo
{
namespace sick_lms
{

// Command bytes (host -> sensor); a reply's command is the request's | 0x80.
constexpr std::uint8_t kCmdChangeMode = 0x20;   ///< operating mode / baud rate; reply 0xA0
constexpr std::uint8_t kCmdStatus = 0x31;       ///< status request; reply 0xB1
constexpr std::uint8_t kCmdVariant = 0x3B;      ///< scan angle and resolution; reply 0xBB
constexpr std::uint8_t kCmdReadConfig = 0x74;   ///< read configuration block; reply 0xF4
constexpr std::uint8_t kCmdWriteConfig = 0x77;  ///< write configuration block; reply 0xF7
constexpr std::uint8_t kReplyScan = 0xB0;       ///< measured values (continuous output)

// Operating-mode bytes of command 0x20.
constexpr std::uint8_t kModeInstallation = 0x00;  ///< followed by the 8-byte password
constexpr std::uint8_t kModeContinuous = 0x24;    ///< continuous output of all values
constexpr std::uint8_t kModeRequestOnly = 0x25;   ///< values on request only (stops the stream)

/// Status byte the emulator puts in its replies; 0x10 is what published LMS 200 replies carry.
constexpr std::uint8_t kDefaultStatus = 0x10;

/// Line speeds the sensor can be switched to (it powers up at 9600).
enum class Baud
{
  B9600,
  B19200,
  B38400,
  B500000
};
/// The mode byte of command 0x20 that selects baud (0x42, 0x41, 0x40, 0x48).
std::uint8_t baudCode(Baud baud);
/// The rate in bit/s.
int baudRate(Baud baud);
/// Baud for a rate in bit/s; false for a rate the sensor does not offer.
bool baudFromRate(int rate, Baud& baud);

/// Unit of the range values (configuration block byte 6, and bits 14-15 of the scan's count word).
enum class Units : std::uint8_t
{
  Centimetres = 0,
  Millimetres = 1
};
/// Metres per range count.
double unitMetres(Units units);

/// Angular resolution in hundredths of a degree, as on the wire.
enum class Resolution : std::uint16_t
{
  Quarter = 25,
  Half = 50,
  One = 100
};
/// Values per scan: angle / resolution + 1 (100 deg x 0.25 -> 401, 180 x 0.5 -> 361, 180 x 1 -> 181).
int valueCount(int angle_deg, Resolution resolution);
/// Whether the LMS 2xx supports the combination (0.25 deg only with 100 deg).
bool supportedVariant(int angle_deg, Resolution resolution);

/// The 34-byte LMS 2xx configuration block of commands 0x74/0x77 (blocks A..A4). We interpret only
/// byte 5 (measuring mode) and byte 6 (units); the emulator echoes the rest.
using ConfigBlock = std::array<std::uint8_t, 34>;
constexpr std::size_t kConfigMeasuringModeOffset = 5;
constexpr std::size_t kConfigUnitsOffset = 6;
/// The emulator's power-up block: all zero (8 m / 80 m mode, fields A, B and dazzle) except units.
ConfigBlock defaultConfigBlock(Units units = Units::Centimetres);
void setUnits(ConfigBlock& block, Units units);
Units unitsOf(const ConfigBlock& block);

// ---- host -> sensor (all addressed 0x00) ----
Bytes encodeStatusRequest();
Bytes encodeSetBaud(Baud baud);
Bytes encodeStartContinuous();
Bytes encodeStopContinuous();
/// 0x20 0x00 + password (8 characters, default "SICK_LMS"): needed before a configuration write.
Bytes encodeInstallationMode(const std::string& password = "SICK_LMS");
/// 0x3B angle (LE, deg) resolution (LE, 1/100 deg); angle_deg 100 or 180.
Bytes encodeSetVariant(int angle_deg, Resolution resolution);
Bytes encodeReadConfig();
Bytes encodeWriteConfig(const ConfigBlock& block);
/// Units are part of the configuration block: write `current` (as read with 0x74) with the units
/// changed. Sequence: installation mode, read config, this, then stop/start continuous.
Bytes encodeSetUnits(ConfigBlock current, Units units);

/// What a request asks for (emulator side).
struct Request
{
  enum class Kind
  {
    Unknown,       ///< well-framed but not one of ours: the emulator answers NAK
    Status,
    SetBaud,
    StartContinuous,
    StopContinuous,
    Installation,  ///< password in `password`
    SetVariant,
    ReadConfig,
    WriteConfig
  };
  Kind kind = Kind::Unknown;
  Baud baud = Baud::B9600;
  int angle_deg = 0;
  std::uint16_t resolution = 0;  ///< 1/100 deg as sent (may be unsupported)
  std::string password;
  ConfigBlock config{};
};
/// Classifies a telegram from the host; wrong data sizes give Kind::Unknown.
Request decodeRequest(const Telegram& telegram);

// ---- sensor -> host replies (all addressed 0x80, status byte last) ----
/// Any reply: command | 0x80, data, then status.
Bytes encodeReply(std::uint8_t request_command, const Bytes& data, std::uint8_t status = kDefaultStatus);
/// 0xA0 to 0x20: first data byte 0x00 = done, 0x01 = refused (e.g. wrong password).
Bytes encodeModeReply(bool done, std::uint8_t status = kDefaultStatus);
/// 0xBB to 0x3B: 0x01 accepted / 0x00 refused, then the angle and resolution now in effect.
Bytes encodeVariantReply(bool accepted, int angle_deg, Resolution resolution,
                         std::uint8_t status = kDefaultStatus);
/// 0xF4 to 0x74: the block.
Bytes encodeConfigReply(const ConfigBlock& block, std::uint8_t status = kDefaultStatus);
/// 0xF7 to 0x77: 0x01 accepted / 0x00 refused, then the block now in effect.
Bytes encodeWriteConfigReply(bool accepted, const ConfigBlock& block, std::uint8_t status = kDefaultStatus);

/// Driver-side reply decoders; false if the telegram is not that reply or has the wrong size.
bool decodeModeReply(const Telegram& telegram, bool& done);
bool decodeVariantReply(const Telegram& telegram, bool& accepted, int& angle_deg, std::uint16_t& resolution);
bool decodeConfigReply(const Telegram& telegram, ConfigBlock& block);
bool decodeWriteConfigReply(const Telegram& telegram, bool& accepted, ConfigBlock& block);

// ---- continuous scan data 0xB0 ----
/// Range code the emulator sends for "no return" (all 13 range bits set, 8191). On the real sensor
/// codes just below it (8183..8190) flag dazzle and other errors too (see docs/protocols.md).
constexpr std::uint16_t kNoReturn = 0x1FFF;
constexpr std::uint16_t kRangeMask = 0x1FFF;  ///< 8 m / 80 m measuring modes

/// One decoded scan.
struct Scan
{
  std::vector<std::uint16_t> ranges;  ///< word & range_mask, in `units`
  std::vector<std::uint8_t> flags;    ///< the remaining high bits of each word, shifted down (field A/B/C...)
  Units units = Units::Centimetres;   ///< from bits 14-15 of the count word
  std::uint8_t partial_index = 0;     ///< bits 11-12: interlaced 0.25-degree sub-scan (0..3)
  std::uint8_t status = 0;
};

/// Decodes a 0xB0 reply: data = count word (value count = b0 + 256 * (b1 & 3), flags in b1's upper
/// bits), count LE words, status. False on another command or a size that does not match the count.
bool decodeScan(const Telegram& telegram, Scan& scan, std::uint16_t range_mask = kRangeMask);
/// A complete 0xB0 telegram from ranges already in `units` counts; values above kRangeMask are
/// clamped to kNoReturn. Up to 1023 values.
Bytes encodeScan(const std::vector<std::uint16_t>& ranges, Units units, std::uint8_t status = kDefaultStatus,
                 std::uint8_t partial_index = 0);
/// Range in metres to counts: non-finite, negative or beyond the 13-bit range gives kNoReturn.
std::uint16_t rangeToCounts(double range_m, Units units);
/// Counts to metres; kNoReturn and the error codes above 8182 give +infinity.
double countsToRange(std::uint16_t counts, Units units);

}  // namespace sick_lms
}  // namespace romeo

#endif  // ROMEO_CORE_SICK_LMS_COMMANDS_H
