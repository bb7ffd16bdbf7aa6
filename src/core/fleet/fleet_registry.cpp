#include "romeo/core/fleet/fleet_registry.h"

#include <algorithm>
#include <cmath>

#include "romeo/core/vehicle/kinematics.h"

namespace romeo
{
FleetRegistry::~FleetRegistry() = default;

std::size_t FleetRegistry::Body::latestBefore(double limit, bool strict) const
{
  // Newest first: the sensors ask about the last few steps.
  for (std::size_t i = count; i > 0; --i)
  {
    const double t = at(i - 1).t;
    if (strict ? t < limit : t <= limit)
      return i - 1;
  }
  return 0;
}

int FleetRegistry::add(int owner, const Eigen::Vector3d& box_min, const Eigen::Vector3d& box_max, double padding)
{
  int h;
  {
    std::unique_lock<std::shared_mutex> lock(bodies_mutex_);
    h = next_++;
    auto body = std::make_unique<Body>();
    body->owner = owner;
    body->min = box_min;
    body->max = box_max;
    body->padding = padding;
    body->ring.resize(Body::kHistory);
    by_owner_[owner].push_back(body.get());
    insertOrdered(Entry{ h, owner, body.get(), nullptr });
    bodies_[h] = std::move(body);
  }
  invalidate([](double) { return false; });
  return h;
}

int FleetRegistry::addScripted(int owner, const Eigen::Vector3d& box_min, const Eigen::Vector3d& box_max,
                               bool cylinder, std::shared_ptr<const BodyScript> script, const std::string& name)
{
  int h;
  {
    std::unique_lock<std::shared_mutex> lock(bodies_mutex_);
    h = next_++;
    const Scripted& added = scripted_[h] = Scripted{ owner, box_min, box_max, cylinder, std::move(script), name };
    insertOrdered(Entry{ h, owner, nullptr, &added });
  }
  invalidate([](double) { return false; });
  return h;
}

std::string FleetRegistry::nameOf(int owner) const
{
  std::shared_lock<std::shared_mutex> lock(bodies_mutex_);
  for (const auto& kv : scripted_)
    if (kv.second.owner == owner)
      return kv.second.name;
  return "";
}

void FleetRegistry::scriptChanged(double t)
{
  invalidate([t](double T) { return T <= t; });
}

void FleetRegistry::insertOrdered(const Entry& e)
{
  // After every body of a lower or the same owner: handles only grow, so the newest comes last among its
  // owner's.
  ordered_.insert(std::upper_bound(ordered_.begin(), ordered_.end(), e.owner,
                                   [](int o, const Entry& x) { return o < x.owner; }),
                  e);
}

void FleetRegistry::eraseOrdered(int handle)
{
  ordered_.erase(std::find_if(ordered_.begin(), ordered_.end(), [&](const Entry& x) { return x.handle == handle; }));
}

void FleetRegistry::remove(int handle)
{
  {
    std::unique_lock<std::shared_mutex> lock(bodies_mutex_);
    if (scripted_.count(handle) != 0)
    {
      eraseOrdered(handle);
      scripted_.erase(handle);
      lock.unlock();
      invalidate([](double) { return false; });
      return;
    }
    auto it = bodies_.find(handle);
    if (it == bodies_.end())
      return;
    auto& same = by_owner_[it->second->owner];
    same.erase(std::remove(same.begin(), same.end(), it->second.get()), same.end());
    if (same.empty())
      by_owner_.erase(it->second->owner);
    eraseOrdered(handle);
    bodies_.erase(it);
  }
  invalidate([](double) { return false; });
}

void FleetRegistry::post(int handle, const BodyState& state)
{
  bool everything = false, evicted = false;
  double oldest = 0.0;
  {
    std::shared_lock<std::shared_mutex> lock(bodies_mutex_);
    auto it = bodies_.find(handle);
    if (it == bodies_.end())
      return;
    Body& b = *it->second;
    std::lock_guard<std::mutex> body_lock(b.mutex);
    if (b.count > 0 && state.t < b.at(b.count - 1).t)
      b.count = 0;  // time went backwards: a restarted simulation
    everything = b.count == 0;  // a body that had no state was left out of every snapshot
    if (b.count == b.ring.size())
    {
      b.head = (b.head + 1) & (Body::kHistory - 1);
      --b.count;
      evicted = true;
    }
    b.ring[(b.head + b.count) & (Body::kHistory - 1)] = state;
    ++b.count;
    oldest = b.at(0).t;
  }
  // A snapshot at T used this body's latest state before T: a new state earlier than T changes it, and
  // so does losing the oldest state when T is not after the new oldest. Both can happen in one post.
  const bool earlier = state.t < newest_snapshot_.load();
  const bool lost_oldest = evicted && oldest_snapshot_.load() <= oldest;
  if (everything)
    invalidate([](double) { return false; });
  else if (earlier || lost_oldest)
    invalidate([&](double T) { return (!earlier || T <= state.t) && (!lost_oldest || T > oldest); });
}

template <typename Keep>
void FleetRegistry::invalidate(Keep keep)
{
  std::lock_guard<std::shared_mutex> lock(snapshots_mutex_);
  ++generation_;
  snapshots_.erase(std::remove_if(snapshots_.begin(), snapshots_.end(),
                                  [&](const std::shared_ptr<const Snapshot>& s) { return !keep(s->t); }),
                   snapshots_.end());
  spanLocked();
}

void FleetRegistry::spanLocked() const
{
  double lo = 1e300, hi = -1e300;
  for (const auto& s : snapshots_)
  {
    lo = std::min(lo, s->t);
    hi = std::max(hi, s->t);
  }
  for (const double t : building_)
  {
    lo = std::min(lo, t);
    hi = std::max(hi, t);
  }
  newest_snapshot_.store(hi);
  oldest_snapshot_.store(lo);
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
  const std::shared_ptr<const Snapshot> snap = snapshotAt(t);
  std::vector<std::uint32_t> index;
  this->near(*snap, skip_owner, near, radius, index);
  std::vector<PlacedBox> out;
  out.reserve(index.size());
  for (const std::uint32_t i : index)
    out.push_back(snap->boxes[i]);
  return out;
}

std::vector<BodyTrack> FleetRegistry::tracksNear(double t, int skip_owner, const Eigen::Vector3d& near,
                                                 double radius) const
{
  TrackView view;
  tracksNear(t, skip_owner, near, radius, view);
  std::vector<BodyTrack> out;
  out.reserve(view.size());
  for (std::size_t i = 0; i < view.size(); ++i)
    out.push_back(view[i]);
  return out;
}

void FleetRegistry::tracksNear(double t, int skip_owner, const Eigen::Vector3d& near, double radius,
                               TrackView& out) const
{
  std::shared_ptr<const Snapshot> snap = snapshotAt(t);
  this->near(*snap, skip_owner, near, radius, out.index_);
  out.tracks_ = snap->tracks.data();
  out.snapshot_ = std::move(snap);
}

void TrackView::clear()
{
  index_.clear();
  tracks_ = nullptr;
  snapshot_.reset();
}

std::vector<OwnedState> FleetRegistry::statesAt(double t, const std::function<bool(int owner)>& include) const
{
  std::vector<OwnedState> out;
  std::shared_lock<std::shared_mutex> lock(bodies_mutex_);
  for (const auto& kv : bodies_)
  {
    const Body& b = *kv.second;
    if (!include(b.owner))
      continue;
    std::lock_guard<std::mutex> body_lock(b.mutex);
    if (b.count == 0)
      continue;
    const BodyState& s = b.at(b.latestBefore(t, false));
    if (s.t <= t)
      out.push_back(OwnedState{ b.owner, b.min, b.max, b.padding, s });
  }
  return out;
}

bool FleetRegistry::stateAt(int owner, double t, BodyState& out) const
{
  std::shared_lock<std::shared_mutex> lock(bodies_mutex_);
  const auto it = by_owner_.find(owner);
  if (it == by_owner_.end())
    return false;
  for (const Body* b : it->second)
  {
    std::lock_guard<std::mutex> body_lock(b->mutex);
    if (b->count == 0)
      continue;
    const BodyState& s = b->at(b->latestBefore(t, false));
    out = s;
    out.world_from_base = extrapolate(s, t);
    out.t = t;
    return true;
  }
  return false;
}

bool FleetRegistry::trackOf(int owner, double t, BodyTrack& out) const
{
  std::shared_lock<std::shared_mutex> lock(bodies_mutex_);
  const auto it = by_owner_.find(owner);
  if (it == by_owner_.end())
    return false;
  for (const Body* b : it->second)
  {
    std::lock_guard<std::mutex> body_lock(b->mutex);
    if (b->count == 0)
      continue;
    out.owner = b->owner;
    out.min = b->min;
    out.max = b->max;
    out.padding = b->padding;
    out.state = b->at(b->latestBefore(t, true));
    return true;
  }
  return false;
}

std::size_t FleetRegistry::size() const
{
  std::shared_lock<std::shared_mutex> lock(bodies_mutex_);
  return bodies_.size();
}

}  // namespace romeo
