// The vehicles of one process (one nodelet manager) as bodies the casters can hit: every MotionSimulator
// posts its true pose each step; a laser or sonar asks for the other vehicles' boxes at the time of its
// cast. World frame (ENU), metres, seconds of simulated time.
#ifndef ROMEO_CORE_FLEET_FLEET_REGISTRY_H
#define ROMEO_CORE_FLEET_FLEET_REGISTRY_H

#include <deque>
#include <map>
#include <mutex>
#include <vector>

#include <Eigen/Geometry>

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

/// Process-wide, thread-safe.
class FleetRegistry
{
public:
  static FleetRegistry& instance();

  /// Adds a body (box min/max in base_link, m) owned by `owner` (the robot id); returns a handle.
  int add(int owner, const Eigen::Vector3d& box_min, const Eigen::Vector3d& box_max);
  void remove(int handle);
  /// Records the body's state; the latest few seconds are kept.
  void post(int handle, const BodyState& state);

  /// Every body except skip_owner's whose box may come within radius (m) of `near`, placed at time t:
  /// from its latest state strictly before t, moved along its arc to t. Strictly before: with the
  /// lockstep clock every vehicle has posted the previous step when any vehicle casts at t, so the
  /// answer does not depend on which vehicle stepped first.
  std::vector<PlacedBox> bodiesAt(double t, int skip_owner, const Eigen::Vector3d& near, double radius) const;

  /// The state of owner's body at time t: the latest state at or before t, moved along its arc to t.
  /// False when the owner has posted nothing yet.
  bool stateAt(int owner, double t, BodyState& out) const;

  std::size_t size() const;

private:
  struct Body
  {
    int owner;
    Eigen::Vector3d min, max;
    std::deque<BodyState> history;
  };
  mutable std::mutex mutex_;
  std::map<int, Body> bodies_;
  int next_ = 0;
};

/// The state moved from its time to t along the arc its speed and yaw rate describe.
Eigen::Isometry3d extrapolate(const BodyState& s, double t);

}  // namespace romeo

#endif  // ROMEO_CORE_FLEET_FLEET_REGISTRY_H
