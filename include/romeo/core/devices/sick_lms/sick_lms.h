// SICK LMS 2xx RS-232 telegrams: CRC, framing, the streaming frame parser and the line timing of a
// telegram (wire time, scan period). Commands, replies and scan data are in sick_lms_commands.h. ROS-free.
//
// Telegram: STX 0x02 | address (0x00 host -> sensor, 0x80 sensor -> host) | length, 2 bytes LE |
// command | data | CRC-16, 2 bytes LE. The length counts the command and every data byte; in a
// sensor's reply the status byte is the last data byte and is counted too (verified on the published
// reply 02 80 03 00 A0 00 10 16 0A). The CRC covers STX through the last data byte.
// Between telegrams the sensor sends ACK 0x06 (request accepted) or NAK 0x15 (request rejected).
#ifndef ROMEO_CORE_DEVICES_SICK_LMS_SICK_LMS_H
#define ROMEO_CORE_DEVICES_SICK_LMS_SICK_LMS_H

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "romeo/core/serial/line_timing.h"

namespace romeo
{
namespace sick_lms
{

using Bytes = std::vector<std::uint8_t>;

constexpr std::uint8_t kStx = 0x02;
constexpr std::uint8_t kAck = 0x06;
constexpr std::uint8_t kNak = 0x15;
constexpr std::uint8_t kHostAddress = 0x00;    ///< address of telegrams to the sensor
constexpr std::uint8_t kSensorAddress = 0x80;  ///< address of telegrams from the sensor
/// Longest length field accepted by default: the largest LMS 2xx telegram payload (812 bytes,
/// sicktoolbox's SICK_LMS_2XX_MSG_PAYLOAD_MAX_LEN); a 401-value 0.25-degree scan needs 806.
constexpr std::size_t kMaxLength = 812;

/// SICK's CRC-16 (generator 0x8005 in the shift-register form of the LMS telegram listing: the
/// register shifts left once per byte and the current and previous byte are XORed in as one
/// 16-bit word). Initial value 0, no final XOR.
std::uint16_t crc16(const std::uint8_t* data, std::size_t size);
inline std::uint16_t crc16(const Bytes& data) { return crc16(data.data(), data.size()); }

/// One telegram. data is everything between the command byte and the CRC.
struct Telegram
{
  std::uint8_t address = kHostAddress;
  std::uint8_t command = 0;
  Bytes data;

  bool fromSensor() const { return (address & 0x80) != 0; }
  /// The status byte of a sensor's reply (its last data byte); empty for requests.
  std::optional<std::uint8_t> status() const;
};

/// The telegram on the wire, CRC included. data.size() + 1 must not exceed 65535.
Bytes encodeTelegram(const Telegram& telegram);
Bytes encodeTelegram(std::uint8_t address, std::uint8_t command, const Bytes& data);

/// Seconds the bytes take on an 8N1 line (10 bits per byte) at baud bit/s: lineTime.
inline double wireTime(std::size_t bytes, double baud) { return lineTime(bytes, baud); }
inline double wireTime(const Bytes& bytes, double baud) { return lineTime(bytes.size(), baud); }

constexpr double kMirrorHz = 75.0;  ///< mirror turns per second of an LMS 2xx: at most one scan each

/// Bytes of a scan telegram (0xB0) of `values` values: STX, address, length (2), command, count
/// word (2), the values (2 each), status, CRC (2); what encodeScan writes.
constexpr std::size_t scanTelegramBytes(std::size_t values) { return 10 + 2 * values; }
/// Seconds a scan telegram of `values` values takes on the line at baud: the scan was complete when
/// its telegram began to leave the sensor, this long before its last byte arrived.
inline double scanWireTime(std::size_t values, double baud) { return lineTime(scanTelegramBytes(values), baud); }
/// Seconds between scans in continuous output: a mirror turn, or the telegram's wire time when the line
/// is slower (the sensor sends its latest scan as soon as the line is free).
inline double scanPeriod(std::size_t values, double baud)
{
  const double wire = scanWireTime(values, baud);
  return wire > 1.0 / kMirrorHz ? wire : 1.0 / kMirrorHz;
}

/// One item of the byte stream.
struct Frame
{
  enum class Kind
  {
    Telegram,  ///< a telegram with a valid CRC
    Ack,       ///< 0x06 between telegrams
    Nak        ///< 0x15 between telegrams
  };
  Kind kind = Kind::Telegram;
  Telegram telegram;  ///< only for Kind::Telegram
};

/// Frame parser settings.
struct ParserConfig
{
  std::size_t max_length = kMaxLength;   ///< length fields above are rejected (and 0 always)
  std::optional<std::uint8_t> address;   ///< accept only this address byte (empty: any)
  bool report_ack = true;                ///< return ACK/NAK bytes found between telegrams

  /// Throws ConfigError unless 1 <= max_length <= 65535.
  void validate() const;
};

/// The settings of a parser that accepts only telegrams with this address byte (kSensorAddress on
/// the host's side, kHostAddress on the sensor's).
inline ParserConfig parserFor(std::uint8_t address)
{
  ParserConfig c;
  c.address = address;
  return c;
}

/// Counters of FrameParser.
struct ParserStats
{
  std::uint64_t telegrams = 0;
  std::uint64_t acks = 0;
  std::uint64_t naks = 0;
  std::uint64_t garbage_bytes = 0;  ///< bytes outside telegrams (ACK/NAK not counted when reported)
  std::uint64_t bad_address = 0;    ///< candidate STX followed by an address the config refuses
  std::uint64_t bad_length = 0;     ///< length field 0 or above max_length
  std::uint64_t crc_errors = 0;
  std::uint64_t truncated = 0;      ///< candidates abandoned by idle()

  std::uint64_t errors() const { return bad_address + bad_length + crc_errors + truncated; }
};

/// Streaming telegram parser: the one ingestion point for either end of the line. Bytes of any
/// chunking go in; telegrams with a valid CRC (and ACK/NAK) come out. A candidate that fails (bad
/// address, implausible length, CRC) costs only its STX: the scan resumes at the next byte, so a
/// real telegram that followed garbage or a truncated one is still found.
///
/// A stray STX followed by a plausible length (e.g. the start of a truncated telegram) makes the
/// parser wait for that many bytes before the CRC disproves it; telegrams behind it are delayed,
/// not lost. The reader calls idle() when the line has been quiet for longer than a telegram's
/// inter-byte gap: then no partial candidate can complete and everything behind it comes out at
/// once. Setting ParserConfig::address makes stray starts 256 times rarer. Holds at most
/// max_length + 5 bytes between calls.
class FrameParser
{
public:
  /// config must have passed validate().
  explicit FrameParser(const ParserConfig& config = ParserConfig());

  std::vector<Frame> feed(const std::uint8_t* data, std::size_t size);
  std::vector<Frame> feed(const Bytes& bytes) { return feed(bytes.data(), bytes.size()); }
  /// The line is idle: abandons every incomplete candidate (counted as truncated) and returns the
  /// telegrams found behind them. Leaves the buffer empty.
  std::vector<Frame> idle();
  /// Drops any partial telegram; counters are kept.
  void reset() { buffer_.clear(); }

  const ParserStats& stats() const { return stats_; }
  std::size_t buffered() const { return buffer_.size(); }

private:
  void parse(std::vector<Frame>& out, bool idle);

  ParserConfig config_;
  Bytes buffer_;
  ParserStats stats_;
};

}  // namespace sick_lms
}  // namespace romeo

#endif  // ROMEO_CORE_DEVICES_SICK_LMS_SICK_LMS_H
