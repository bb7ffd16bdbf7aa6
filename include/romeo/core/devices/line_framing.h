// Line framing shared by the ASCII line protocols (NMEA 0183, the DCX line, the sonar ring): the XOR
// checksum and its two hex digits, the "$" body "*hh\r\n" frame, cutting a byte stream into lines, and
// the streaming parse-and-count loop of a "$...*hh" protocol. ROS-free, std only.
//
// One rule, one place: a protocol says which byte starts its lines, how long they may be and which
// hex case it accepts; what a checksum is, how a line ends and what gets counted is decided here.
#ifndef ROMEO_CORE_DEVICES_LINE_FRAMING_H
#define ROMEO_CORE_DEVICES_LINE_FRAMING_H

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace romeo
{
namespace line_framing
{

/// XOR of size bytes from data.
std::uint8_t checksum(const char* data, std::size_t size);
/// XOR of the bytes of body (for NMEA and DCX: the text between '$' and '*').
inline std::uint8_t checksum(const std::string& body) { return checksum(body.data(), body.size()); }

/// Which hex digits a reader accepts. Writers always print upper case.
enum class HexCase
{
  Upper,  ///< 0-9 A-F only (our own formats, where strictness catches more corruption)
  Any     ///< 0-9 A-F a-f (NMEA: some receivers print lower case)
};

/// Value 0..15 of one hex digit; -1 if c is not one in the accepted case.
int hexDigit(char c, HexCase accept);
/// Value 0..255 of the two hex digits hi lo; -1 if either is not a digit in the accepted case.
int hexByte(char hi, char lo, HexCase accept);
/// Appends value as two upper-case hex digits ("0A", "FF").
void appendHex(std::string& out, std::uint8_t value);

/// payload + "*HH" + terminator, HH the checksum of every byte of payload.
std::string withChecksum(std::string payload, const char* terminator);
/// "$" + body + "*HH\r\n" with HH the checksum of body.
std::string frame(const std::string& body);

/// Verdict on the "*hh" that ends a line.
enum class Check
{
  Ok,           ///< "*hh" present and equal to the checksum of what precedes the '*'
  Malformed,    ///< shorter than 3, no '*' three from the end, or not two hex digits after it
  BadChecksum   ///< well-formed "*hh" that does not match
};
/// Checks that line ends "*hh" with hh the checksum of line's first size() - 3 bytes.
Check checkTail(const std::string& line, HexCase accept);

/// How a line is recognised in the byte stream.
struct CutterConfig
{
  char start = '$';               ///< the byte that starts every line
  bool keep_start = false;        ///< the start byte belongs to the line ('S' of the sonar) or only marks it ('$')
  std::size_t max_length = 1024;  ///< longest line, start byte included, terminator excluded
  bool reject_control = true;     ///< a byte outside 0x20..0x7E inside a line rejects it (bad_character)
};

/// Rejections of LineCutter, each counting one line except garbage_bytes.
struct CutterStats
{
  std::uint64_t garbage_bytes = 0;  ///< bytes outside any line (CR, LF between lines not counted)
  std::uint64_t too_long = 0;       ///< longer than max_length
  std::uint64_t truncated = 0;      ///< a new start byte arrived inside a line
  std::uint64_t bad_character = 0;  ///< a control or non-ASCII byte inside the line (reject_control)
};

/// Cuts a byte stream into lines: a line runs from the start byte to CR or LF. Buffering is bounded by
/// max_length; after any rejection it resynchronises at the next start byte. A start byte inside a
/// line truncates it unless nothing of the line is held yet: "$$GGA..." (ST Teseo prints it so) is
/// one start, while with keep_start the start is held, so "SS..." truncates the first line.
class LineCutter
{
public:
  explicit LineCutter(const CutterConfig& config = CutterConfig());

  /// Consumes bytes from data until a line ends (advancing data and size past its terminator) and
  /// returns true with the line in line(); false once every byte is consumed (a partial line is kept).
  bool next(const char*& data, std::size_t& size);
  /// The line the last next() returned true for (without the start byte unless keep_start).
  std::string& line() { return line_; }
  /// Drops any partial line (e.g. after the port was reopened); counters are kept.
  void reset();

  const CutterStats& stats() const { return stats_; }
  /// Bytes held for the line in progress (never more than max_length).
  std::size_t buffered() const { return line_.size(); }

private:
  enum class State { Hunting, InLine, Skipping, Done };

  CutterConfig config_;
  State state_ = State::Hunting;
  std::string line_;
  CutterStats stats_;
};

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
  /// Lines rejected for their checksum field (bad or malformed): what diagnostics call checksum errors.
  std::uint64_t checksumErrors() const { return bad_checksum + malformed_checksum; }
};

/// Splits a byte stream into checksum-verified "$...*hh" lines (NMEA, DCX). A line ends at CR or LF;
/// its length counts '$' through the checksum digits, not the terminator. The checksum digits are
/// accepted in either case (some receivers print lower case).
class LineSplitter
{
public:
  /// max_length: longest accepted line in characters ('$' to the last checksum digit).
  explicit LineSplitter(std::size_t max_length = 1024);

  /// Consumes size bytes; appends the body (between '$' and '*') of each verified line to bodies.
  void feed(const char* data, std::size_t size, std::vector<std::string>& bodies);
  /// Drops any partial line; counters are kept.
  void reset() { cutter_.reset(); }

  SplitterStats stats() const;
  /// Bytes held for the line in progress (never more than max_length).
  std::size_t buffered() const { return cutter_.buffered(); }

private:
  LineCutter cutter_;
  std::uint64_t lines_ = 0, bad_checksum_ = 0, malformed_checksum_ = 0;
};

/// Outcome of decoding one verified body of a "$...*hh" protocol.
enum class DecodeStatus
{
  Decoded,        ///< the body gave a message
  Ignored,        ///< well-formed but not a sentence the protocol decodes (not an error)
  BadAddress,     ///< the address field is not one the protocol's syntax allows
  BadFieldCount,  ///< fewer (or other) fields than the sentence's count
  BadField        ///< a field does not have the syntax or range of its type
};

/// Counters of a FramedParser: the splitter's and one per DecodeStatus.
struct FramedStats
{
  SplitterStats lines;
  std::uint64_t decoded = 0;
  std::uint64_t ignored = 0;          ///< verified but skipped on purpose (not errors)
  std::uint64_t bad_address = 0;
  std::uint64_t bad_field_count = 0;
  std::uint64_t bad_field = 0;

  /// Every rejection (framing, checksum, decoding); ignored sentences and garbage bytes excluded.
  std::uint64_t errors() const { return lines.rejected() + bad_address + bad_field_count + bad_field; }
  /// Every rejection that is not a checksum error (what diagnostics call malformed).
  std::uint64_t malformed() const { return errors() - lines.checksumErrors(); }
  void count(DecodeStatus status);
};

/// The streaming parse-and-count loop of a "$...*hh" protocol: bytes of any chunking in, the decoded
/// messages out, every line counted once in Stats (FramedStats or a struct derived from it).
template <typename Message, typename Stats = FramedStats>
class FramedParser
{
public:
  explicit FramedParser(std::size_t max_length) : splitter_(max_length) {}

  /// Consumes size bytes; decode(const std::string& body, Message& out) -> DecodeStatus is called on
  /// each verified body, in order. Returns the messages decoded.
  template <typename Decode>
  std::vector<Message> feed(const char* data, std::size_t size, Decode&& decode)
  {
    std::vector<Message> out;
    bodies_.clear();
    splitter_.feed(data, size, bodies_);
    for (const std::string& body : bodies_)
    {
      Message m;
      const DecodeStatus status = decode(body, m);
      stats_.count(status);
      if (status == DecodeStatus::Decoded)
        out.push_back(std::move(m));
    }
    return out;
  }
  /// Drops any partial line; counters are kept.
  void reset() { splitter_.reset(); }

  /// Counters so far, the splitter's included.
  Stats stats() const
  {
    Stats s = stats_;
    s.lines = splitter_.stats();
    return s;
  }
  /// The decoder's counters, for a protocol's own (e.g. NMEA's tolerated) during decode.
  Stats& counts() { return stats_; }
  /// Bytes held for the line in progress.
  std::size_t buffered() const { return splitter_.buffered(); }

private:
  LineSplitter splitter_;
  Stats stats_;
  std::vector<std::string> bodies_;  ///< scratch, reused between calls
};

}  // namespace line_framing
}  // namespace romeo

#endif  // ROMEO_CORE_DEVICES_LINE_FRAMING_H
