#include "romeo/core/fleet/remote_bodies.h"

namespace romeo
{

RemoteBodies::~RemoteBodies()
{
  clear();
}

void RemoteBodies::clear()
{
  for (const auto& r : remote_)
    fleet_.remove(r.second.handle);
  remote_.clear();
}

void RemoteBodies::take(const std::vector<OwnedState>& states)
{
  for (const OwnedState& s : states)
  {
    auto it = remote_.find(s.owner);
    if (it == remote_.end())
    {
      it = remote_.emplace(s.owner, Remote{ fleet_.add(s.owner, s.min, s.max, s.padding), s.state.t }).first;
      fleet_.post(it->second.handle, s.state);
      continue;
    }
    // A vehicle that has not stepped since its last report: its state is in already.
    if (s.state.t <= it->second.last_t)
      continue;
    fleet_.post(it->second.handle, s.state);
    it->second.last_t = s.state.t;
  }
}

}  // namespace romeo
