#include "romeo/ros/common/taken_over_service.h"

#include <map>
#include <mutex>

namespace romeo
{
namespace
{
std::mutex g_mutex;
std::map<std::string, std::weak_ptr<ros::ServiceServer>> g_servers;  // by resolved name
}  // namespace

void TakenOverService::shutDownHolder(const std::string& resolved)
{
  std::shared_ptr<ros::ServiceServer> old;
  {
    const std::lock_guard<std::mutex> lock(g_mutex);
    const auto it = g_servers.find(resolved);
    if (it != g_servers.end())
      old = it->second.lock();
  }
  if (old)
    old->shutdown();
}

void TakenOverService::hold(const std::string& resolved, const std::shared_ptr<ros::ServiceServer>& server)
{
  const std::lock_guard<std::mutex> lock(g_mutex);
  g_servers[resolved] = server;
}

}  // namespace romeo
