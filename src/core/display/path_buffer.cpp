#include "romeo/core/display/path_buffer.h"

#include <cmath>

#include "romeo/core/common/config_check.h"

namespace romeo
{

void PathConfig::validate() const
{
  // Two poses are the least that draw a line; the tip needs a committed pose behind it.
  if (max_poses < 2)
    throw ConfigError("max_poses", "must be >= 2 (got " + std::to_string(max_poses) + ")");
  requireNonNegative("min_spacing", min_spacing);
  requirePositive("publish_rate", publish_rate);
}

PathBuffer::PathBuffer(const PathConfig& config)
  : max_poses_(static_cast<std::size_t>(config.max_poses)), min_spacing_(config.min_spacing)
{
}

bool PathBuffer::add(const PathPose& pose)
{
  if (!std::isfinite(pose.stamp) || !pose.position.allFinite() || !pose.orientation.coeffs().allFinite())
    return false;
  if (!poses_.empty() && pose.stamp < poses_.back().stamp)
    clear();
  if (poses_.empty())
  {
    poses_.push_back(pose);
    tip_floating_ = false;
    return true;
  }
  // The anchor is the newest pose that stays: the tip replaces itself until it has moved far enough.
  const PathPose& anchor = tip_floating_ ? poses_[poses_.size() - 2] : poses_.back();
  const bool far_enough = (pose.position - anchor.position).norm() >= min_spacing_;
  if (tip_floating_)
    poses_.back() = pose;
  else
    poses_.push_back(pose);
  tip_floating_ = !far_enough;
  while (poses_.size() > max_poses_)
    poses_.pop_front();
  return true;
}

void PathBuffer::clear()
{
  poses_.clear();
  tip_floating_ = false;
}

}  // namespace romeo
