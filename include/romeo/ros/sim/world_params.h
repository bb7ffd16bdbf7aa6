// The world every caster of a manager shares: parameters `world` (OctoMap file) and `unknown_space`.
#ifndef ROMEO_ROS_SIM_WORLD_PARAMS_H
#define ROMEO_ROS_SIM_WORLD_PARAMS_H

#include <ros/node_handle.h>

#include "romeo/core/world/world.h"

namespace romeo
{

/// Reads `world` (path, required) and `unknown_space` (free | occupied, default free); validates.
WorldConfig readWorldConfig(const ros::NodeHandle& private_nh);

}  // namespace romeo

#endif  // ROMEO_ROS_SIM_WORLD_PARAMS_H
