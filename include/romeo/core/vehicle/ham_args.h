// The original HAM's command line, `ROMEO_HAM_SIMULATOR [robot id] [x] [y] [orientation in degrees]`, parsed
// strictly: anything that is not exactly a number where a number belongs is an error.
#ifndef ROMEO_CORE_VEHICLE_HAM_ARGS_H
#define ROMEO_CORE_VEHICLE_HAM_ARGS_H

#include <string>
#include <vector>

namespace romeo
{

/// The parsed start-up of one simulated vehicle (seed frame).
struct HamArgs
{
  int robot_id = 0;
  double x = 0.0;                ///< m
  double y = 0.0;                ///< m
  double orientation_deg = 0.0;  ///< degrees from +Y, CCW
  std::vector<std::string> launch_args;  ///< extra `name:=value` arguments passed to roslaunch
  bool help = false;                     ///< -h / --help was given
};

/// Largest accepted robot id: namespaces and frames stay short and human-readable.
constexpr int kMaxRobotId = 9999;

/// Parses argv[1..]; throws std::invalid_argument with a one-line reason on any error.
HamArgs parseHamArgs(const std::vector<std::string>& args);

/// The usage text, with the program name.
std::string hamUsage(const std::string& program);

}  // namespace romeo

#endif  // ROMEO_CORE_VEHICLE_HAM_ARGS_H
