#include "romeo/core/fleet/fleet_registry.h"

#include <cmath>

#include "romeo/core/vehicle/kinematics.h"

namespace romeo
{
namespace
{
constexpr std::size_t kHistory = 128;  // steps kept per body: more than the clock's consumer lag
}  // namespace

FleetRegistry& FleetRegistry::instance()
{
  static FleetRegistry registry;
  return registry;
}

int FleetRegistry::add(int owner, const Eigen::Vector3d& box_min, const Eigen::Vector3d& box_max)
{
  std::lock_guard<std::mutex> lock(mutex_);
  const int h = next_++;
  bodies_[h] = Body{ owner, box_min, box_max, {} };
  return h;
}

void FleetRegistry::remove(int handle)
{
  std::lock_guard<std::mutex> lock(mutex_);
  bodies_.erase(handle);
}

void FleetRegistry::post(int handle, const BodyState& state)
{
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = bodies_.find(handle);
  if (it == bodies_.end())
    return;
  std::deque<BodyState>& h = it->second.history;
  if (!h.empty() && state.t < h.back().t)
    h.clear();  // time went backwards: a restarted simulation
  h.push_back(state);
  while (h.size() > kHistory)
    h.pop_front();
}

Eigen::Isometry3d extrapolate(const BodyState& s, double t)
{
  const double dt = t - s.t;
  if (dt == 0.0)
    return s.world_from_base;
  // Planar arc in the body's own frame: chord along the mid-arc heading, as the kinematic model moves.
  const double ds = s.speed * dt, dtheta = s.yaw_rate * dt;
  const HamPose p = advanceArc(HamPose{ 0.0, 0.0, hamThetaFromRep103(0.0) }, ds, dtheta);
  Eigen::Isometry3d delta = Eigen::Isometry3d::Identity();
  delta.translate(Eigen::Vector3d(p.x, p.y, 0.0));
  delta.rotate(Eigen::AngleAxisd(dtheta, Eigen::Vector3d::UnitZ()));
  return s.world_from_base * delta;
}

std::vector<PlacedBox> FleetRegistry::bodiesAt(double t, int skip_owner, const Eigen::Vector3d& near,
                                               double radius) const
{
  std::vector<PlacedBox> out;
  std::lock_guard<std::mutex> lock(mutex_);
  for (const auto& kv : bodies_)
  {
    const Body& b = kv.second;
    if (b.owner == skip_owner || b.history.empty())
      continue;
    // Latest state strictly before t (or the oldest one, if all are newer).
    auto it = b.history.end();
    while (it != b.history.begin() && std::prev(it)->t >= t)
      --it;
    const BodyState& s = (it == b.history.begin()) ? b.history.front() : *std::prev(it);
    PlacedBox box;
    box.world_from_body = extrapolate(s, t);
    box.min = b.min;
    box.max = b.max;
    box.owner = b.owner;
    const Eigen::Vector3d centre = box.world_from_body * (0.5 * (b.min + b.max));
    if ((centre - near).norm() > radius + 0.5 * (b.max - b.min).norm())
      continue;
    out.push_back(box);
  }
  return out;
}

bool FleetRegistry::stateAt(int owner, double t, BodyState& out) const
{
  std::lock_guard<std::mutex> lock(mutex_);
  for (const auto& kv : bodies_)
  {
    const Body& b = kv.second;
    if (b.owner != owner || b.history.empty())
      continue;
    auto it = b.history.end();
    while (it != b.history.begin() && std::prev(it)->t > t)
      --it;
    const BodyState& s = (it == b.history.begin()) ? b.history.front() : *std::prev(it);
    out = s;
    out.world_from_base = extrapolate(s, t);
    out.t = t;
    return true;
  }
  return false;
}

std::size_t FleetRegistry::size() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return bodies_.size();
}

}  // namespace romeo
