// The original HAM's no-slip kinematic model, integrated exactly along circular arcs.
// Seed frame: x, y in metres in the world plane; heading theta in radians measured from the +Y axis,
// counter-clockwise; reference point at the middle of the rear axle:
//   x' = -v sin(theta),  y' = v cos(theta),  theta' = v * gamma
// REP-103 (what every ROS message carries): yaw = theta + pi/2, measured from +X (east).
#ifndef ROMEO_CORE_VEHICLE_KINEMATICS_H
#define ROMEO_CORE_VEHICLE_KINEMATICS_H

namespace romeo
{

/// Planar pose in the original HAM's convention (metres, radians from +Y, counter-clockwise).
struct HamPose
{
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;
};

/// REP-103 yaw (rad, from +X, CCW) of a seed heading theta (rad, from +Y, CCW), wrapped to (-pi, pi].
double rep103YawFromHam(double theta);
/// Seed heading theta (rad, from +Y) of a REP-103 yaw (rad, from +X), wrapped to (-pi, pi].
double hamThetaFromRep103(double yaw);
/// Wraps an angle (rad) to (-pi, pi].
double wrapAngle(double angle);

/// Moves a seed-frame pose along a circular arc of signed length ds (m) whose heading changes by
/// dtheta (rad). Exact for any constant curvature dtheta/ds, including the straight line (dtheta = 0):
/// the chord has length ds * sinc(dtheta/2) and points along the mid-arc heading.
HamPose advanceArc(const HamPose& pose, double ds, double dtheta);

}  // namespace romeo

#endif  // ROMEO_CORE_VEHICLE_KINEMATICS_H
