#include "romeo/core/laser_scanner.h"

#include <cmath>
#include <limits>

#include "romeo/core/config_check.h"

namespace romeo
{

void LaserConfig::validate() const
{
  requireInRange("angle_min", angle_min, -M_PI, M_PI);
  requireInRange("angle_max", angle_max, -M_PI, M_PI);
  if (!(angle_max > angle_min))
    throw ConfigError("angle_max", "must be greater than angle_min");
  if (beams < 2 || beams > 100000)
    throw ConfigError("beams", "must be within [2, 100000] (got " + std::to_string(beams) + ")");
  requirePositive("range_min", range_min);
  requirePositive("range_max", range_max);
  if (!(range_max > range_min))
    throw ConfigError("range_max", "must be greater than range_min");
  requireInRange("rate_hz", rate_hz, 0.1, 1000.0);
  requireNonNegative("range_noise", range_noise);
}

float rep117Range(bool hit, double range, double range_min, double range_max)
{
  if (!hit || range > range_max)
    return std::numeric_limits<float>::infinity();
  if (range < range_min)
    return -std::numeric_limits<float>::infinity();
  return static_cast<float>(range);
}

LaserScanner::LaserScanner(const LaserConfig& config, std::uint64_t seed) : config_(config), noise_(seed)
{
  beam_dirs_.reserve(config_.beams);
  for (int i = 0; i < config_.beams; ++i)
  {
    const double a = config_.angle_min + i * config_.increment();
    beam_dirs_.emplace_back(std::cos(a), std::sin(a), 0.0);
  }
}

void LaserScanner::scan(const CastScene& scene, const Eigen::Isometry3d& world_from_laser, std::int64_t epoch,
                        std::vector<float>& ranges, int skip_owner)
{
  ranges.resize(beam_dirs_.size());
  const Eigen::Vector3d origin = world_from_laser.translation();
  const Eigen::Matrix3d rot = world_from_laser.linear();
  for (std::size_t i = 0; i < beam_dirs_.size(); ++i)
  {
    const SurfaceHit h = scene.cast(origin, rot * beam_dirs_[i], config_.range_max, skip_owner);
    double r = h.range;
    if (h.hit && config_.range_noise > 0.0)
      r = std::max(0.0, r + config_.range_noise * noise_.normal(epoch, static_cast<std::uint32_t>(i), 0));
    ranges[i] = rep117Range(h.hit, r, config_.range_min, config_.range_max);
  }
}

}  // namespace romeo
