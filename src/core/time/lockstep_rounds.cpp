#include "romeo/core/time/lockstep_rounds.h"

#include <algorithm>

#include "romeo/core/common/config_check.h"

namespace romeo
{

void LockstepRounds::checkManagers(const std::vector<std::string>& managers)
{
  if (managers.empty())
    throw ConfigError("managers", "must name at least one manager");
  std::set<std::string> seen;
  for (const std::string& m : managers)
    if (!seen.insert(m).second)
      throw ConfigError("managers", "names manager '" + m + "' twice");
}

LockstepRounds::LockstepRounds(std::vector<std::string> managers) : managers_(std::move(managers))
{
  checkManagers(managers_);
}

std::string LockstepRounds::report(const std::string& manager, double t, const std::vector<int>& ids)
{
  if (std::find(managers_.begin(), managers_.end(), manager) == managers_.end())
    return "manager '" + manager + "' reports to this fleet's clock but is not one of its managers";
  for (const int id : ids)
  {
    const auto it = owner_of_.find(id);
    if (it == owner_of_.end())
      owner_of_[id] = manager;
    else if (it->second != manager)
      return "robot id " + std::to_string(id) + " is a vehicle of manager '" + it->second + "' and of manager '" +
             manager + "'";
  }
  reported_[t].insert(manager);
  return "";
}

bool LockstepRounds::complete(double t) const
{
  const auto it = reported_.find(t);
  return it != reported_.end() && it->second.size() == managers_.size();
}

std::vector<std::string> LockstepRounds::missing(double t) const
{
  const auto it = reported_.find(t);
  std::vector<std::string> out;
  for (const std::string& m : managers_)
    if (it == reported_.end() || it->second.count(m) == 0)
      out.push_back(m);
  return out;
}

void LockstepRounds::drop(double t)
{
  reported_.erase(reported_.begin(), reported_.upper_bound(t));
}

}  // namespace romeo
