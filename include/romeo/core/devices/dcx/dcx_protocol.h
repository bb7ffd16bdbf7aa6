// DCX motion-controller line protocol (our own; the real DCX is a PC bus card without a public serial
// protocol). NMEA-style ASCII: "$" body "*hh\r\n", hh = XOR of the body, upper-case hex; the framing
// and the parse-and-count loop are line_framing's. Full specification with examples: docs/protocols.md, "DCX line protocol".
//
//   host -> DCX  set-point:  $DCXSP,<seq>,<C|A>,<speed>,<steering>*hh
//   DCX -> host  feedback:   $DCXFB,<seq>,<time>,<speed>,<angle>,<curvature>,<traction>,<steer>,<status>*hh
//
// Units: speed m/s (+ forward), steering as curvature 1/m (C) or steering angle rad (A, + left),
// time s on the controller's clock, encoder counts signed integers, status 4 hex digits of bit flags.
#ifndef ROMEO_CORE_DEVICES_DCX_DCX_PROTOCOL_H
#define ROMEO_CORE_DEVICES_DCX_DCX_PROTOCOL_H

#include <cstddef>
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "romeo/core/devices/line_framing.h"

namespace romeo
{
namespace dcx
{

constexpr std::size_t kMaxLineLength = 128;  ///< '$'..checksum; the longest feedback line is ~105
constexpr double kMaxMagnitude = 1e9;        ///< encoders refuse real values at or beyond this

/// What the steering value of a set-point is.
enum class SteeringKind : char
{
  Curvature = 'C',  ///< 1/m, + left
  Angle = 'A'       ///< rad, + left (equivalent central front wheel)
};

/// A set-point from the host. Printed with 3 decimals (speed) and 5 (steering).
struct Setpoint
{
  std::uint32_t seq = 0;                      ///< increments per set-point, wraps; echoed in feedback
  double speed = 0.0;                         ///< m/s, + forward
  SteeringKind kind = SteeringKind::Curvature;
  double steering = 0.0;                      ///< 1/m or rad, by kind
};

/// Status bits of Feedback::status.
constexpr std::uint16_t kStatusEstop = 0x0001;          ///< emergency stop active: motors disabled
constexpr std::uint16_t kStatusWatchdog = 0x0002;       ///< no set-point within the timeout: speed ref 0
constexpr std::uint16_t kStatusTractionFault = 0x0004;  ///< traction drive or encoder fault
constexpr std::uint16_t kStatusSteeringFault = 0x0008;  ///< steering drive or encoder fault
constexpr std::uint16_t kStatusLimited = 0x0010;        ///< last set-point clamped to the limits
constexpr std::uint16_t kStatusRejected = 0x0020;       ///< last line received was not a valid set-point
constexpr std::uint16_t kStatusKnownMask = 0x003F;      ///< other bits are reserved, sent as 0

/// One feedback sample from the controller. Printed with 3 decimals (time), 4 (speed), 5 (angles).
struct Feedback
{
  std::uint32_t seq = 0;            ///< seq of the last set-point applied
  double time = 0.0;                ///< s, controller clock (monotonic since its start)
  double speed = 0.0;               ///< m/s measured, + forward
  double steering_angle = 0.0;      ///< rad measured, + left
  double curvature = 0.0;           ///< 1/m, tan(steering_angle) / wheelbase
  std::int64_t traction_count = 0;  ///< traction encoder, cumulative
  std::int32_t steering_count = 0;  ///< steering encoder, absolute
  std::uint16_t status = 0;         ///< kStatus* bits
};

/// One decoded line.
using Message = std::variant<Setpoint, Feedback>;

/// The set-point line, "\r\n" included; empty if a value is not finite or |value| >= kMaxMagnitude
/// (send nothing then).
std::string encodeSetpoint(const Setpoint& setpoint);
/// The feedback line; empty under the same condition.
std::string encodeFeedback(const Feedback& feedback);

/// Outcome of decoding one verified body: Decoded, Ignored (a well-formed sentence of another address
/// than DCXSP/DCXFB), BadFieldCount or BadField; never BadAddress.
using line_framing::DecodeStatus;

/// Decodes one checksum-verified body ("DCXSP,..." / "DCXFB,...").
DecodeStatus decodeBody(const std::string& body, Message& out);

/// Counters of Parser (bad_address stays 0).
using Stats = line_framing::FramedStats;

/// Streaming parser for either direction: the one ingestion point of a DCX byte stream.
class Parser
{
public:
  Parser();
  std::vector<Message> feed(const char* data, std::size_t size);
  std::vector<Message> feed(const std::string& bytes) { return feed(bytes.data(), bytes.size()); }
  void reset() { lines_.reset(); }

  Stats stats() const { return lines_.stats(); }
  std::size_t buffered() const { return lines_.buffered(); }

private:
  line_framing::FramedParser<Message> lines_;
};

}  // namespace dcx
}  // namespace romeo

#endif  // ROMEO_CORE_DEVICES_DCX_DCX_PROTOCOL_H
