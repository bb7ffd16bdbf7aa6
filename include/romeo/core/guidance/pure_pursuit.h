// Pure pursuit on a polyline, in the seed's terms: a speed (m/s) and a curvature (1/m, + left) reference
// for the vehicle's reference point, the middle of the rear axle (base_link). Poses in the map frame with
// REP-103 yaw (rad from +x, counter-clockwise). ROS-free: the caller passes the pose and the measured speed.
//
//   L_d   = clamp(lookahead_min + lookahead_gain |v|, lookahead_min, lookahead_max)   lookahead (m)
//   goal  = the path's point L_d past the vehicle's progress s (the last segment extended beyond the end)
//   gamma = 2 sin(alpha) / l, alpha the goal's bearing in the vehicle's frame, l its distance (= L_d on
//           the path), limited to +-max_curvature
//   v     = min(max_speed, sqrt(a_lat / |gamma|), min over vertices i ahead of sqrt(v_i^2 + 2 a_b (s_i - s))
//           with v_i = sqrt(a_lat / |kappa_i|), sqrt(2 a_b (length - goal_tolerance - s - T_v |v|)))
// so the speed obeys the lateral-acceleration limit a_lat on the path's curves and on the commanded
// curvature, is down to each curve's speed when it gets there and to 0 at the path's end, braking at a_b.
// T_v (speed_lag) is the vehicle's speed time constant: after a reference of 0 a first-order lag still
// covers T_v |v|, so the reference reaches 0 that much before the end.
#ifndef ROMEO_CORE_GUIDANCE_PURE_PURSUIT_H
#define ROMEO_CORE_GUIDANCE_PURE_PURSUIT_H

#include <Eigen/Core>

#include "romeo/core/guidance/path.h"

namespace romeo
{

/// A planar pose: map (m), REP-103 yaw (rad).
struct Pose2
{
  double x = 0.0, y = 0.0, yaw = 0.0;
};

struct PurePursuitConfig
{
  double lookahead_min = 2.5;             ///< m, L_d at standstill
  double lookahead_gain = 1.0;            ///< s, L_d growth per m/s of speed
  double lookahead_max = 8.0;             ///< m, L_d upper limit
  double max_curvature = 0.35;            ///< 1/m, tan(max_steering_angle) / wheelbase (config/vehicle.yaml)
  double max_speed = 2.0;                 ///< m/s
  double max_lateral_acceleration = 1.0;  ///< m/s^2, a_lat = v^2 |curvature|
  double braking_deceleration = 0.8;      ///< m/s^2, a_b: before curves and to the path's end
  double goal_tolerance = 0.2;            ///< m of path left at which the follower stops: done
  double speed_lag = 1.0;                 ///< s, T_v: speed_time_constant of config/vehicle.yaml
  double search_window = 5.0;             ///< m past the last progress in which the vehicle is looked for
                                          ///< (the first time: the whole path)

  /// Throws ConfigError naming the parameter (e.g. "lookahead_max: must be >= lookahead_min").
  void validate() const;
};

/// What the follower asks for at one time.
struct PursuitCommand
{
  double speed = 0.0;          ///< m/s
  double curvature = 0.0;      ///< 1/m, + left
  double progress = 0.0;       ///< m of the path behind the vehicle's projection (never decreases)
  double lookahead = 0.0;      ///< m, L_d used
  Eigen::Vector2d goal{ 0.0, 0.0 };  ///< map (m), the pursued point
  bool done = false;           ///< within goal_tolerance of the end: speed 0
};

/// Follows one path; state: the progress along it.
class PurePursuit
{
public:
  explicit PurePursuit(const PurePursuitConfig& config);  ///< validates

  /// A new path: progress back to 0.
  void setPath(const Polyline& path);
  bool hasPath() const { return !path_.empty(); }
  const Polyline& path() const { return path_; }

  /// Progress back to the path's start (the path is kept).
  void reset()
  {
    progress_ = 0.0;
    last_curvature_ = 0.0;
    located_ = false;
  }

  /// The command for the vehicle at pose (rear-axle middle, map) moving at speed (m/s, measured).
  PursuitCommand command(const Pose2& pose, double speed);

  /// The speed limit (m/s) of the path ahead of progress s, of the curvature gamma and of the measured
  /// speed v (formula above).
  double speedLimit(double s, double gamma, double v = 0.0) const;

private:
  PurePursuitConfig config_;
  Polyline path_;
  double progress_ = 0.0;
  double last_curvature_ = 0.0;  ///< held once done, as a stop holds the steering
  bool located_ = false;         ///< the vehicle has been found on the path once
};

}  // namespace romeo

#endif  // ROMEO_CORE_GUIDANCE_PURE_PURSUIT_H
