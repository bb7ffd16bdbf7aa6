// Everything the example path follower (`rosrun romeo path_follower`, src/path_follower.cpp) is
// configured by, in one struct validated here: the pure pursuit, the laser safety stop, and its place in
// the lockstep (docs/fleets.md, "Guidance in the loop"). Times in seconds of simulated time unless said.
#ifndef ROMEO_CORE_GUIDANCE_PATH_FOLLOWER_CONFIG_H
#define ROMEO_CORE_GUIDANCE_PATH_FOLLOWER_CONFIG_H

#include <string>

#include "romeo/core/guidance/pure_pursuit.h"
#include "romeo/core/guidance/safety_stop.h"

namespace romeo
{

struct PathFollowerConfig
{
  PurePursuitConfig pursuit;
  SafetyStopConfig safety;   ///< its braking_deceleration is the pursuit's (one parameter)
  bool safety_stop = true;   ///< false: the laser is not looked at
  double period = 0.05;      ///< s between commands (the participant's period)
  double lag = 0.05;         ///< s the clock may run ahead of the last command
  double tf_timeout = 2.0;   ///< wall s to wait for map -> odom at an odom stamp before an ERROR and a stop
  double join_timeout = 60.0;  ///< wall s to wait for a path and for joining the lockstep
  std::string map_frame = "map";

  /// Throws ConfigError naming the parameter as the node reads it (e.g. "lookahead_min", "period").
  void validate() const;
};

}  // namespace romeo

#endif  // ROMEO_CORE_GUIDANCE_PATH_FOLLOWER_CONFIG_H
