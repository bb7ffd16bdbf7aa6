#include "romeo/core/vehicle/ham_args.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace romeo
{
namespace
{

double parseNumber(const std::string& name, const std::string& text)
{
  // strtod accepts "nan", "inf" and leading blanks: all three are mistakes on this command line.
  if (text.empty() || std::isspace(static_cast<unsigned char>(text.front())))
    throw std::invalid_argument(name + " must be a number (got '" + text + "')");
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(value))
    throw std::invalid_argument(name + " must be a finite number (got '" + text + "')");
  return value;
}

int parseRobotId(const std::string& text)
{
  if (text.empty() || text.size() > 4 || text.find_first_not_of("0123456789") != std::string::npos)
    throw std::invalid_argument("robot id must be an integer from 0 to " + std::to_string(kMaxRobotId) +
                                " (got '" + text + "')");
  return std::stoi(text);
}

}  // namespace

HamArgs parseHamArgs(const std::vector<std::string>& args)
{
  HamArgs out;
  std::vector<std::string> positional;
  for (const std::string& a : args)
  {
    if (a == "-h" || a == "--help")
      out.help = true;
    else if (a.find(":=") != std::string::npos && a.find(":=") > 0)
      out.launch_args.push_back(a);
    else
      positional.push_back(a);
  }
  if (out.help)
    return out;
  if (positional.size() != 4)
    throw std::invalid_argument("expected 4 arguments (robot id, x, y, orientation), got " +
                                std::to_string(positional.size()));
  out.robot_id = parseRobotId(positional[0]);
  out.x = parseNumber("x", positional[1]);
  out.y = parseNumber("y", positional[2]);
  out.orientation_deg = parseNumber("orientation", positional[3]);
  for (const std::string& la : out.launch_args)
  {
    const std::string key = la.substr(0, la.find(":="));
    if (key == "robot_id" || key == "x" || key == "y" || key == "orientation_deg")
      throw std::invalid_argument("'" + key + "' is set by the positional arguments, not by " + la);
  }
  return out;
}

std::string hamUsage(const std::string& program)
{
  return "usage: " + program +
         " <robot id> <x> <y> <orientation in degrees> [name:=value ...]\n"
         "  Starts simulated ROMEO-4R number <robot id> (0.." +
         std::to_string(kMaxRobotId) +
         ", namespace romeo<id>) at (x, y) metres in the world\n"
         "  frame `map`, heading <orientation> degrees counter-clockwise from +Y (the original HAM's convention;\n"
         "  REP-103 yaw = orientation + 90). Extra name:=value pairs go to `roslaunch romeo sim.launch`\n"
         "  (e.g. world:=/path/to/world.bt). Ctrl+C stops everything it started.\n";
}

}  // namespace romeo
