// Keyboard teleoperation, ROS-free: terminal bytes -> keys -> a drive command within the vehicle's
// limits, and the text the teleop shows. Speeds in m/s (+ forward), curvatures in 1/m (+ left).
#ifndef ROMEO_CORE_DISPLAY_TELEOP_KEYS_H
#define ROMEO_CORE_DISPLAY_TELEOP_KEYS_H

#include <string>
#include <vector>

namespace romeo
{

/// Limits and steps of the teleop. The limits come from the vehicle (VehicleConfig) when known.
struct TeleopConfig
{
  double min_speed = -1.0;       ///< m/s, lowest speed reference (reverse)
  double max_speed = 5.0;        ///< m/s
  double max_curvature = 0.35;   ///< 1/m, |curvature| limit (tan(max_steering_angle) / wheelbase)
  double speed_step = 0.5;       ///< m/s per key press
  double curvature_step = 0.05;  ///< 1/m per key press
  double rate = 10.0;            ///< Hz at which the command is published

  /// Throws ConfigError naming the offending parameter (min_speed <= 0 <= max_speed is required, so
  /// that stopping is always within the limits).
  void validate() const;
};

/// What a key asks for.
enum class TeleopKey
{
  Faster,    ///< w, Up
  Slower,    ///< s, Down
  Left,      ///< a, Left
  Right,     ///< d, Right
  Straight,  ///< x: curvature 0
  Stop,      ///< space: speed 0, steering held
  Quit       ///< q, Ctrl+C, Ctrl+D
};

/// Turns the bytes read from a terminal in raw mode into keys. Arrow keys arrive as escape sequences
/// (ESC [ A or ESC O A) that may be split across reads; other sequences and unknown bytes are dropped.
class TeleopKeyDecoder
{
public:
  /// Feeds bytes; returns the keys they complete, in order.
  std::vector<TeleopKey> feed(const char* data, std::size_t size);

private:
  enum class State
  {
    Plain,
    Escape,    ///< after ESC
    Sequence   ///< after ESC [ or ESC O: parameters until a final byte (0x40..0x7e)
  };
  State state_ = State::Plain;
};

/// The command the teleop publishes.
struct TeleopCommand
{
  double speed = 0.0;      ///< m/s
  double curvature = 0.0;  ///< 1/m
};

/// The command after one key (Quit leaves it unchanged). Steps land on whole multiples of the step
/// (no drift from repeated additions) and are clamped to the limits.
TeleopCommand applyKey(TeleopKey key, const TeleopCommand& command, const TeleopConfig& config);

/// The key help shown when the teleop starts, with the limits; lines end in "\r\n".
std::string teleopHelp(const TeleopConfig& config, const std::string& topic);

/// One status line (no line end), e.g. "speed +1.50 m/s   curvature +0.100 1/m (radius 10.0 m left)".
std::string teleopStatus(const TeleopCommand& command);

}  // namespace romeo

#endif  // ROMEO_CORE_DISPLAY_TELEOP_KEYS_H
