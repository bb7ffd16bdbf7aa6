#include "romeo/core/serial/backoff.h"

#include <algorithm>

#include "romeo/core/common/config_check.h"

namespace romeo
{

void BackoffConfig::validate() const
{
  requirePositive("retry_initial", retry_initial);
  requirePositive("retry_max", retry_max);
  if (retry_max < retry_initial)
    throw ConfigError("retry_max", "must be >= retry_initial");
  requireInRange("retry_factor", retry_factor, 1.0, 10.0);
}

Backoff::Backoff(const BackoffConfig& config) : config_(config), delay_(config.retry_initial)
{
}

double Backoff::next()
{
  const double d = delay_;
  delay_ = std::min(config_.retry_max, delay_ * config_.retry_factor);
  ++failures_;
  return d;
}

void Backoff::reset()
{
  delay_ = config_.retry_initial;
  failures_ = 0;
}

}  // namespace romeo
