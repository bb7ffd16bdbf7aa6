#include "romeo/ros/common/manager_context.h"

#include <map>
#include <memory>
#include <mutex>
#include <string>

#include <ros/this_node.h>

namespace romeo
{

ManagerContext& managerContext()
{
  static std::mutex mutex;
  static std::map<std::string, std::unique_ptr<ManagerContext>> contexts;
  std::lock_guard<std::mutex> lock(mutex);
  std::unique_ptr<ManagerContext>& c = contexts[ros::this_node::getName()];
  if (!c)
    c = std::make_unique<ManagerContext>();
  return *c;
}

}  // namespace romeo
