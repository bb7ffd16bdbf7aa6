// The original HAM's `ROMEO_HAM_SIMULATOR [robot id] [x] [y] [orientation in degrees]`: checks the command line
// before anything starts, then becomes `roslaunch romeo sim.launch` with those values, so Ctrl+C
// (SIGINT) reaches roslaunch, which stops every process it started.
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "romeo/core/vehicle/ham_args.h"

namespace
{
std::string exact(double v)
{
  std::ostringstream os;
  os.precision(17);
  os << v;
  return os.str();
}
}  // namespace

int main(int argc, char** argv)
{
  const std::string program = "ham_simulator";
  romeo::HamArgs args;
  try
  {
    args = romeo::parseHamArgs(std::vector<std::string>(argv + 1, argv + argc));
  }
  catch (const std::invalid_argument& e)
  {
    std::cerr << program << ": " << e.what() << "\n" << romeo::hamUsage(program);
    return 2;
  }
  if (args.help)
  {
    std::cout << romeo::hamUsage(program);
    return 0;
  }

  // Short SIGINT/SIGTERM escalation keeps Ctrl+C within a few seconds even if a node hangs.
  std::vector<std::string> cmd = { "roslaunch",
                                   "--sigint-timeout=2",
                                   "--sigterm-timeout=1",
                                   "romeo",
                                   "sim.launch",
                                   "robot_id:=" + std::to_string(args.robot_id),
                                   "x:=" + exact(args.x),
                                   "y:=" + exact(args.y),
                                   "orientation_deg:=" + exact(args.orientation_deg) };
  cmd.insert(cmd.end(), args.launch_args.begin(), args.launch_args.end());
  std::vector<char*> cargv;
  for (std::string& s : cmd)
    cargv.push_back(&s[0]);
  cargv.push_back(nullptr);
  execvp(cargv[0], cargv.data());
  std::cerr << program << ": cannot run roslaunch: " << std::strerror(errno) << "\n";
  return 127;
}
