// Validation helpers shared by every core configuration struct.
// A failed check throws romeo::ConfigError whose message starts with the parameter's name, so the
// ROS layer can report "parameter 'wheelbase': must be > 0 (got -1)" and refuse to start.
#ifndef ROMEO_CORE_COMMON_CONFIG_CHECK_H
#define ROMEO_CORE_COMMON_CONFIG_CHECK_H

#include <stdexcept>
#include <string>

namespace romeo
{

/// Raised by every validate(): what() names the offending parameter.
class ConfigError : public std::invalid_argument
{
public:
  ConfigError(const std::string& param, const std::string& reason);
  /// The parameter's name as given to the check.
  const std::string& param() const { return param_; }

private:
  std::string param_;
};

/// Throws unless value is finite.
void requireFinite(const std::string& param, double value);
/// Throws unless value is finite and > 0.
void requirePositive(const std::string& param, double value);
/// Throws unless value is finite and >= 0.
void requireNonNegative(const std::string& param, double value);
/// Throws unless lo <= value <= hi (and finite).
void requireInRange(const std::string& param, double value, double lo, double hi);
/// Throws unless the string is non-empty.
void requireNonEmpty(const std::string& param, const std::string& value);

}  // namespace romeo

#endif  // ROMEO_CORE_COMMON_CONFIG_CHECK_H
