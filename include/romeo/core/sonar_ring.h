// A ring of ultrasonic sonars cast against a CastScene. Each sonar returns the nearest echo among rays
// sampled inside its cone (sensor frame: x along the cone axis). Surfaces hit at a large incidence
// angle reflect the pulse away (specular reflection) and give no echo with a configured probability.
// Ranges follow REP-117 (+inf no echo, -inf closer than range_min), as sensor_msgs/Range.
#ifndef ROMEO_CORE_SONAR_RING_H
#define ROMEO_CORE_SONAR_RING_H

#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

#include "romeo/core/cast_scene.h"
#include "romeo/core/random.h"

namespace romeo
{

/// One sonar model shared by every sensor of the ring. Defaults: Polaroid-class units (assumptions).
struct SonarConfig
{
  double field_of_view = 25.0 * M_PI / 180.0;  ///< rad, full cone angle (sensor_msgs/Range)
  double range_min = 0.15;                     ///< m
  double range_max = 6.0;                      ///< m
  double rate_hz = 10.0;                       ///< ring firings per second (all sensors at once)
  double noise_base = 0.01;                    ///< m: sigma = noise_base + noise_fraction * range
  double noise_fraction = 0.01;                ///< -
  int cone_rings = 2;                          ///< rays: 1 on the axis + 6k on ring k (19 for 2 rings)
  double specular_angle = 60.0 * M_PI / 180.0; ///< rad: beyond this incidence angle echoes may be lost
  double specular_probability = 1.0;           ///< chance that such an echo is lost, per ray

  void validate() const;
};

/// The ring: sensor mounts in base_link and counter-based noise. In the firing of epoch k, sonar i's
/// range noise is CounterNoise(seed).normal(k, i, 0) and the specular draw of its cone ray j is
/// uniform(k, i, 1 + j): functions of (seed, epoch, sonar, ray) only, drawn or not.
class SonarRing
{
public:
  /// config must have passed validate(); mounts are base_link -> sonar_i; seed: this ring's key.
  SonarRing(const SonarConfig& config, std::vector<Eigen::Isometry3d> mounts, std::uint64_t seed);

  /// Fires every sonar from the vehicle pose at epoch `epoch` (its SampleClock index); ranges[i] for
  /// sonar i (REP-117 values).
  void fire(const CastScene& scene, const Eigen::Isometry3d& world_from_base, std::int64_t epoch,
            std::vector<float>& ranges, int skip_owner = -1);

  /// Ray directions of one cone in the sensor frame (unit vectors).
  const std::vector<Eigen::Vector3d>& coneRays() const { return cone_; }
  const SonarConfig& config() const { return config_; }
  std::size_t size() const { return mounts_.size(); }

private:
  float ping(const CastScene& scene, const Eigen::Isometry3d& world_from_sonar, std::int64_t epoch,
             std::uint32_t sonar, int skip_owner);

  SonarConfig config_;
  std::vector<Eigen::Isometry3d> mounts_;
  std::vector<Eigen::Vector3d> cone_;
  double cos_specular_;
  CounterNoise noise_;
};

}  // namespace romeo

#endif  // ROMEO_CORE_SONAR_RING_H
