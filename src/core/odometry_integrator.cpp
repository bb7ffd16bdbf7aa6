#include "romeo/core/odometry_integrator.h"

#include <algorithm>
#include <cmath>
#include <iterator>

#include "romeo/core/config_check.h"
#include "romeo/core/kinematics.h"

namespace romeo
{

void OdometryConfig::validate() const
{
  requireNonNegative("distance_noise", distance_noise);
  requireNonNegative("heading_noise", heading_noise);
  requireNonNegative("gyro_noise_density", gyro_noise_density);
  requireNonNegative("speed_sigma", speed_sigma);
  requireNonNegative("yaw_rate_sigma", yaw_rate_sigma);
  requirePositive("gyro_timeout", gyro_timeout);
  // Held samples need their gyro history: it is kept for kGyroHistory (2 s).
  requireInRange("gyro_wait", gyro_wait, gyro_timeout, 1.5);
}

OdometryIntegrator::OdometryIntegrator(const OdometryConfig& config) : config_(config)
{
}

void OdometryIntegrator::reset()
{
  *this = OdometryIntegrator(config_);
}

namespace
{
// Enough history for motor-controller samples that trail the gyro by a few periods.
constexpr double kGyroHistory = 2.0;  // s
}  // namespace

void OdometryIntegrator::addGyro(double t, double yaw_rate)
{
  if (!std::isfinite(t) || !std::isfinite(yaw_rate))
    return;
  if (gyro_.empty())
  {
    gyro_.push_back(GyroPoint{ t, 0.0, yaw_rate });
    return;
  }
  if (!(t > gyro_.back().t))
    return;  // repeated or out-of-order sample
  // The sample is the mean rate over the interval it closes.
  gyro_.push_back(GyroPoint{ t, gyro_.back().angle + yaw_rate * (t - gyro_.back().t), yaw_rate });
  while (gyro_.size() > 2 && gyro_[1].t < t - kGyroHistory)
    gyro_.pop_front();
}

double OdometryIntegrator::gyroAngleAt(double t) const
{
  // Piecewise-constant rate between samples; beyond the ends, hold the nearest sample's rate.
  if (t >= gyro_.back().t)
    return gyro_.back().angle + gyro_.back().rate * (t - gyro_.back().t);
  auto it = std::lower_bound(gyro_.begin(), gyro_.end(), t, [](const GyroPoint& p, double x) { return p.t < x; });
  if (it == gyro_.begin())
    return it->angle - it->rate * (it->t - t);
  const GyroPoint& prev = *std::prev(it);
  return prev.angle + it->rate * (t - prev.t);
}

bool OdometryIntegrator::gyroCovers(double t) const
{
  // Decided from stamps alone, not from what has arrived so far, so that the result does not depend on
  // the order in which gyro and motor-controller messages are delivered.
  auto it = std::lower_bound(gyro_.begin(), gyro_.end(), t, [](const GyroPoint& p, double x) { return p.t < x; });
  if (it != gyro_.end() && it->t - t <= config_.gyro_timeout)
    return true;
  return it != gyro_.begin() && t - std::prev(it)->t <= config_.gyro_timeout;
}

bool OdometryIntegrator::addDcx(double t, double speed, double curvature)
{
  if (!std::isfinite(t) || !std::isfinite(speed) || !std::isfinite(curvature))
    return false;
  const bool gyro_fresh = gyroCovers(t);
  if (!started_)
  {
    started_ = true;
    last_t_ = t;
    last_curvature_ = curvature;
    gyro_angle_at_dcx_ = hasGyro() ? gyroAngleAt(t) : 0.0;
    estimate_.speed = speed;
    estimate_.yaw_rate = speed * curvature;
    return true;
  }
  const double dt = t - last_t_;
  if (!(dt > 0.0))
    return false;

  // The speed is the period's mean (from encoder counts), the curvature a snapshot: average the
  // curvature over the period so that constant steering gives an exact arc.
  const double ds = speed * dt;
  double dtheta = ds * 0.5 * (curvature + last_curvature_);
  const double gyro_angle = hasGyro() ? gyroAngleAt(t) : 0.0;
  if (gyro_fresh)
    dtheta = gyro_angle - gyro_angle_at_dcx_;
  gyro_angle_at_dcx_ = gyro_angle;

  const double yaw0 = estimate_.yaw;
  const SeedPose next = advanceArc(SeedPose{ estimate_.x, estimate_.y, seedThetaFromRep103(yaw0) }, ds, dtheta);

  // Covariance: linearised about the mid-arc heading, with path-length and heading increments as the
  // independent noise sources.
  const double mid = yaw0 + 0.5 * dtheta;
  const double c = std::cos(mid), s = std::sin(mid);
  Eigen::Matrix3d f = Eigen::Matrix3d::Identity();
  f(0, 2) = -ds * s;
  f(1, 2) = ds * c;
  Eigen::Matrix<double, 3, 2> g;
  g << c, -0.5 * ds * s, s, 0.5 * ds * c, 0.0, 1.0;
  const double var_s = std::pow(config_.distance_noise * ds, 2);
  const double var_theta = gyro_fresh ? config_.gyro_noise_density * config_.gyro_noise_density * dt :
                                        std::pow(config_.heading_noise, 2) * std::fabs(ds);
  const Eigen::Vector2d q(var_s, var_theta);
  estimate_.covariance = f * estimate_.covariance * f.transpose() + g * q.asDiagonal() * g.transpose();

  estimate_.x = next.x;
  estimate_.y = next.y;
  estimate_.yaw = rep103YawFromSeed(next.theta);
  estimate_.speed = speed;
  estimate_.yaw_rate = dtheta / dt;
  estimate_.heading_from_gyro = gyro_fresh;
  last_t_ = t;
  last_curvature_ = curvature;
  return true;
}

}  // namespace romeo
