#include "romeo/core/collision/collider.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "romeo/core/collision/body_motion.h"
#include "romeo/core/collision/sweep.h"

namespace romeo
{
namespace
{
constexpr double kMaxBodySpeed = 50.0;  // m/s: bodies farther than this can travel in a step are not asked for
constexpr double kBodySlack = 1.0;      // m: other bodies' padding (at most 1 m), beyond the registry's reach

Eigen::Vector2d heading(double yaw)
{
  return Eigen::Vector2d(std::cos(yaw), std::sin(yaw));
}

// Velocity (map) of the point p of a body at pose with speed v and yaw rate w.
Eigen::Vector2d pointVelocity(const Pose2& pose, double v, double w, const Eigen::Vector2d& p)
{
  const Eigen::Vector2d r = p - Eigen::Vector2d(pose.x, pose.y);
  return v * heading(pose.yaw) + w * Eigen::Vector2d(-r.y(), r.x());
}

// Half the diagonal of a shape's footprint: place(shape, pose).radius(), the same expression, without a pose.
double halfDiagonal(const CollisionShape& shape)
{
  return (0.5 * (shape.max - shape.min)).norm();
}

Motion standing(const Pose2& pose)
{
  Motion m;
  m.pose = [pose](double) { return pose; };
  return m;
}
}  // namespace

HeightBand heightBand(const CollisionShape& shape, const CollisionConfig& config)
{
  HeightBand b;
  b.z_min = shape.z_min;
  b.z_max = shape.z_max;
  // The unpadded underside: padding widens the shape, it does not make the kerbs obstacles.
  b.ground_clearance = std::isnan(config.ground_clearance) ? shape.z_min + config.padding : config.ground_clearance;
  return b;
}

Collider::Collider(const CollisionConfig& config, const VehicleConfig& vehicle, int self, const CollisionShape& shape,
                   const FleetRegistry& fleet, std::shared_ptr<const ObstacleGrid> grid)
  : config_(config), vehicle_(vehicle), self_(self), fleet_(fleet), grid_(std::move(grid)), shape_(shape)
{
  config_.validate();
}

CollisionShape Collider::shapeOf(const BodyTrack& track) const
{
  return track.cylinder ? CollisionShape::fromCylinder(track.min, track.max, track.padding) :
                          CollisionShape::fromBox(track.min, track.max, track.padding);
}

std::vector<ContactEvent> Collider::step(VehicleModel& model, const DriveReference& reference, double t0, double dt)
{
  std::vector<ContactEvent> events;
  if (config_.mode == CollisionMode::Off)
  {
    model.step(reference, dt);
    return events;
  }
  const VehicleState start = model.state();
  const bool physical = config_.mode == CollisionMode::Stop || config_.mode == CollisionMode::Latch;
  if (!latched_)
    model.step(reference, dt);
  const DriveReference applied = model.appliedReference();
  const double reach = shape_.reach();
  const Motion own = latched_ ? standing(toPose2(start.pose)) : vehicleMotion(vehicle_, start, applied, reach);

  // Candidates: ends at t0, begins at t0 + tau, and whether the step drives deeper into a contact it
  // started in (refused under stop).
  std::vector<ContactEvent> begins;
  bool refuse = false;
  auto end = [&](int other, const Separation& s) {
    ContactEvent e;
    e.kind = ContactEvent::End;
    e.t = t0;
    e.other = other;
    e.point = s.point;
    e.normal = s.normal;
    e.speed = start.speed;
    e.pose = toPose2(start.pose);
    events.push_back(e);
  };

  if (grid_)
  {
    const WorldSweep world(*grid_, shape_, own, dt);
    if (world_active_)
    {
      const Separation s0 = world.at(0.0);
      if (s0.distance > kRelease)
      {
        world_active_ = false;
        end(-1, s0);
      }
      else if (world.at(dt).distance < s0.distance)
        refuse = true;
    }
    if (!world_active_)
    {
      const SweepHit hit = world.firstContact();
      if (hit.hit)
      {
        const VehicleState at = propagate(vehicle_, start, latched_ ? DriveReference{} : applied, hit.tau);
        ContactEvent e;
        e.t = t0 + hit.tau;
        e.point = hit.at.point;
        e.normal = hit.at.normal;
        e.pose = own.pose(hit.tau);
        e.speed = latched_ ? 0.0 : at.speed;
        const double w = latched_ ? 0.0 : at.speed * at.curvature;
        e.relative_speed = std::max(0.0, -pointVelocity(e.pose, e.speed, w, e.point).dot(e.normal));
        begins.push_back(e);
      }
    }
  }

  // One question to the registry: the bodies near this one at t1, this one's own track among them (the
  // same numbers every other vehicle gets for it), read in place from the registry's snapshot of t1.
  const double t1 = t0 + dt;
  const Eigen::Vector3d near(start.pose.x, start.pose.y, 0.0);
  const double radius = reach + own.speed_bound * dt + kMaxBodySpeed * dt + kBodySlack;
  fleet_.tracksNear(t1, std::numeric_limits<int>::min(), near, radius, near_);
  const BodyTrack* me = nullptr;
  for (std::size_t i = 0; i < near_.size() && !me; ++i)
    if (near_[i].owner == self_)
      me = &near_[i];
  if (me && near_.size() > 1)
  {
    const CollisionShape my_shape = shapeOf(*me);
    const double my_bound = trackSpeedBound(me->state, my_shape.reach());
    const double my_radius = halfDiagonal(my_shape);
    Rect my_rect;     // placed for the first neighbour not ruled out by its state alone
    bool my_placed = false;
    Motion my_track;  // built for the first neighbour that needs a sweep
    for (std::size_t i = 0; i < near_.size(); ++i)
    {
      const BodyTrack& other = near_[i];
      if (other.owner == self_)
        continue;
      const CollisionShape other_shape = shapeOf(other);
      const double other_bound = bodySpeedBound(other, other_shape.reach());
      // Bounding circles and how far both can move in the step (and the release distance): most
      // neighbours end here, the same way for both of the pair, before either motion is built.
      const double reach_both = my_radius + halfDiagonal(other_shape) + kRelease + (my_bound + other_bound) * dt;
      const bool active = bodies_active_.count(other.owner) > 0;
      // Most of them already by their states, with a margin far above the rounding: the neighbours
      // skipped are exactly those the test of the placed centres below would skip.
      if (!active && !other.script &&
          centreDistanceAtLeast(me->state, my_shape, other.state, other_shape, t0) >
              reach_both + 1e-6 + 1e-9 * reach_both)
        continue;
      if (!my_placed)
      {
        my_rect = place(my_shape, toPose2(extrapolate(me->state, t0)));
        my_placed = true;
      }
      const Rect other_rect = place(other_shape, bodyPose(other, t0));
      if ((my_rect.centre - other_rect.centre).norm() > reach_both && !active)
        continue;
      if (!my_track.pose)
        my_track = trackMotion(me->state, t0, my_shape.reach());
      const Motion other_track = bodyMotion(other, t0, other_shape.reach());
      // Canonical order: the lower robot id is `a`, so both vehicles evaluate the same expression.
      const bool first = self_ < other.owner;
      const CollisionShape& sa = first ? my_shape : other_shape;
      const CollisionShape& sb = first ? other_shape : my_shape;
      const Motion& ma = first ? my_track : other_track;
      const Motion& mb = first ? other_track : my_track;
      if (active)
      {
        const Separation s0 = pairAt(sa, ma, sb, mb, 0.0);
        if (s0.distance > kRelease)
        {
          bodies_active_.erase(other.owner);
          Separation mine = s0;
          mine.normal = first ? s0.normal : Eigen::Vector2d(-s0.normal);
          end(other.owner, mine);
        }
        else
        {
          // Deeper or not, by this vehicle's own arc against the other's extrapolation.
          const double d1 = separation(shape_, own.pose(dt), other_shape, other_track.pose(dt)).distance;
          const double d0 = separation(shape_, own.pose(0.0), other_shape, other_track.pose(0.0)).distance;
          if (d1 < d0)
            refuse = true;
          continue;
        }
      }
      const SweepHit hit = sweepPair(sa, ma, sb, mb, dt);
      if (!hit.hit)
        continue;
      ContactEvent e;
      e.t = t0 + hit.tau;
      e.other = other.owner;
      // Midway between the nearest points, and the closing speed of the two extrapolated bodies there:
      // the same numbers for both vehicles of the pair.
      e.point = hit.at.point + 0.5 * hit.at.distance * hit.at.normal;
      const Pose2 pa = ma.pose(hit.tau), pb = mb.pose(hit.tau);
      const BodyTrack& a_track = first ? *me : other;
      const BodyTrack& b_track = first ? other : *me;
      const Eigen::Vector2d va = bodyPointVelocity(a_track, pa, e.t, e.point);
      const Eigen::Vector2d vb = bodyPointVelocity(b_track, pb, e.t, e.point);
      e.relative_speed = std::max(0.0, -(va - vb).dot(hit.at.normal));
      e.normal = first ? hit.at.normal : Eigen::Vector2d(-hit.at.normal);
      const VehicleState at = propagate(vehicle_, start, latched_ ? DriveReference{} : applied, hit.tau);
      e.pose = own.pose(hit.tau);
      e.speed = latched_ ? 0.0 : at.speed;
      begins.push_back(e);
    }
  }
  near_.clear();  // the snapshot is not held between steps

  std::stable_sort(begins.begin(), begins.end(), [](const ContactEvent& a, const ContactEvent& b) { return a.t < b.t; });
  if (physical && !latched_ && (refuse || !begins.empty()))
  {
    // Stop at the first contact (at once when the step would go deeper into one it is in); contacts the
    // step would have reached later did not happen. While standing the steering still follows its lag.
    const double tau = refuse ? 0.0 : begins.front().t - t0;
    const double keep = t0 + tau + 1e-5;  // within the contact tolerance of the first
    begins.erase(std::remove_if(begins.begin(), begins.end(), [&](const ContactEvent& e) { return e.t > keep; }),
                 begins.end());
    VehicleState stopped = propagate(vehicle_, start, applied, tau);
    if (refuse)
      stopped.curvature = model.state().curvature;
    stopped.speed = 0.0;
    stopped.yaw_rate = 0.0;
    model.setState(stopped);
    if (config_.mode == CollisionMode::Latch && !begins.empty())
      latched_ = true;
  }
  for (ContactEvent& e : begins)
  {
    if (e.other < 0)
      world_active_ = true;
    else
      bodies_active_.insert(e.other);
    e.count = ++count_;
    last_ = e;
    events.push_back(e);
  }
  return events;
}

double Collider::clearance(const VehicleState& state, double t) const
{
  if (config_.mode == CollisionMode::Off)
    return std::numeric_limits<double>::infinity();
  const Pose2 pose = toPose2(state.pose);
  const Motion here = standing(pose);
  double best = std::numeric_limits<double>::infinity();
  // Growing squares: a column outside the shape's box grown by r is more than r away, so the first
  // square holding a column within r has the nearest (most queries stop at the first or second).
  for (double r = 0.25; grid_; r = std::min(2.0 * r, config_.clearance_horizon))
  {
    best = WorldSweep(*grid_, shape_, here, 0.0, r).at(0.0).distance;
    if (best <= r || r >= config_.clearance_horizon)
      break;
  }
  const Rect mine = place(shape_, pose);
  const Eigen::Vector3d near(pose.x, pose.y, 0.0);
  const double horizon = std::min(best, config_.clearance_horizon);
  for (const BodyTrack& other : fleet_.tracksNear(t, self_, near, horizon + shape_.reach() + kBodySlack))
  {
    const CollisionShape s = shapeOf(other);
    if (!heightsOverlap(shape_, s))
      continue;
    const Pose2 at = toPose2(extrapolate(other.state, t));  // a scripted body's state is its pose at t
    const Rect r = place(s, at);
    if ((r.centre - mine.centre).norm() - r.radius() - mine.radius() >= best)
      continue;
    best = std::min(best, separation(shape_, pose, s, at).distance);
  }
  return best <= config_.clearance_horizon ? std::max(best, 0.0) : std::numeric_limits<double>::infinity();
}

bool Collider::clearLatch()
{
  const bool was = latched_;
  latched_ = false;
  return was;
}

void Collider::reset()
{
  world_active_ = false;
  bodies_active_.clear();
  latched_ = false;
  count_ = 0;
  last_ = ContactEvent{};
}

}  // namespace romeo
