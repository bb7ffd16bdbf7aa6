// KVH DSP-3000 fibre-optic gyro serial protocol (RS-232, 38400 8N1, ~100 lines/s). ROS-free.
//
// Device -> host: one line per sample, "<value> <flag>\r\n", fixed width as the device prints it:
// the value right-aligned in 15 characters with 6 decimals, the flag right-aligned in 4, e.g.
// "       0.015733   1\r\n". The value is, by output mode, the rate (deg/s, the power-up default),
// the incremental angle since the previous sample (deg) or the integrated angle since the last
// zero (deg). Flag 1 = valid, 0 = fault (the value is then not to be used).
// Host -> device: single letters R (rate), A (incremental angle), P (integrated angle), Z (zero the
// integrated angle). Drivers send them tripled ("ZZZ" then "RRR", Clearpath's kvh driver), or once
// with a line feed and a NUL ("R\n\0", then "Z\n\0" outside mode R, MRPT's CGyroKVHDSP3000).
#ifndef ROMEO_CORE_DEVICES_DSP3000_DSP3000_H
#define ROMEO_CORE_DEVICES_DSP3000_DSP3000_H

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace romeo
{
namespace dsp3000
{

/// Bytes of one output line, "%15.6f%4d\r\n" (for the wire time behind an arrival stamp).
constexpr std::size_t kLineBytes = 21;

/// What the value of a line means.
enum class Mode
{
  Rate,              ///< deg/s
  IncrementalAngle,  ///< deg since the previous line
  IntegratedAngle    ///< deg since the last Z
};

/// Commands, by their wire letter.
enum class Command : char
{
  Rate = 'R',
  IncrementalAngle = 'A',
  IntegratedAngle = 'P',
  Zero = 'Z'
};

/// The output mode a mode command selects (Zero keeps the mode: returns `current`).
Mode modeAfter(Command command, Mode current);

/// One decoded line. The unit of value follows the device's mode, which the line does not carry.
struct Sample
{
  double value = 0.0;  ///< deg/s or deg, see Mode
  bool valid = false;  ///< flag 1
};

/// The line exactly as the device prints it: "%15.6f%4d\r\n". A value too large for 15 characters
/// widens the field (the parser does not depend on the width); a non-finite value is sent as
/// 0.000000 with flag 0.
std::string encodeLine(double value, bool valid);

/// The command tripled, e.g. "ZZZ".
std::string encodeCommand(Command command);

/// Rejections of LineParser.
struct LineStats
{
  std::uint64_t lines = 0;          ///< samples returned
  std::uint64_t empty_lines = 0;    ///< terminators with nothing between (CR LF makes none)
  std::uint64_t bad_syntax = 0;     ///< not "<spaces><decimal><spaces><0|1><spaces>"
  std::uint64_t too_long = 0;       ///< longer than max_length before the terminator
  std::uint64_t bad_character = 0;  ///< control or non-ASCII byte inside a line

  std::uint64_t errors() const { return bad_syntax + too_long + bad_character; }
};

/// Streaming parser of the device's output: the one ingestion point on the driver side.
/// A line ends at LF (a CR before it is dropped; a lone CR also ends a line). After any rejection
/// it resynchronises at the next terminator. Buffering is capped at max_length.
class LineParser
{
public:
  /// max_length: longest accepted line without its terminator (the device's is 19).
  explicit LineParser(std::size_t max_length = 40);

  /// Consumes size bytes of any chunking; returns the samples completed by them.
  std::vector<Sample> feed(const char* data, std::size_t size);
  std::vector<Sample> feed(const std::string& bytes) { return feed(bytes.data(), bytes.size()); }
  void reset();

  const LineStats& stats() const { return stats_; }
  std::size_t buffered() const { return line_.size(); }

private:
  void endLine(std::vector<Sample>& out);

  std::size_t max_length_;
  bool skipping_ = false;
  bool last_cr_ = false;  ///< the previous byte was CR (a CR LF pair may span two reads)
  std::string line_;
  LineStats stats_;
};

/// Decodes one line without its terminator; false if its syntax is wrong.
bool decodeLine(const std::string& line, Sample& sample);

/// Counters of CommandParser.
struct CommandStats
{
  std::uint64_t commands = 0;       ///< commands returned
  std::uint64_t garbage_bytes = 0;  ///< bytes that are not R, A, P, Z, space, CR, LF or NUL
};

/// Streaming parser of the host's commands (the emulator side). Each run of the same letter counts
/// as one command per three letters begun ("Z", "ZZ", "ZZZ" -> one Zero; "ZZZZ" -> two), so tripled
/// commands split across reads are seen once. Spaces, CR, LF and NUL separate runs and are ignored;
/// any other byte is counted as garbage and also ends a run. Keeps no buffer.
class CommandParser
{
public:
  /// Consumes size bytes; returns the commands they complete, in order.
  std::vector<Command> feed(const char* data, std::size_t size);
  std::vector<Command> feed(const std::string& bytes) { return feed(bytes.data(), bytes.size()); }

  const CommandStats& stats() const { return stats_; }

private:
  char run_letter_ = '\0';
  int run_length_ = 0;
  CommandStats stats_;
};

}  // namespace dsp3000
}  // namespace romeo

#endif  // ROMEO_CORE_DEVICES_DSP3000_DSP3000_H
