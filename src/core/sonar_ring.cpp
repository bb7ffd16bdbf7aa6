#include "romeo/core/sonar_ring.h"

#include <cmath>
#include <limits>

#include "romeo/core/config_check.h"
#include "romeo/core/laser_scanner.h"

namespace romeo
{

void SonarConfig::validate() const
{
  requireInRange("field_of_view", field_of_view, 1e-3, M_PI * 0.9);
  requirePositive("range_min", range_min);
  requirePositive("range_max", range_max);
  if (!(range_max > range_min))
    throw ConfigError("range_max", "must be greater than range_min");
  requireInRange("rate_hz", rate_hz, 0.1, 1000.0);
  requireNonNegative("noise_base", noise_base);
  requireNonNegative("noise_fraction", noise_fraction);
  if (cone_rings < 0 || cone_rings > 20)
    throw ConfigError("cone_rings", "must be within [0, 20] (got " + std::to_string(cone_rings) + ")");
  requireInRange("specular_angle", specular_angle, 0.0, M_PI / 2.0);
  requireInRange("specular_probability", specular_probability, 0.0, 1.0);
}

SonarRing::SonarRing(const SonarConfig& config, std::vector<Eigen::Isometry3d> mounts, std::uint64_t seed)
  : config_(config), mounts_(std::move(mounts)), cos_specular_(std::cos(config.specular_angle)), noise_(seed)
{
  // Concentric rings, evenly spaced in angle off the axis, so the cone is covered to its edge.
  cone_.emplace_back(1.0, 0.0, 0.0);
  const double half = 0.5 * config_.field_of_view;
  for (int k = 1; k <= config_.cone_rings; ++k)
  {
    const double off = half * k / config_.cone_rings;
    const int n = 6 * k;
    for (int j = 0; j < n; ++j)
    {
      const double az = 2.0 * M_PI * j / n;
      cone_.emplace_back(std::cos(off), std::sin(off) * std::cos(az), std::sin(off) * std::sin(az));
    }
  }
}

float SonarRing::ping(const CastScene& scene, const Eigen::Isometry3d& world_from_sonar, std::int64_t epoch,
                      std::uint32_t sonar, int skip_owner)
{
  const Eigen::Vector3d origin = world_from_sonar.translation();
  const Eigen::Matrix3d rot = world_from_sonar.linear();
  double nearest = std::numeric_limits<double>::infinity();
  for (std::size_t j = 0; j < cone_.size(); ++j)
  {
    const Eigen::Vector3d dir = rot * cone_[j];
    const SurfaceHit h = scene.cast(origin, dir, std::min(nearest, config_.range_max), skip_owner);
    if (!h.hit || h.range >= nearest)
      continue;
    // Incidence angle between the ray and the surface normal: grazing hits reflect away.
    const bool grazing = -dir.dot(h.normal) < cos_specular_;
    if (grazing && config_.specular_probability > 0.0 &&
        noise_.uniform(epoch, sonar, static_cast<std::uint32_t>(1 + j)) < config_.specular_probability)
      continue;
    nearest = h.range;
  }
  if (!std::isfinite(nearest))
    return std::numeric_limits<float>::infinity();
  const double sigma = config_.noise_base + config_.noise_fraction * nearest;
  const double r = std::max(0.0, nearest + sigma * noise_.normal(epoch, sonar, 0));
  return rep117Range(true, r, config_.range_min, config_.range_max);
}

void SonarRing::fire(const CastScene& scene, const Eigen::Isometry3d& world_from_base, std::int64_t epoch,
                     std::vector<float>& ranges, int skip_owner)
{
  ranges.resize(mounts_.size());
  for (std::size_t i = 0; i < mounts_.size(); ++i)
    ranges[i] = ping(scene, world_from_base * mounts_[i], epoch, static_cast<std::uint32_t>(i), skip_owner);
}

}  // namespace romeo
