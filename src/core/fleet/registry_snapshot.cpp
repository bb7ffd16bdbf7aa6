// FleetRegistry's snapshots: every body placed at one time and binned, built once per time (the first
// question at it builds, later ones read it), and the look-up of the bodies near a point in them.
#include "romeo/core/fleet/fleet_registry.h"

#include <algorithm>
#include <cmath>

namespace romeo
{
namespace
{
constexpr std::size_t kSnapshots = 32;  // times kept placed: the sensors' epochs within the lag, and the
                                        // collision checks' step times among them
constexpr double kCell = 16.0;         // m, grid cell of a snapshot
constexpr std::size_t kSpare = 4;      // dropped snapshots kept for their memory

std::int64_t cellKey(std::int64_t ix, std::int64_t iy)
{
  // In unsigned arithmetic: shifting a negative index is undefined (C++17); the bits are the same.
  return static_cast<std::int64_t>((static_cast<std::uint64_t>(ix) << 32) ^
                                   (static_cast<std::uint64_t>(iy) & 0xffffffffULL));
}

std::int64_t cellOf(double v)
{
  return static_cast<std::int64_t>(std::floor(v / kCell));
}

// Fibonacci hashing of a cell key onto 2^(64 - shift) buckets.
std::uint64_t bucketOf(std::int64_t key, unsigned shift)
{
  return (static_cast<std::uint64_t>(key) * 0x9E3779B97F4A7C15ULL) >> shift;
}
}  // namespace

void FleetRegistry::build(double t, Snapshot& snap) const
{
  snap.t = t;
  snap.boxes.clear();
  snap.tracks.clear();
  snap.bodies.clear();
  snap.max_reach = 0.0;
  std::shared_lock<std::shared_mutex> lock(bodies_mutex_);
  const std::size_t n = ordered_.size();
  snap.boxes.reserve(n);
  snap.tracks.reserve(n);
  snap.bodies.reserve(n);
  // In robot-id order (then the order added): the same whichever manager added which body, so that a
  // fleet split over managers places its bodies as one manager does. Vehicles and scripted bodies in one
  // order, kept as they are added and removed (no sort per snapshot).
  for (const Entry& entry : ordered_)
  {
    PlacedBox box;
    BodyTrack track;
    track.owner = entry.owner;
    if (entry.body)
    {
      const Body& b = *entry.body;
      {
        std::lock_guard<std::mutex> body_lock(b.mutex);
        if (b.count == 0)
          continue;
        // Latest state strictly before t (or the oldest one, if all are newer).
        track.state = b.at(b.latestBefore(t, true));
      }
      box.world_from_body = extrapolate(track.state, t);
      track.min = b.min;
      track.max = b.max;
      track.padding = b.padding;
    }
    else
    {
      // A scripted body is where its script says at t itself; its track carries the script for the
      // times around t.
      const Scripted& sb = *entry.scripted;
      const ScriptedPose pose = sb.script->at(t);
      box.world_from_body = pose.world_from_body;
      track.state.t = t;
      track.state.world_from_base = pose.world_from_body;
      track.state.speed = pose.velocity.norm();
      track.state.yaw_rate = pose.yaw_rate;
      track.min = sb.min;
      track.max = sb.max;
      track.cylinder = box.cylinder = sb.cylinder;
      track.script = sb.script;
    }
    box.min = track.min;
    box.max = track.max;
    box.owner = entry.owner;
    const Eigen::Vector3d centre = box.world_from_body * (0.5 * (box.min + box.max));
    const double reach = 0.5 * (box.max - box.min).norm();
    snap.bodies.push_back(Reach{ centre, reach, entry.owner, static_cast<std::uint32_t>(snap.boxes.size()) });
    snap.boxes.push_back(box);
    snap.tracks.push_back(std::move(track));
    snap.max_reach = std::max(snap.max_reach, reach);
    if (!centre.allFinite())
      snap.max_reach = 1e300;  // cannot be binned: every query looks at every box
  }
  lock.unlock();

  // Bin by cell, in buckets: a counting sort, no map and no allocation once the vectors have grown.
  const std::size_t m = snap.bodies.size();
  unsigned bits = 3;
  while ((std::size_t(1) << bits) < 2 * m)
    ++bits;
  const std::size_t buckets = std::size_t(1) << bits;
  snap.shift = 64 - bits;
  snap.start.assign(buckets + 1, 0);
  snap.bucket_of.resize(m);
  for (std::size_t i = 0; i < m; ++i)
  {
    const Eigen::Vector3d& c = snap.bodies[i].centre;
    snap.bucket_of[i] = c.allFinite() ? static_cast<std::uint32_t>(
                                            bucketOf(cellKey(cellOf(c.x()), cellOf(c.y())), snap.shift)) :
                                        static_cast<std::uint32_t>(buckets);  // not binned
    if (snap.bucket_of[i] < buckets)
      ++snap.start[snap.bucket_of[i] + 1];
  }
  for (std::size_t b = 0; b < buckets; ++b)
    snap.start[b + 1] += snap.start[b];
  snap.binned.resize(snap.start[buckets]);
  // start[b] advances to the end of bucket b while filling; shifted back afterwards.
  for (std::size_t i = 0; i < m; ++i)
    if (snap.bucket_of[i] < buckets)
      snap.binned[snap.start[snap.bucket_of[i]]++] = snap.bodies[i];
  for (std::size_t b = buckets; b > 0; --b)
    snap.start[b] = snap.start[b - 1];
  snap.start[0] = 0;
}

std::shared_ptr<const FleetRegistry::Snapshot> FleetRegistry::snapshotAt(double t) const
{
  std::uint64_t generation;
  std::shared_ptr<Snapshot> snap;
  {
    // Newest first: the collision checks ask about the present, the sensors about the last few epochs.
    std::shared_lock<std::shared_mutex> lock(snapshots_mutex_);
    for (auto s = snapshots_.rbegin(); s != snapshots_.rend(); ++s)
      if ((*s)->t == t)
        return *s;
  }
  {
    std::unique_lock<std::shared_mutex> lock(snapshots_mutex_);
    for (;;)
    {
      // Built meanwhile?
      for (auto s = snapshots_.rbegin(); s != snapshots_.rend(); ++s)
        if ((*s)->t == t)
          return *s;
      // Being built by another thread: wait for it rather than build it twice (it is in the cache then,
      // unless a post made it stale; then this one builds its own).
      if (std::find(building_.begin(), building_.end(), t) == building_.end())
        break;
      built_.wait(lock);
    }
    generation = generation_;
    // Posts from now on that could change the snapshot being built bump the generation.
    building_.push_back(t);
    spanLocked();
  }
  std::unique_ptr<Snapshot> fill;
  {
    std::lock_guard<std::mutex> lock(pool_->mutex);
    if (!pool_->spare.empty())
    {
      fill = std::move(pool_->spare.back());
      pool_->spare.pop_back();
    }
  }
  if (!fill)
    fill = std::make_unique<Snapshot>();
  build(t, *fill);
  // Back to the pool when its last holder lets it go (freed there if the pool is full).
  snap = std::shared_ptr<Snapshot>(fill.release(), [pool = pool_](Snapshot* s) {
    std::unique_ptr<Snapshot> back(s);
    std::lock_guard<std::mutex> lock(pool->mutex);
    if (pool->spare.size() < kSpare)
      pool->spare.push_back(std::move(back));
  });
  {
    std::lock_guard<std::shared_mutex> lock(snapshots_mutex_);
    building_.erase(std::find(building_.begin(), building_.end(), t));
    if (generation == generation_)
    {
      snapshots_.push_back(snap);
      while (snapshots_.size() > kSnapshots)
        snapshots_.pop_front();
    }
    spanLocked();
  }
  built_.notify_all();
  return snap;
}

void FleetRegistry::near(const Snapshot& snap, int skip_owner, const Eigen::Vector3d& near, double radius,
                         std::vector<std::uint32_t>& out) const
{
  out.clear();
  // Within reach, then in the bodies' order: sorting only what is left (a few) instead of every body of
  // the cells.
  const auto take = [&](const Reach& r) {
    // Most bodies of a cell are out of reach along x or y: said without the square root, with a margin
    // far above the rounding of the norm (which is never below either component's magnitude by more),
    // so the bodies taken are exactly those of the norm alone.
    const double bound = radius + r.reach;
    const double wide = bound + 1e-6 + 1e-9 * bound;
    if (std::abs(r.centre.x() - near.x()) > wide || std::abs(r.centre.y() - near.y()) > wide)
      return;
    if ((r.centre - near).norm() <= bound && r.owner != skip_owner)
      out.push_back(r.index);
  };
  const double reach = radius + snap.max_reach + 1e-6;
  const std::int64_t x0 = cellOf(near.x() - reach), x1 = cellOf(near.x() + reach);
  const std::int64_t y0 = cellOf(near.y() - reach), y1 = cellOf(near.y() + reach);
  const double span = static_cast<double>(x1 - x0 + 1) * static_cast<double>(y1 - y0 + 1);
  if (!std::isfinite(reach) || !near.allFinite() || !(span <= static_cast<double>(snap.bodies.size())))
  {
    for (const Reach& r : snap.bodies)
      take(r);
    return;  // already in order
  }
  for (std::int64_t ix = x0; ix <= x1; ++ix)
    for (std::int64_t iy = y0; iy <= y1; ++iy)
    {
      const std::uint64_t b = bucketOf(cellKey(ix, iy), snap.shift);
      for (std::uint32_t j = snap.start[b]; j < snap.start[b + 1]; ++j)
        take(snap.binned[j]);
    }
  // Two of the cells asked may share a bucket: each body once.
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
}

}  // namespace romeo
