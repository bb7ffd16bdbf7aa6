// startComponent for a nodelet of the simulation that a reset rebuilds (docs/topics.md#run-time-control):
// it registers with its manager's ResetHooks how to build the component anew. Hardware nodelets do not
// (test/lint/check_tree.py keeps the simulation's context out of them).
#ifndef ROMEO_NODELETS_START_RESETTABLE_H
#define ROMEO_NODELETS_START_RESETTABLE_H

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>

#include "romeo/core/common/manager_context.h"
#include "romeo/nodelets/start_component.h"
#include "romeo/ros/common/params.h"

namespace romeo
{

/// A nodelet's place in its manager's ResetHooks, for as long as it lives (declare it after the component:
/// it goes first, and a reset running then finishes before the component goes).
class ResetRegistration
{
public:
  ResetRegistration() = default;
  ResetRegistration(ResetHooks& hooks, int id) : hooks_(&hooks), id_(id) {}
  ResetRegistration(ResetRegistration&& o) noexcept : hooks_(o.hooks_), id_(o.id_) { o.hooks_ = nullptr; }
  ResetRegistration& operator=(ResetRegistration&& o) noexcept
  {
    std::swap(hooks_, o.hooks_);
    std::swap(id_, o.id_);
    return *this;
  }
  ~ResetRegistration()
  {
    if (hooks_)
      hooks_->remove(id_);
  }

private:
  ResetHooks* hooks_ = nullptr;
  int id_ = -1;
};

/// startComponent, and registers with the manager's ResetHooks how a reset of the simulation builds the
/// component anew: by the same make(), with the parameter `seed` answered by the reset's seed when it gives
/// one, so that the new run is the run a launch with that seed starts. The new component is built while the
/// old one still runs, then replaces it: its topics stay advertised and subscribed across the swap (roscpp
/// keeps a publication while any handle to it lives), so no subscriber reconnects and nothing is lost.
template <typename T, typename Make>
ResetRegistration startResettable(const std::string& name, std::unique_ptr<T>& out, ManagerContext& context, Make make)
{
  startComponent(name, out, make);
  return ResetRegistration(context.resets, context.resets.add(name, [name, &out, make](const std::optional<std::uint64_t>& seed) {
    std::unique_ptr<T> fresh;
    {
      ParamBatch batch(name);
      if (seed)
        batch.set("seed", XmlRpc::XmlRpcValue(static_cast<int>(*seed)));
      fresh = make();
    }
    out.swap(fresh);
    fresh.reset();
  }));
}

}  // namespace romeo

#endif  // ROMEO_NODELETS_START_RESETTABLE_H
