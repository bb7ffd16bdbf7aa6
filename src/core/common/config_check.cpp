#include "romeo/core/common/config_check.h"

#include <cmath>
#include <sstream>

namespace romeo
{
namespace
{
std::string describe(double value)
{
  std::ostringstream os;
  os << value;
  return os.str();
}
}  // namespace

ConfigError::ConfigError(const std::string& param, const std::string& reason)
  : std::invalid_argument("parameter '" + param + "': " + reason), param_(param)
{
}

void requireFinite(const std::string& param, double value)
{
  if (!std::isfinite(value))
    throw ConfigError(param, "must be a finite number (got " + describe(value) + ")");
}

void requirePositive(const std::string& param, double value)
{
  requireFinite(param, value);
  if (!(value > 0.0))
    throw ConfigError(param, "must be > 0 (got " + describe(value) + ")");
}

void requireNonNegative(const std::string& param, double value)
{
  requireFinite(param, value);
  if (value < 0.0)
    throw ConfigError(param, "must be >= 0 (got " + describe(value) + ")");
}

void requireInRange(const std::string& param, double value, double lo, double hi)
{
  requireFinite(param, value);
  if (value < lo || value > hi)
    throw ConfigError(param, "must be within [" + describe(lo) + ", " + describe(hi) + "] (got " +
                                 describe(value) + ")");
}

void requireNonEmpty(const std::string& param, const std::string& value)
{
  if (value.empty())
    throw ConfigError(param, "must not be empty");
}

}  // namespace romeo
