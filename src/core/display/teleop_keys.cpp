#include "romeo/core/display/teleop_keys.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "romeo/core/common/config_check.h"

namespace romeo
{
namespace
{
constexpr char kEsc = 0x1b;
constexpr char kCtrlC = 0x03;  // arrives as a byte: the teleop reads the terminal with ISIG off
constexpr char kCtrlD = 0x04;

bool plainKey(char c, TeleopKey& key)
{
  switch (c)
  {
    case 'w': case 'W': key = TeleopKey::Faster; return true;
    case 's': case 'S': key = TeleopKey::Slower; return true;
    case 'a': case 'A': key = TeleopKey::Left; return true;
    case 'd': case 'D': key = TeleopKey::Right; return true;
    case 'x': case 'X': key = TeleopKey::Straight; return true;
    case ' ': key = TeleopKey::Stop; return true;
    case 'q': case 'Q': case kCtrlC: case kCtrlD: key = TeleopKey::Quit; return true;
    default: return false;
  }
}

bool arrowKey(char final_byte, TeleopKey& key)
{
  switch (final_byte)
  {
    case 'A': key = TeleopKey::Faster; return true;
    case 'B': key = TeleopKey::Slower; return true;
    case 'C': key = TeleopKey::Right; return true;
    case 'D': key = TeleopKey::Left; return true;
    default: return false;
  }
}

// One step up or down, on the grid of whole steps: 0.05 added seven times is not 0.35 in binary.
double stepped(double value, double step, int direction, double lo, double hi)
{
  const double next = (std::round(value / step) + direction) * step;
  return std::clamp(next, lo, hi);
}
}  // namespace

void TeleopConfig::validate() const
{
  requireFinite("min_speed", min_speed);
  requireFinite("max_speed", max_speed);
  if (min_speed > 0.0)
    throw ConfigError("min_speed", "must be <= 0 so that the teleop can stop");
  if (max_speed < 0.0)
    throw ConfigError("max_speed", "must be >= 0 so that the teleop can stop");
  if (!(max_speed > min_speed))
    throw ConfigError("max_speed", "must be greater than min_speed");
  requireNonNegative("max_curvature", max_curvature);
  requirePositive("speed_step", speed_step);
  requirePositive("curvature_step", curvature_step);
  requirePositive("rate", rate);
}

std::vector<TeleopKey> TeleopKeyDecoder::feed(const char* data, std::size_t size)
{
  std::vector<TeleopKey> keys;
  for (std::size_t i = 0; i < size; ++i)
  {
    const char c = data[i];
    TeleopKey key;
    switch (state_)
    {
      case State::Plain:
        if (c == kEsc)
          state_ = State::Escape;
        else if (plainKey(c, key))
          keys.push_back(key);
        break;
      case State::Escape:
        if (c == '[' || c == 'O')
          state_ = State::Sequence;
        else if (c == kEsc)
          state_ = State::Escape;  // a lone ESC press followed by another sequence
        else
        {
          // ESC + key (Alt+key in most terminals): take the key itself.
          state_ = State::Plain;
          if (plainKey(c, key))
            keys.push_back(key);
        }
        break;
      case State::Sequence:
        if (c >= 0x40 && c <= 0x7e)
        {
          state_ = State::Plain;
          if (arrowKey(c, key))
            keys.push_back(key);
        }
        break;
    }
  }
  return keys;
}

TeleopCommand applyKey(TeleopKey key, const TeleopCommand& command, const TeleopConfig& config)
{
  TeleopCommand next = command;
  const double k = config.max_curvature;
  switch (key)
  {
    case TeleopKey::Faster:
      next.speed = stepped(command.speed, config.speed_step, +1, config.min_speed, config.max_speed);
      break;
    case TeleopKey::Slower:
      next.speed = stepped(command.speed, config.speed_step, -1, config.min_speed, config.max_speed);
      break;
    case TeleopKey::Left:
      next.curvature = stepped(command.curvature, config.curvature_step, +1, -k, k);
      break;
    case TeleopKey::Right:
      next.curvature = stepped(command.curvature, config.curvature_step, -1, -k, k);
      break;
    case TeleopKey::Straight:
      next.curvature = 0.0;
      break;
    case TeleopKey::Stop:
      next.speed = 0.0;  // steering held, as the vehicle's watchdog does
      break;
    case TeleopKey::Quit:
      break;
  }
  return next;
}

std::string teleopHelp(const TeleopConfig& config, const std::string& topic)
{
  char buf[1024];
  std::snprintf(buf, sizeof buf,
                "romeo teleop: publishing romeo/DriveCommand on %s at %.0f Hz\r\n"
                "  w / Up      faster    (+%.2f m/s, up to %+.2f m/s)\r\n"
                "  s / Down    slower    (-%.2f m/s, down to %+.2f m/s)\r\n"
                "  a / Left    turn left (+%.3f 1/m, |curvature| <= %.3f 1/m)\r\n"
                "  d / Right   turn right\r\n"
                "  x           straight  (curvature 0)\r\n"
                "  space       stop      (speed 0, steering held)\r\n"
                "  q, Ctrl+C   quit\r\n",
                topic.c_str(), config.rate, config.speed_step, config.max_speed, config.speed_step,
                config.min_speed, config.curvature_step, config.max_curvature);
  return buf;
}

std::string teleopStatus(const TeleopCommand& command)
{
  char buf[160];
  const double c = command.curvature;
  // The radius is what a driver pictures; below 1e-3 1/m (a 1 km circle) call it straight.
  if (std::fabs(c) < 1e-3)
    std::snprintf(buf, sizeof buf, "speed %+.2f m/s   curvature %+.3f 1/m (straight)", command.speed, 0.0);
  else
    std::snprintf(buf, sizeof buf, "speed %+.2f m/s   curvature %+.3f 1/m (radius %.1f m %s)", command.speed, c,
                  1.0 / std::fabs(c), c > 0.0 ? "left" : "right");
  return buf;
}

}  // namespace romeo
