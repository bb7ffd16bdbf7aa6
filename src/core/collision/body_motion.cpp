#include "romeo/core/collision/body_motion.h"

#include <algorithm>
#include <cmath>

namespace romeo
{

Pose2 toPose2(const HamPose& pose)
{
  return Pose2{ pose.x, pose.y, rep103YawFromHam(pose.theta) };
}

Pose2 toPose2(const Eigen::Isometry3d& t)
{
  return Pose2{ t.translation().x(), t.translation().y(), std::atan2(t.linear()(1, 0), t.linear()(0, 0)) };
}

Motion vehicleMotion(const VehicleConfig& config, const VehicleState& start, const DriveReference& applied,
                     double reach)
{
  Motion m;
  m.pose = [config, start, applied](double tau) { return toPose2(propagate(config, start, applied, tau).pose); };
  const double v = std::max(std::abs(start.speed), std::abs(applied.speed));
  const double gamma = std::max(std::abs(start.curvature), std::abs(applied.curvature));
  m.speed_bound = 1.25 * (v + v * gamma * reach);
  return m;
}

Motion trackMotion(const BodyState& state, double t0, double reach)
{
  Motion m;
  m.pose = [state, t0](double tau) { return toPose2(extrapolate(state, t0 + tau)); };
  m.speed_bound = trackSpeedBound(state, reach);
  return m;
}

double trackSpeedBound(const BodyState& state, double reach)
{
  // The exact arc of a constant speed and yaw rate; 1 % for rounding.
  return 1.01 * (std::abs(state.speed) + std::abs(state.yaw_rate) * reach);
}

namespace
{
// The script's own bounds on its speed and turn rate; 1 % for rounding, as for a track.
double scriptSpeedBound(const BodyScript& script, double reach)
{
  return 1.01 * (script.speedBound() + script.yawRateBound() * reach);
}
}  // namespace

Motion scriptMotion(std::shared_ptr<const BodyScript> script, double t0, double reach)
{
  Motion m;
  m.speed_bound = scriptSpeedBound(*script, reach);
  m.pose = [script = std::move(script), t0](double tau) { return toPose2(script->at(t0 + tau).world_from_body); };
  return m;
}

Motion bodyMotion(const BodyTrack& track, double t0, double reach)
{
  return track.script ? scriptMotion(track.script, t0, reach) : trackMotion(track.state, t0, reach);
}

Eigen::Vector2d bodyPointVelocity(const BodyTrack& track, const Pose2& pose, double t, const Eigen::Vector2d& p)
{
  const Eigen::Vector2d r = p - Eigen::Vector2d(pose.x, pose.y);
  if (track.script)
  {
    const ScriptedPose s = track.script->at(t);
    return s.velocity + s.yaw_rate * Eigen::Vector2d(-r.y(), r.x());
  }
  return track.state.speed * Eigen::Vector2d(std::cos(pose.yaw), std::sin(pose.yaw)) +
         track.state.yaw_rate * Eigen::Vector2d(-r.y(), r.x());
}

double bodySpeedBound(const BodyTrack& track, double reach)
{
  return track.script ? scriptSpeedBound(*track.script, reach) : trackSpeedBound(track.state, reach);
}

namespace
{
// The footprint's centre at the state's own time (place()'s, with the heading of the rotation normalised
// instead of atan2, cos and sin), and how far that centre can be from it at t: the base moves at most
// |speed| |t - state.t| along its arc (the chord is shorter) and the offset turns by |yaw_rate| |t - state.t|.
Eigen::Vector2d centreAtState(const BodyState& s, const CollisionShape& shape)
{
  Eigen::Vector2d ax(s.world_from_base.linear()(0, 0), s.world_from_base.linear()(1, 0));
  ax.normalize();
  const Eigen::Vector2d mid = 0.5 * (shape.min + shape.max);
  return s.world_from_base.translation().head<2>() + mid.x() * ax + mid.y() * Eigen::Vector2d(-ax.y(), ax.x());
}

double centreTravel(const BodyState& s, const CollisionShape& shape, double t)
{
  const double mid = (0.5 * (shape.min + shape.max)).norm();
  return (std::abs(s.speed) + std::abs(s.yaw_rate) * mid) * std::abs(t - s.t);
}
}  // namespace

double centreDistanceAtLeast(const BodyState& a, const CollisionShape& sa, const BodyState& b,
                             const CollisionShape& sb, double t0)
{
  return (centreAtState(a, sa) - centreAtState(b, sb)).norm() - centreTravel(a, sa, t0) - centreTravel(b, sb, t0);
}

Pose2 bodyPose(const BodyTrack& track, double t)
{
  return toPose2(track.script ? track.script->at(t).world_from_body : extrapolate(track.state, t));
}

}  // namespace romeo
