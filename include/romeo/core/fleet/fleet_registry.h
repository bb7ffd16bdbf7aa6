// The vehicles of one nodelet manager (its ManagerContext) as bodies the casters can hit: every MotionSimulator
// posts its true pose each step; a laser or sonar asks for the other vehicles' boxes at the time of its
// cast. Scripted bodies (actors: body_script.h) are one more kind of body, placed by their script instead
// of a posted history; every question below answers with both kinds. World frame (ENU), metres, seconds
// of simulated time.
//
// Cost per query does not grow with the fleet: the boxes placed at a time t are computed once per t (a
// snapshot of every body, N extrapolations) and binned on a grid, so a cast asks only the cells within its
// reach; a vehicle's own state is found through its owner id. The answers are those of asking every body:
// the same boxes, in robot-id order.
#ifndef ROMEO_CORE_FLEET_FLEET_REGISTRY_H
#define ROMEO_CORE_FLEET_FLEET_REGISTRY_H

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <shared_mutex>
#include <string>
#include <unordered_map>
#include <vector>

#include <Eigen/Geometry>

#include "romeo/core/fleet/body_script.h"
#include "romeo/core/world/cast_scene.h"

namespace romeo
{

/// A vehicle's true state at one time.
struct BodyState
{
  double t = 0.0;                                                   ///< s
  Eigen::Isometry3d world_from_base = Eigen::Isometry3d::Identity();  ///< base_link in `map`
  double speed = 0.0;                                               ///< m/s along base_link x
  double yaw_rate = 0.0;                                            ///< rad/s about z
};

/// A body's state with its owner and box (what one manager tells the others of a split fleet).
struct OwnedState
{
  int owner = -1;                               ///< robot id
  Eigen::Vector3d min = Eigen::Vector3d::Zero();  ///< m, base_link
  Eigen::Vector3d max = Eigen::Vector3d::Zero();  ///< m, base_link
  double padding = 0.0;                         ///< m, added on every side for collisions (not for sensors)
  BodyState state;
};

/// A body as a moving shape around a query time t: what the collision check sweeps against. A vehicle's
/// pose at any time near t is extrapolate(state, time), the same motion the casters place it by; a scripted
/// body's is its script's (state: its pose at t, so extrapolate(state, t) is right at t itself).
struct BodyTrack
{
  int owner = -1;                                 ///< robot id (scripted bodies: kScriptedOwners + index)
  Eigen::Vector3d min = Eigen::Vector3d::Zero();  ///< m, body frame
  Eigen::Vector3d max = Eigen::Vector3d::Zero();  ///< m, body frame
  double padding = 0.0;                           ///< m, for collisions
  bool cylinder = false;                          ///< a vertical cylinder inscribed in the box (PlacedBox)
  BodyState state;                                ///< the latest state strictly before t (scripted: at t)
  std::shared_ptr<const BodyScript> script;       ///< scripted bodies: the motion; null for vehicles
};

/// The bodies near a point at one time, read in place from the registry's snapshot of that time: the
/// collision check's question of every step, answered without copying a body. Holds the snapshot while
/// it is held; a view reused for the next question reuses its memory. Not thread-safe (one caller).
class TrackView
{
public:
  std::size_t size() const { return index_.size(); }
  bool empty() const { return index_.empty(); }
  /// The i-th body, in robot-id order (as tracksNear() lists them).
  const BodyTrack& operator[](std::size_t i) const { return tracks_[index_[i]]; }
  /// Lets the snapshot go (the view is then empty).
  void clear();

private:
  friend class FleetRegistry;
  std::shared_ptr<const void> snapshot_;  ///< keeps tracks_ alive
  const BodyTrack* tracks_ = nullptr;
  std::vector<std::uint32_t> index_;
};

/// Thread-safe: posts, queries, adds and removes may come from any thread.
class FleetRegistry
{
public:
  FleetRegistry() = default;
  ~FleetRegistry();
  FleetRegistry(const FleetRegistry&) = delete;
  FleetRegistry& operator=(const FleetRegistry&) = delete;

  /// Adds a body (box min/max in base_link, m; padding, m, for collisions only) owned by `owner` (the
  /// robot id); returns a handle.
  int add(int owner, const Eigen::Vector3d& box_min, const Eigen::Vector3d& box_max, double padding = 0.0);
  /// Adds a scripted body (an actor) owned by `owner` (kScriptedOwners + its index, the same in every
  /// manager): box min/max in its own frame (cylinder: the one inscribed, as PlacedBox), placed at any time
  /// by script; name is what reports call it (nameOf). Returns a handle (remove()).
  int addScripted(int owner, const Eigen::Vector3d& box_min, const Eigen::Vector3d& box_max, bool cylinder,
                  std::shared_ptr<const BodyScript> script, const std::string& name);
  void remove(int handle);
  /// The name a scripted body was added with; "" for any other owner.
  std::string nameOf(int owner) const;
  /// A script's motion after time t changed (an actor triggered at t): placements of later times are
  /// dropped. Under the lockstep none exists yet (nothing asks beyond the step being decided).
  void scriptChanged(double t);
  /// Records the body's state; the latest few seconds are kept.
  void post(int handle, const BodyState& state);

  /// Every body except skip_owner's whose box may come within radius (m) of `near`, placed at time t:
  /// from its latest state strictly before t, moved along its arc to t. Strictly before: with the
  /// lockstep clock every vehicle has posted the previous step when any vehicle casts at t, so the
  /// answer does not depend on which vehicle stepped first. In robot-id order (bodies of one owner in
  /// the order they were added), so the same whichever manager added them.
  std::vector<PlacedBox> bodiesAt(double t, int skip_owner, const Eigen::Vector3d& near, double radius) const;
  /// The same bodies as bodiesAt() (the same question: near `near` within radius at t, strictly before t,
  /// robot-id order), as moving shapes: what the collision check sweeps one step against.
  std::vector<BodyTrack> tracksNear(double t, int skip_owner, const Eigen::Vector3d& near, double radius) const;
  /// The same bodies as tracksNear(), into a view of the snapshot (no copies; out's memory reused).
  void tracksNear(double t, int skip_owner, const Eigen::Vector3d& near, double radius, TrackView& out) const;

  /// owner's (first) body as tracksNear() gives it to the others at t: the same state, box and padding, so
  /// that a vehicle and the others compute their encounter from the same numbers. False when none.
  bool trackOf(int owner, double t, BodyTrack& out) const;

  /// The latest state at or before t of every body whose owner passes include() (bodies with none left out).
  std::vector<OwnedState> statesAt(double t, const std::function<bool(int owner)>& include) const;

  /// The state of owner's body at time t: the latest state at or before t, moved along its arc to t.
  /// False when the owner has posted nothing yet.
  bool stateAt(int owner, double t, BodyState& out) const;

  std::size_t size() const;

private:
  /// The latest states of one body, oldest first, in a ring.
  struct Body
  {
    static constexpr std::size_t kHistory = 128;  ///< states kept: more than the clock's consumer lag
    static_assert((kHistory & (kHistory - 1)) == 0, "a power of two: the ring's index is a mask");
    int owner;
    Eigen::Vector3d min, max;
    double padding = 0.0;
    mutable std::mutex mutex;
    std::vector<BodyState> ring;  ///< size kHistory
    std::size_t head = 0;         ///< index of the oldest
    std::size_t count = 0;
    const BodyState& at(std::size_t i) const { return ring[(head + i) & (kHistory - 1)]; }
    /// Index of the latest state with t < limit (strict) or <= limit; the oldest if none is.
    std::size_t latestBefore(double limit, bool strict) const;
  };
  /// What a query reads of a body to decide whether it is near: one record, so a cell's bodies are
  /// read from consecutive memory.
  struct Reach
  {
    Eigen::Vector3d centre;  ///< of the box, world frame
    double reach;            ///< half diagonal of the box
    int owner;
    std::uint32_t index;     ///< into boxes and tracks
  };
  /// Every body placed at one time, binned on a grid of cells. Its memory is reused by later snapshots
  /// (SnapshotPool): a snapshot of 100 bodies is some 40 KiB, and allocating that afresh every step made
  /// glibc consolidate its free lists, a quarter of the collision check's questions (performance.md).
  struct Snapshot
  {
    double t;
    std::vector<PlacedBox> boxes;   ///< in robot-id order
    std::vector<BodyTrack> tracks;  ///< the same bodies, with the states they were placed from
    std::vector<Reach> bodies;      ///< the same bodies, in the same order
    double max_reach = 0.0;
    /// The binned bodies grouped by bucket, a hash of their cell (2^(64 - shift) buckets): bucket b's
    /// bodies are binned[start[b] .. start[b + 1]), in order. Bodies of other cells may share a bucket
    /// (a query checks every body's distance anyway).
    std::vector<Reach> binned;
    std::vector<std::uint32_t> start;
    std::vector<std::uint32_t> bucket_of;  ///< scratch of build(): each body's bucket
    unsigned shift = 64;                   ///< a cell key's bucket: bucketOf(key, shift), fleet_registry.cpp
  };
  /// Fills snap (cleared first, its memory kept) with every body placed at t.
  void build(double t, Snapshot& snap) const;
  std::shared_ptr<const Snapshot> snapshotAt(double t) const;
  /// Indices into snap's bodies near `near` (as bodiesAt), in order, into out (cleared first).
  void near(const Snapshot& snap, int skip_owner, const Eigen::Vector3d& near, double radius,
            std::vector<std::uint32_t>& out) const;
  /// A scripted body: its shape, script and name.
  struct Scripted
  {
    int owner;
    Eigen::Vector3d min, max;
    bool cylinder;
    std::shared_ptr<const BodyScript> script;
    std::string name;
  };
  /// A body of either kind in a snapshot's order: robot id, then handle (the order added).
  struct Entry
  {
    int handle;
    int owner;
    const Body* body;          ///< a vehicle's, or
    const Scripted* scripted;  ///< a scripted one's
  };
  /// Drops the snapshots for which keep(t) is false.
  template <typename Keep>
  void invalidate(Keep keep);

  mutable std::shared_mutex bodies_mutex_;          ///< the set of bodies (add, remove: exclusive)
  std::map<int, std::unique_ptr<Body>> bodies_;     ///< by handle
  std::unordered_map<int, std::vector<const Body*>> by_owner_;  ///< in handle order
  /// Keep ordered_ in a snapshot's order (callers hold bodies_mutex_ exclusively).
  void insertOrdered(const Entry& e);
  void eraseOrdered(int handle);
  std::vector<Entry> ordered_;  ///< every body, vehicles and scripted, in robot-id order then handle order
  std::map<int, Scripted> scripted_;                            ///< by handle
  int next_ = 0;

  /// Shared for finding a snapshot (every question; the vehicles' steps ask from every worker thread at
  /// once), exclusive for changing the cache.
  mutable std::shared_mutex snapshots_mutex_;
  mutable std::deque<std::shared_ptr<const Snapshot>> snapshots_;  ///< the latest few times asked
  /// Times of snapshots being built: a question at one of them waits for that build (built_) instead of
  /// building the same snapshot again in a second thread.
  mutable std::vector<double> building_;
  mutable std::condition_variable_any built_;
  /// Snapshots nobody holds any more, for the next one to fill: the last holder's release puts one back
  /// (whichever thread that is, after its last read), so a snapshot is never filled while read.
  struct SnapshotPool
  {
    std::mutex mutex;
    std::vector<std::unique_ptr<Snapshot>> spare;
  };
  /// Shared with every snapshot handed out: a view may outlive the registry.
  std::shared_ptr<SnapshotPool> pool_ = std::make_shared<SnapshotPool>();
  mutable std::uint64_t generation_ = 0;        ///< bumped when snapshots may be stale
  // Span of the snapshots' times, read without the lock so that a post can tell cheaply that it cannot
  // change any of them (the usual case: vehicles post the present, sensors ask about the past).
  mutable std::atomic<double> newest_snapshot_{ -1e300 };
  mutable std::atomic<double> oldest_snapshot_{ 1e300 };
  void spanLocked() const;
};

/// The state moved from its time to t along the arc its speed and yaw rate describe.
Eigen::Isometry3d extrapolate(const BodyState& s, double t);

}  // namespace romeo

#endif  // ROMEO_CORE_FLEET_FLEET_REGISTRY_H
