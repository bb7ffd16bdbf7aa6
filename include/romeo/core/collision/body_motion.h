// The kinds of motion a sweep follows over one step: the vehicle's own (the model's exact lag solution,
// VehicleModel's propagate), another vehicle's as the registry extrapolates it (its latest state moved
// along the arc of its speed and yaw rate, as the casters place it), and a scripted body's (an actor's
// script, as the casters place it). Frames: map; m, s, rad.
#ifndef ROMEO_CORE_COLLISION_BODY_MOTION_H
#define ROMEO_CORE_COLLISION_BODY_MOTION_H

#include <memory>

#include <Eigen/Geometry>

#include "romeo/core/collision/sweep.h"
#include "romeo/core/fleet/fleet_registry.h"
#include "romeo/core/vehicle/vehicle_model.h"

namespace romeo
{

/// A seed-frame pose as base_link in map (REP-103 yaw).
Pose2 toPose2(const HamPose& pose);
/// base_link in map from a registry pose (upright: the yaw of its rotation).
Pose2 toPose2(const Eigen::Isometry3d& world_from_base);

/// The vehicle over a step from start with applied held (tau = 0 .. dt), shape reach (m) for the bound.
/// The bound is the largest |v| and |v gamma| the lags pass through (both move monotonically towards the
/// reference), with a 25 % margin for the chord the arc is integrated along.
Motion vehicleMotion(const VehicleConfig& config, const VehicleState& start, const DriveReference& applied,
                     double reach);
/// A body from time t0 on: extrapolate(state, t0 + tau).
Motion trackMotion(const BodyState& state, double t0, double reach);
/// trackMotion()'s speed_bound (m/s), without the motion.
double trackSpeedBound(const BodyState& state, double reach);
/// A scripted body from time t0 on: its script's pose at t0 + tau; reach (m): its shape's farthest point
/// from the body origin.
Motion scriptMotion(std::shared_ptr<const BodyScript> script, double t0, double reach);
/// A registry track from t0 on, whichever kind of body: trackMotion or scriptMotion.
Motion bodyMotion(const BodyTrack& track, double t0, double reach);
/// The velocity (m/s, map) of the point p (map) of a body on its track, at time t and pose.
Eigen::Vector2d bodyPointVelocity(const BodyTrack& track, const Pose2& pose, double t, const Eigen::Vector2d& p);
/// bodyMotion()'s speed_bound (m/s) and its pose at t (map), without the motion.
double bodySpeedBound(const BodyTrack& track, double reach);
Pose2 bodyPose(const BodyTrack& track, double t);
/// A lower bound (m) on the distance at t0 between the footprint centres (place(shape, pose).centre) of
/// two registry states extrapolated to t0, from the states alone: their centres at their own times less
/// how far each can move by t0 (no trigonometry), for ruling out the far neighbours of a step before their
/// poses are computed.
double centreDistanceAtLeast(const BodyState& a, const CollisionShape& sa, const BodyState& b,
                             const CollisionShape& sb, double t0);

}  // namespace romeo

#endif  // ROMEO_CORE_COLLISION_BODY_MOTION_H
