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

// Command bytes (host -> sensor); a reply's command is the request's | 0x80, except the reset's.
constexpr std::uint8_t kCmdReset = 0x10;        ///< initialise and reset; reply 0x91, later the power-on 0x90
constexpr std::uint8_t kCmdChangeMode = 0x20;   ///< operating mode / baud rate; reply 0xA0
constexpr std::uint8_t kCmdRequestScan = 0x30;  ///< measured values on request; reply 0xB0
constexpr std::uint8_t kCmdStatus = 0x31;       ///< status request; reply 0xB1 (sick_lms_status.h)
constexpr std::uint8_t kCmdErrors = 0x32;       ///< error and test messages; reply 0xB2
constexpr std::uint8_t kCmdType = 0x3A;         ///< type designation; reply 0xBA
constexpr std::uint8_t kCmdVariant = 0x3B;      ///< scan angle and resolution; reply 0xBB
constexpr std::uint8_t kCmdReadConfig = 0x74;   ///< read configuration block; reply 0xF4
constexpr std::uint8_t kCmdWriteConfig = 0x77;  ///< write configuration block; reply 0xF7
constexpr std::uint8_t kReplyScan = 0xB0;       ///< measured values (continuous output, or one on request)
constexpr std::uint8_t kReplyReset = 0x91;      ///< reset confirmed (sent before the sensor restarts)
constexpr std::uint8_t kPowerOn = 0x90;         ///< sent at 9600 when the sensor is up again after a reset
constexpr std::uint8_t kScanAllValues = 0x01;   ///< data byte of 0x30: all values of one scan

// Operating-mode bytes of command 0x20.
constexpr std::uint8_t kModeInstallation = 0x00;  ///< followed by the 8-byte password
constexpr std::uint8_t kModeContinuous = 0x24;    ///< continuous output of all values
constexpr std::uint8_t kModeRequestOnly = 0x25;   ///< monitoring, values on request only (stops the stream)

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

/// The 34-byte LMS 2xx configuration block of commands 0x74/0x77 (blocks A..A4, as sicktoolbox's
/// _parseSickConfigProfile lays them out). We interpret byte 4 (availability: 0x02 asks for real-time
/// indices in the scan), byte 5 (measuring mode) and byte 6 (units); the emulator keeps the rest.
using ConfigBlock = std::array<std::uint8_t, 34>;
constexpr std::size_t kConfigAvailabilityOffset = 4;
constexpr std::size_t kConfigMeasuringModeOffset = 5;
constexpr std::size_t kConfigUnitsOffset = 6;
constexpr std::size_t kConfigRestartOffset = 10;      ///< block I, restart mode
constexpr std::size_t kConfigRestartTimeOffset = 11;  ///< block J, restart time
constexpr std::uint8_t kAvailabilityRealTimeIndices = 0x02;
/// Measuring modes (config byte 5) the emulator models: the range field of a scan value is 13 bits
/// in 0x00..0x02 (8 m in mm, 80 m in cm), 14 bits in 0x03..0x04 (16 m), 15 bits in 0x05..0x06 (32 m).
constexpr std::uint8_t kMeasuringMode8m = 0x00;   ///< 8 m / 80 m, fields A, B and dazzle (power-up)
constexpr std::uint8_t kMeasuringMode32m = 0x06;  ///< 32 m, field A (MRPT's millimetre set-up)
/// The range mask of a measuring mode (0x1FFF, 0x3FFF or 0x7FFF); 0 for a mode we do not model
/// (0x0F immediate, 0x3F reflectivity, ...).
std::uint16_t rangeMaskOf(std::uint8_t measuring_mode);
/// The emulator's power-up block: all zero (8 m / 80 m mode, fields A, B and dazzle) except units.
ConfigBlock defaultConfigBlock(Units units = Units::Centimetres);
void setUnits(ConfigBlock& block, Units units);
Units unitsOf(const ConfigBlock& block);
inline std::uint8_t measuringModeOf(const ConfigBlock& block) { return block[kConfigMeasuringModeOffset]; }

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
/// The same with the measuring mode set too (our driver decodes the 13-bit range field of mode 0x00).
Bytes encodeSetUnits(ConfigBlock current, Units units, std::uint8_t measuring_mode);
Bytes encodeReset();
/// 0x30 0x01: one scan's values, answered with a single 0xB0.
Bytes encodeScanRequest();
Bytes encodeErrorsRequest();
Bytes encodeTypeRequest();

/// What a request asks for (emulator side).
struct Request
{
  enum class Kind
  {
    Unknown,       ///< well-framed but not one of ours, or the wrong size: the emulator answers NAK
    Reset,
    RequestScan,   ///< 0x30 0x01
    Status,
    Errors,
    Type,
    SetBaud,
    StartContinuous,
    StopContinuous,
    Installation,  ///< password in `password`
    SetVariant,
    ReadConfig,
    WriteConfig    ///< the first `config_size` bytes of `config` (1..34; fewer is a partial write)
  };
  Kind kind = Kind::Unknown;
  Baud baud = Baud::B9600;
  int angle_deg = 0;
  std::uint16_t resolution = 0;  ///< 1/100 deg as sent (may be unsupported)
  std::string password;
  ConfigBlock config{};
  std::size_t config_size = 0;
};
/// Classifies a telegram from the host; wrong data sizes give Kind::Unknown. A write of fewer than
/// 34 configuration bytes (Player's sicklms200 sends the first 7) is a partial write.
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

// ---- scan data 0xB0 ----
/// Range code the emulator sends for "no return" (all 13 range bits set, 8191, "measured value not
/// valid"). Codes just below it (8183..8190) flag dazzle, overflow, "beyond the maximum" (8183) and
/// other errors (see docs/protocols.md); in the 16 m and 32 m modes the same codes sit below 0x3FFF
/// and 0x7FFF.
constexpr std::uint16_t kNoReturn = 0x1FFF;
constexpr std::uint16_t kRangeMask = 0x1FFF;  ///< 8 m / 80 m measuring modes
/// The largest code that is a range under range_mask (8182, 16374, 32758): 9 codes below the mask.
constexpr std::uint16_t maxRangeCounts(std::uint16_t range_mask) { return static_cast<std::uint16_t>(range_mask - 9); }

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
/// A complete 0xB0 telegram from ranges already in `units` counts; values above range_mask are
/// clamped to range_mask (no return). Up to 1023 values.
Bytes encodeScan(const std::vector<std::uint16_t>& ranges, Units units, std::uint8_t status = kDefaultStatus,
                 std::uint8_t partial_index = 0, std::uint16_t range_mask = kRangeMask);
/// Range in metres to counts: non-finite, negative or beyond maxRangeCounts(range_mask) gives the
/// no-return code range_mask.
std::uint16_t rangeToCounts(double range_m, Units units, std::uint16_t range_mask = kRangeMask);
/// Counts to metres; the no-return and error codes above maxRangeCounts(range_mask) give +infinity.
double countsToRange(std::uint16_t counts, Units units, std::uint16_t range_mask = kRangeMask);

}  // namespace sick_lms
}  // namespace romeo

#endif  // ROMEO_CORE_SICK_LMS_COMMANDS_H
