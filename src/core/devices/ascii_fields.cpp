#include "romeo/core/devices/ascii_fields.h"

#include <charconv>
#include <cmath>

namespace romeo
{
namespace ascii
{

std::vector<std::string> splitFields(const std::string& body)
{
  std::vector<std::string> fields;
  std::string::size_type start = 0;
  while (true)
  {
    const auto comma = body.find(',', start);
    if (comma == std::string::npos)
    {
      fields.push_back(body.substr(start));
      return fields;
    }
    fields.push_back(body.substr(start, comma - start));
    start = comma + 1;
  }
}

bool parseDecimal(const std::string& text, double& value)
{
  // The syntax is checked by hand because std::from_chars also takes "inf", "nan" and exponents,
  // which no field of these protocols may contain; from_chars then gives the correctly rounded
  // value independent of the process locale (strtod is not).
  std::size_t i = 0;
  if (i < text.size() && text[i] == '-')
    ++i;
  std::size_t digits = 0;
  bool dot = false;
  for (; i < text.size(); ++i)
  {
    const char c = text[i];
    if (c >= '0' && c <= '9')
      ++digits;
    else if (c == '.' && !dot)
      dot = true;
    else
      return false;
  }
  if (digits == 0 || digits > 18)
    return false;
  double v = 0.0;
  const auto res = std::from_chars(text.data(), text.data() + text.size(), v);
  if (res.ec != std::errc() || res.ptr != text.data() + text.size() || !std::isfinite(v))
    return false;
  value = v;
  return true;
}

bool parseInteger(const std::string& text, std::int64_t& value)
{
  if (text.empty() || text == "-")
    return false;
  for (std::size_t i = (text[0] == '-') ? 1 : 0; i < text.size(); ++i)
    if (text[i] < '0' || text[i] > '9')
      return false;
  std::int64_t v = 0;
  const auto res = std::from_chars(text.data(), text.data() + text.size(), v);
  if (res.ec != std::errc() || res.ptr != text.data() + text.size())
    return false;  // overflow lands here (errc::result_out_of_range)
  value = v;
  return true;
}

bool parseFixedDigits(const std::string& text, std::size_t digits, int& value)
{
  if (text.size() != digits)
    return false;
  int v = 0;
  for (char c : text)
  {
    if (c < '0' || c > '9')
      return false;
    v = v * 10 + (c - '0');
  }
  value = v;
  return true;
}

std::string formatFixed(double value, int decimals)
{
  // to_chars, unlike printf, ignores the process locale: the decimal point is always '.'.
  char buf[512];
  const auto res = std::to_chars(buf, buf + sizeof(buf), value, std::chars_format::fixed, decimals);
  if (res.ec != std::errc())
    return std::string();
  std::string s(buf, res.ptr);
  // A value that rounds to zero prints as "-0.00" for small negatives; the sign means nothing
  // there and would break byte-exact re-encoding.
  if (!s.empty() && s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos)
    s.erase(0, 1);
  return s;
}

}  // namespace ascii
}  // namespace romeo
