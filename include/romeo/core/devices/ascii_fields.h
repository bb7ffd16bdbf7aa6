// Strict, locale-independent field helpers for comma-separated ASCII lines (NMEA, the DCX line protocol,
// the DSP-3000's output): splitting, number syntax checks and fixed-point formatting.
#ifndef ROMEO_CORE_DEVICES_ASCII_FIELDS_H
#define ROMEO_CORE_DEVICES_ASCII_FIELDS_H

#include <cstdint>
#include <string>
#include <vector>

namespace romeo
{
namespace ascii
{

/// Splits body at every ',' (empty fields kept: "a,,b" gives 3 fields).
std::vector<std::string> splitFields(const std::string& body);

/// Parses a plain decimal "[-]digits[.digits]" (no '+', exponent, spaces, inf or nan; at least one
/// digit; at most 18 significant digits). Returns false, leaving value untouched, on anything else.
bool parseDecimal(const std::string& text, double& value);

/// Parses "[-]digits" into a signed 64-bit integer, rejecting overflow and any other character.
bool parseInteger(const std::string& text, std::int64_t& value);

/// Parses exactly `digits` decimal digits (no sign) into value.
bool parseFixedDigits(const std::string& text, std::size_t digits, int& value);

/// Formats value with `decimals` digits after the point, rounded to nearest, "C" locale, never "-0".
/// value must be finite.
std::string formatFixed(double value, int decimals);

}  // namespace ascii
}  // namespace romeo

#endif  // ROMEO_CORE_DEVICES_ASCII_FIELDS_H
