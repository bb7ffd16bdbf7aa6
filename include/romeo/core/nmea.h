// NMEA 0183 for GPS receivers: the sentence splitter (framing and checksum), the decoded GGA, RMC,
// VTG and GST records and the streaming parser. ROS-free, std only.
//
// Units of every decoded value: angles in decimal degrees (latitude + north, longitude + east,
// courses clockwise from north, magnetic variation + east), distances and sigmas in metres, speeds in
// m/s (converted from knots or km/h), times of day in seconds since UTC midnight, ages in seconds.
// A field left empty in the sentence is an empty std::optional; nothing is invented.
//
// Tolerance (as real receivers print NMEA): a field the fix does not use (GST RMS, ellipse axes and
// orientation, GGA satellites, DGPS age and station, RMC date, magnetic variation and nav status, VTG
// magnetic course and mode) never rejects a sentence: when malformed it is left empty and counted in
// ParserStats::tolerated. A field the fix uses (time, position, quality, HDOP, altitudes, status,
// speed, course, GST sigmas) that is malformed still rejects the sentence (bad_field). Fields after
// the standard ones (NMEA 4.1 additions, vendor extras) are ignored.
//
// Talkers: GP (GPS), GN (multi-GNSS), GL (GLONASS), GA (Galileo), GB and BD (BeiDou), GQ (QZSS) and
// GI (NavIC) are decoded; any other talker's GGA/RMC/VTG/GST is counted as ignored (not an error)
// unless ParserConfig::accept_any_talker is set. Proprietary ($P...), vendor ($GYOACC, ...) and other
// well-formed sentence types (GSA, GSV, GLL, ...) are counted as ignored.
#ifndef ROMEO_CORE_NMEA_H
#define ROMEO_CORE_NMEA_H

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace romeo
{
namespace nmea
{

constexpr double kKnotToMps = 1852.0 / 3600.0;  ///< 1 international knot in m/s (exact)
constexpr double kKmhToMps = 1.0 / 3.6;         ///< 1 km/h in m/s

/// XOR of the bytes of body (the text between '$' and '*').
std::uint8_t checksum(const std::string& body);
/// "$" + body + "*HH\r\n" with HH the checksum as two upper-case hex digits.
std::string frame(const std::string& body);

/// Rejections counted by LineSplitter (each counts one line, except garbage_bytes).
struct SplitterStats
{
  std::uint64_t lines = 0;               ///< lines passed on with a valid checksum
  std::uint64_t garbage_bytes = 0;       ///< bytes outside any line (CR, LF between lines not counted)
  std::uint64_t bad_checksum = 0;        ///< "*hh" present but does not match
  std::uint64_t malformed_checksum = 0;  ///< no '*', or not exactly two hex digits after it
  std::uint64_t too_long = 0;            ///< longer than the configured maximum
  std::uint64_t truncated = 0;           ///< a new '$' arrived before the line ended
  std::uint64_t bad_character = 0;       ///< a control or non-ASCII byte inside the line

  /// Lines rejected for any reason (garbage bytes not included).
  std::uint64_t rejected() const
  {
    return bad_checksum + malformed_checksum + too_long + truncated + bad_character;
  }
};

/// Splits a byte stream into checksum-verified "$...*hh" lines. Shared by NMEA and the DCX protocol.
/// A line ends at CR or LF; its length counts '$' through the checksum digits, not the terminator.
/// Buffering is bounded by max_length; after any rejection it resynchronises at the next '$'.
/// The checksum digits are accepted in either case (some receivers print lower case), and a doubled
/// start "$$GGA..." (ST Teseo) is one start: a '$' right after a '$' truncates nothing.
class LineSplitter
{
public:
  /// max_length: longest accepted line in characters ('$' to the last checksum digit).
  explicit LineSplitter(std::size_t max_length = 1024);

  /// Consumes size bytes; appends the body (between '$' and '*') of each verified line to bodies.
  void feed(const char* data, std::size_t size, std::vector<std::string>& bodies);
  /// Drops any partial line (e.g. after the port was reopened); counters are kept.
  void reset();

  const SplitterStats& stats() const { return stats_; }
  /// Bytes held for the line in progress (never more than max_length).
  std::size_t buffered() const { return line_.size(); }

private:
  enum class State { Hunting, InLine, Skipping };
  void endLine(std::vector<std::string>& bodies);

  std::size_t max_length_;
  State state_ = State::Hunting;
  std::string line_;  ///< the line in progress, without the leading '$'
  SplitterStats stats_;
};

/// GGA: fix data. quality 0 none, 1 GPS, 2 DGPS, 3 PPS, 4 RTK fixed, 5 RTK float, 6 dead reckoning,
/// 7 manual, 8 simulator, 9 SBAS. A no-fix GGA has quality 0 and (usually) empty position fields.
struct Gga
{
  std::string talker = "GP";
  std::optional<double> time;                ///< s since UTC midnight
  std::optional<double> latitude;            ///< deg, + north
  std::optional<double> longitude;           ///< deg, + east
  int quality = 0;                           ///< 0..9, see above
  std::optional<int> satellites;             ///< satellites used
  std::optional<double> hdop;                ///< horizontal dilution of precision (1)
  std::optional<double> altitude;            ///< m above mean sea level (the geoid)
  std::optional<double> geoid_separation;    ///< m, geoid above the WGS-84 ellipsoid
  std::optional<double> dgps_age;            ///< s since the last DGPS correction
  std::optional<int> station_id;             ///< DGPS reference station, 0..9999
};

/// Calendar date from RMC (ddmmyy; two-digit years 80..99 map to 19xx, 00..79 to 20xx).
struct Date
{
  int day = 1;
  int month = 1;
  int year = 2000;
  bool operator==(const Date& o) const { return day == o.day && month == o.month && year == o.year; }
};

/// RMC: recommended minimum data. 12 fields (NMEA < 2.3), 13 with mode, 14 with navigation status;
/// mode/nav_status are '\0' when the sentence does not carry them, so an encoder keeps the count.
struct Rmc
{
  std::string talker = "GP";
  std::optional<double> time;                ///< s since UTC midnight
  bool valid = false;                        ///< status A (true) / V (false)
  std::optional<double> latitude;            ///< deg, + north
  std::optional<double> longitude;           ///< deg, + east
  std::optional<double> speed;               ///< m/s over ground (sentence: knots)
  std::optional<double> course;              ///< deg true, clockwise from north
  std::optional<Date> date;
  std::optional<double> magnetic_variation;  ///< deg, + east
  char mode = '\0';                          ///< A, D, E, F, M, N, P, R, S; '\0' absent
  char nav_status = '\0';                    ///< S, C, U, V (NMEA 4.1); '\0' absent
};

/// VTG: course and speed over ground. Both speed fields are kept so re-encoding is exact.
struct Vtg
{
  std::string talker = "GP";
  std::optional<double> course_true;         ///< deg true
  std::optional<double> course_magnetic;     ///< deg magnetic
  std::optional<double> speed;               ///< m/s, from the knots field (N)
  std::optional<double> speed_kmh_field;     ///< m/s, from the km/h field (K)
  char mode = '\0';                          ///< NMEA >= 2.3 mode; '\0' absent (9-field form)
};

/// GST: pseudorange error statistics, all sigmas 1-sigma in metres.
struct Gst
{
  std::string talker = "GP";
  std::optional<double> time;                ///< s since UTC midnight
  std::optional<double> rms;                 ///< m, RMS of the pseudorange residuals
  std::optional<double> sigma_major;         ///< m, semi-major axis of the error ellipse
  std::optional<double> sigma_minor;         ///< m, semi-minor axis
  std::optional<double> orientation;         ///< deg from true north, of the semi-major axis, as printed (may be < 0)
  std::optional<double> sigma_latitude;      ///< m, north
  std::optional<double> sigma_longitude;     ///< m, east
  std::optional<double> sigma_altitude;      ///< m, up
};

/// One decoded sentence.
using Sentence = std::variant<Gga, Rmc, Vtg, Gst>;

/// True for the talkers decoded by default: GP, GN, GL, GA, GB, BD, GQ, GI.
bool isGnssTalker(const std::string& talker);

/// Parser settings.
struct ParserConfig
{
  /// Characters '$'..checksum. NMEA says 82 with CR LF; receivers exceed it (in test/data/nmea:
  /// SkyTraq's $PSTI 100, Unicore's $GYOACC 105) and proprietary sentences may be longer still.
  std::size_t max_line_length = 1024;
  bool accept_any_talker = false;  ///< decode GGA/RMC/VTG/GST from any talker, not only isGnssTalker()

  /// Throws ConfigError unless 16 <= max_line_length <= 8192.
  void validate() const;
};

/// Outcome of decoding one verified body.
enum class DecodeStatus
{
  Decoded,        ///< out holds the sentence
  Ignored,        ///< well-formed but not a type we decode (GSA, GSV, GLL, $P..., other talkers)
  BadAddress,     ///< the address field is empty or not upper-case letters and digits
  BadFieldCount,  ///< fewer fields than the type's standard count
  BadField        ///< a field the fix uses does not have the syntax or range of its type
};

/// Decodes one body (e.g. "GPGGA,093802,5213.1439,N,..."), checksum already verified. tolerated, if
/// given, is increased by the number of unused fields left empty because they were malformed.
DecodeStatus decodeBody(const std::string& body, const ParserConfig& config, Sentence& out,
                        std::uint64_t* tolerated = nullptr);

/// Counters of the whole parser: the splitter's plus the decoder's.
struct ParserStats
{
  SplitterStats lines;
  std::uint64_t decoded = 0;          ///< GGA/RMC/VTG/GST returned
  std::uint64_t ignored = 0;          ///< verified but skipped on purpose (not errors)
  std::uint64_t tolerated = 0;        ///< decoded sentences with a malformed unused field (not errors)
  std::uint64_t bad_address = 0;
  std::uint64_t bad_field_count = 0;
  std::uint64_t bad_field = 0;

  /// Every rejection (framing, checksum, decoding); ignored sentences and garbage bytes excluded.
  std::uint64_t errors() const { return lines.rejected() + bad_address + bad_field_count + bad_field; }
};

/// Streaming NMEA parser: the one ingestion point for a GPS byte stream.
class Parser
{
public:
  /// config must have passed validate().
  explicit Parser(const ParserConfig& config = ParserConfig());

  /// Consumes size bytes of any chunking; returns the sentences completed by them, in order.
  std::vector<Sentence> feed(const char* data, std::size_t size);
  std::vector<Sentence> feed(const std::string& bytes) { return feed(bytes.data(), bytes.size()); }
  /// Drops any partial line; counters are kept.
  void reset() { splitter_.reset(); }

  /// Counters so far (the splitter's included).
  ParserStats stats() const;
  /// Bytes held for the line in progress (bounded by max_line_length).
  std::size_t buffered() const { return splitter_.buffered(); }

private:
  ParserConfig config_;
  LineSplitter splitter_;
  ParserStats stats_;
  std::vector<std::string> bodies_;  ///< scratch, reused between calls
};

}  // namespace nmea
}  // namespace romeo

#endif  // ROMEO_CORE_NMEA_H
