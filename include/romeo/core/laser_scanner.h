// A planar scanning laser (SICK LMS 200 class) cast against a CastScene. Sensor frame: x along the centre
// beam, z up; beams counter-clockwise from angle_min (sensor_msgs/LaserScan). Ranges follow REP-117:
// +inf no return within range_max, -inf closer than range_min.
#ifndef ROMEO_CORE_LASER_SCANNER_H
#define ROMEO_CORE_LASER_SCANNER_H

#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

#include "romeo/core/cast_scene.h"
#include "romeo/core/random.h"

namespace romeo
{

/// Field of view, resolution, range and noise of the laser. Defaults: SICK LMS 200, 180 deg at 0.5 deg.
struct LaserConfig
{
  double angle_min = -M_PI / 2.0;  ///< rad, first beam
  double angle_max = M_PI / 2.0;   ///< rad, last beam
  int beams = 361;                 ///< number of beams (angle_max - angle_min) / (beams - 1) apart
  double range_min = 0.1;          ///< m
  double range_max = 30.0;         ///< m
  double rate_hz = 10.0;           ///< scans per second
  double range_noise = 0.01;       ///< m, sigma of Gaussian range noise

  void validate() const;
  /// Angle between beams (rad).
  double increment() const { return (angle_max - angle_min) / (beams - 1); }
};

/// Casts scans. The noise of beam i in the scan of epoch k is CounterNoise(seed).normal(k, i, 0): a
/// function of (seed, epoch, beam) only, so scans not taken leave no trace on the ones that are.
class LaserScanner
{
public:
  /// config must have passed validate(); seed: this laser's key (sensorSeed(seed, robot, laser stream)).
  LaserScanner(const LaserConfig& config, std::uint64_t seed);

  /// The scan of epoch `epoch` (its SampleClock index) from the sensor pose (world frame); skip_owner is
  /// the scanning vehicle's body.
  void scan(const CastScene& scene, const Eigen::Isometry3d& world_from_laser, std::int64_t epoch,
            std::vector<float>& ranges, int skip_owner = -1);

  const LaserConfig& config() const { return config_; }

private:
  LaserConfig config_;
  std::vector<Eigen::Vector3d> beam_dirs_;  // unit vectors in the sensor frame
  CounterNoise noise_;
};

/// The REP-117 value of a measured range: -inf below range_min, +inf above range_max or without a hit.
float rep117Range(bool hit, double range, double range_min, double range_max);

}  // namespace romeo

#endif  // ROMEO_CORE_LASER_SCANNER_H
