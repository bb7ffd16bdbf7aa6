#include "romeo/core/vehicle/kinematics.h"

#include <cmath>

namespace romeo
{

double wrapAngle(double angle)
{
  double a = std::remainder(angle, 2.0 * M_PI);  // in [-pi, pi]
  if (a <= -M_PI)
    a += 2.0 * M_PI;
  return a;
}

double rep103YawFromHam(double theta)
{
  return wrapAngle(theta + M_PI_2);
}

double hamThetaFromRep103(double yaw)
{
  return wrapAngle(yaw - M_PI_2);
}

HamPose advanceArc(const HamPose& pose, double ds, double dtheta)
{
  // Integrating x' = -v sin(theta), y' = v cos(theta) with theta linear in arc length gives a chord
  // of length ds * sin(h)/h (h = dtheta/2) along the mid-arc heading. The series keeps the short and
  // straight cases exact instead of dividing by a vanishing dtheta.
  const double h = 0.5 * dtheta;
  const double sinc = (std::fabs(h) < 1e-4) ? 1.0 - h * h / 6.0 + h * h * h * h / 120.0 : std::sin(h) / h;
  const double chord = ds * sinc;
  const double mid = pose.theta + h;
  HamPose out;
  out.x = pose.x - chord * std::sin(mid);
  out.y = pose.y + chord * std::cos(mid);
  out.theta = wrapAngle(pose.theta + dtheta);
  return out;
}

}  // namespace romeo
