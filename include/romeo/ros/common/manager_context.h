// The ManagerContext of the nodelet manager this code runs in. pluginlib constructs a nodelet with no
// arguments, so a nodelet cannot be handed what its manager shares; it looks the context up here, once,
// in onInit, and passes it by reference to what it builds. The context is keyed by the manager's node
// name (a roscpp process is one node, so one manager). Only nodelets and the processes hosting them
// (fleet_manager) call this; test/lint/check_tree.py keeps it that way.
#ifndef ROMEO_ROS_COMMON_MANAGER_CONTEXT_H
#define ROMEO_ROS_COMMON_MANAGER_CONTEXT_H

#include "romeo/core/common/manager_context.h"

namespace romeo
{

/// The context of this process's manager (created on first use; lives until the process ends).
ManagerContext& managerContext();

}  // namespace romeo

#endif  // ROMEO_ROS_COMMON_MANAGER_CONTEXT_H
