#include "romeo/core/devices/nmea/nmea_encode.h"

#include <cmath>
#include <cstdint>
#include <cstdio>

#include "romeo/core/common/config_check.h"
#include "romeo/core/devices/ascii_fields.h"

namespace romeo
{
namespace nmea
{
namespace
{
std::int64_t pow10i(int n)
{
  std::int64_t p = 1;
  while (n-- > 0)
    p *= 10;
  return p;
}

// Zero-padded unsigned integer of at least `width` digits.
std::string padded(std::int64_t v, int width)
{
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%0*lld", width, static_cast<long long>(v));
  return buf;
}

// Integer-part digits and `decimals` fraction digits of a value scaled by 10^decimals.
std::string fixedFromScaled(std::int64_t scaled, int int_width, int decimals)
{
  const std::int64_t p = pow10i(decimals);
  std::string s = padded(scaled / p, int_width);
  if (decimals > 0)
    s += "." + padded(scaled % p, decimals);
  return s;
}

std::string formatAngle(double deg, int deg_width, int minute_decimals, char pos, char neg)
{
  if (!std::isfinite(deg))
    return ",";
  // Round once, in units of 10^-d minutes, then split: rounding the minutes separately can print
  // "60.0000" (e.g. 52.99999999 deg) which no parser accepts.
  const std::int64_t per_minute = pow10i(minute_decimals);
  const std::int64_t total = std::llround(std::fabs(deg) * 60.0 * static_cast<double>(per_minute));
  const std::int64_t per_degree = 60 * per_minute;
  const std::int64_t d = total / per_degree;
  const std::int64_t m = total % per_degree;
  const char hemi = (deg < 0.0 && total != 0) ? neg : pos;
  return padded(d, deg_width) + fixedFromScaled(m, 2, minute_decimals) + "," + hemi;
}

std::string opt(const std::optional<double>& v, int decimals)
{
  return (v && std::isfinite(*v)) ? ascii::formatFixed(*v, decimals) : std::string();
}

bool has(const std::optional<double>& v)
{
  return v && std::isfinite(*v);
}

// Speeds are magnitudes on the wire (speed over ground), printed in the sentence's unit.
std::string optSpeed(const std::optional<double>& v, double unit, int decimals)
{
  return has(v) ? ascii::formatFixed(std::fabs(*v) / unit, decimals) : std::string();
}

std::string optChar(char c)
{
  return c == '\0' ? std::string() : std::string(1, c);
}

void requireDecimals(const char* name, int value, int hi)
{
  requireInRange(name, value, 0.0, hi);
}
}  // namespace

void EncodeOptions::validate() const
{
  requireDecimals("time_decimals", time_decimals, 3);
  requireInRange("minute_decimals", minute_decimals, 1.0, 7.0);
  requireDecimals("hdop_decimals", hdop_decimals, 3);
  requireDecimals("altitude_decimals", altitude_decimals, 4);
  requireDecimals("speed_decimals", speed_decimals, 4);
  requireDecimals("course_decimals", course_decimals, 4);
  requireDecimals("sigma_decimals", sigma_decimals, 4);
}

std::string formatLatitude(double deg, int minute_decimals)
{
  return formatAngle(deg, 2, minute_decimals, 'N', 'S');
}

std::string formatLongitude(double deg, int minute_decimals)
{
  return formatAngle(deg, 3, minute_decimals, 'E', 'W');
}

std::string formatTime(double seconds_of_day, int decimals)
{
  if (!std::isfinite(seconds_of_day))
    return std::string();
  const std::int64_t p = pow10i(decimals);
  const std::int64_t day = 86400 * p;
  std::int64_t t = std::llround(seconds_of_day * static_cast<double>(p)) % day;
  if (t < 0)
    t += day;
  const std::int64_t hh = t / (3600 * p);
  const std::int64_t mm = (t / (60 * p)) % 60;
  const std::int64_t ss = t % (60 * p);
  return padded(hh, 2) + padded(mm, 2) + fixedFromScaled(ss, 2, decimals);
}

std::string ggaBody(const Gga& g, const EncodeOptions& o)
{
  std::string b = g.talker + "GGA,";
  b += (g.time ? formatTime(*g.time, o.time_decimals) : std::string()) + ",";
  b += (has(g.latitude) ? formatLatitude(*g.latitude, o.minute_decimals) : std::string(",")) + ",";
  b += (has(g.longitude) ? formatLongitude(*g.longitude, o.minute_decimals) : std::string(",")) + ",";
  b += std::to_string(g.quality) + ",";
  b += (g.satellites ? padded(*g.satellites, 2) : std::string()) + ",";
  b += opt(g.hdop, o.hdop_decimals) + ",";
  b += opt(g.altitude, o.altitude_decimals) + (has(g.altitude) ? ",M," : ",,");
  b += opt(g.geoid_separation, o.altitude_decimals) + (has(g.geoid_separation) ? ",M," : ",,");
  b += opt(g.dgps_age, o.altitude_decimals) + ",";
  b += g.station_id ? padded(*g.station_id, 4) : std::string();
  return b;
}

std::string encodeGga(const Gga& gga, const EncodeOptions& options)
{
  return frame(ggaBody(gga, options));
}

std::string encodeGgaNoFix(const std::string& talker, const std::optional<double>& time,
                           const EncodeOptions& options)
{
  Gga g;
  g.talker = talker;
  g.time = time;
  g.quality = 0;
  g.satellites = 0;
  return encodeGga(g, options);
}

std::string encodeRmc(const Rmc& r, const EncodeOptions& o)
{
  std::string b = r.talker + "RMC,";
  b += (r.time ? formatTime(*r.time, o.time_decimals) : std::string()) + ",";
  b += std::string(r.valid ? "A" : "V") + ",";
  b += (has(r.latitude) ? formatLatitude(*r.latitude, o.minute_decimals) : std::string(",")) + ",";
  b += (has(r.longitude) ? formatLongitude(*r.longitude, o.minute_decimals) : std::string(",")) + ",";
  b += optSpeed(r.speed, kKnotToMps, o.speed_decimals) + ",";
  b += opt(r.course, o.course_decimals) + ",";
  if (r.date)
    b += padded(r.date->day, 2) + padded(r.date->month, 2) + padded(r.date->year % 100, 2);
  b += ",";
  if (has(r.magnetic_variation))
  {
    // A variation that prints as zero gets E, so that decoding and re-encoding cannot flip it.
    const std::string mv = ascii::formatFixed(std::fabs(*r.magnetic_variation), o.course_decimals);
    const bool zero = mv.find_first_not_of("0.") == std::string::npos;
    b += mv + ((*r.magnetic_variation < 0.0 && !zero) ? ",W" : ",E");
  }
  else
    b += ",";
  // Field count follows the record: mode makes 13 fields, nav status 14 (mode then required).
  if (r.mode != '\0' || r.nav_status != '\0')
    b += "," + optChar(r.mode == '\0' ? 'N' : r.mode);
  if (r.nav_status != '\0')
    b += "," + optChar(r.nav_status);
  return frame(b);
}

std::string encodeVtg(const Vtg& v, const EncodeOptions& o)
{
  std::string b = v.talker + "VTG,";
  b += opt(v.course_true, o.course_decimals) + ",T,";
  b += opt(v.course_magnetic, o.course_decimals) + ",M,";
  b += optSpeed(v.speed, kKnotToMps, o.speed_decimals) + ",N,";
  b += optSpeed(has(v.speed_kmh_field) ? v.speed_kmh_field : v.speed, kKmhToMps, o.speed_decimals) + ",K";
  if (v.mode != '\0')
    b += "," + optChar(v.mode);
  return frame(b);
}

std::string encodeGst(const Gst& g, const EncodeOptions& o)
{
  std::string b = g.talker + "GST,";
  b += (g.time ? formatTime(*g.time, o.time_decimals) : std::string()) + ",";
  b += opt(g.rms, o.sigma_decimals) + ",";
  b += opt(g.sigma_major, o.sigma_decimals) + ",";
  b += opt(g.sigma_minor, o.sigma_decimals) + ",";
  b += opt(g.orientation, o.course_decimals) + ",";
  b += opt(g.sigma_latitude, o.sigma_decimals) + ",";
  b += opt(g.sigma_longitude, o.sigma_decimals) + ",";
  b += opt(g.sigma_altitude, o.sigma_decimals);
  return frame(b);
}

std::string encode(const Sentence& s, const EncodeOptions& o)
{
  if (const auto* g = std::get_if<Gga>(&s))
    return encodeGga(*g, o);
  if (const auto* r = std::get_if<Rmc>(&s))
    return encodeRmc(*r, o);
  if (const auto* v = std::get_if<Vtg>(&s))
    return encodeVtg(*v, o);
  return encodeGst(std::get<Gst>(s), o);
}

}  // namespace nmea
}  // namespace romeo
