#include "romeo/core/devices/nmea/nmea.h"

#include "romeo/core/common/config_check.h"
#include "romeo/core/devices/ascii_fields.h"

namespace romeo
{
namespace nmea
{
namespace
{
using Fields = std::vector<std::string>;

// Every strict reader below accepts an empty field as "absent" and returns false only for a present
// field with the wrong syntax or range, so one bad field the fix uses rejects the whole sentence.
// Fields the fix does not use go through the lenient readers (Tolerant), which leave a malformed
// field empty and count it instead: receivers differ in those (SkyTraq prints a negative GST
// orientation, u-blox a GST RMS of 228650 before convergence) and none of it may cost a fix.

/// Counts the unused fields left empty because they were malformed.
struct Tolerant
{
  std::uint64_t dropped = 0;

  void number(const std::string& f, std::optional<double>& out, bool allow_negative)
  {
    double v = 0.0;
    if (f.empty())
      return;
    if (ascii::parseDecimal(f, v) && (allow_negative || v >= 0.0))
      out = v;
    else
      ++dropped;
  }
  void integer(const std::string& f, int max_value, std::optional<int>& out)
  {
    std::int64_t v = 0;
    if (f.empty())
      return;
    if (ascii::parseInteger(f, v) && v >= 0 && v <= max_value)
      out = static_cast<int>(v);
    else
      ++dropped;
  }
  void letter(const std::string& f, const char* allowed, char& out)
  {
    out = '\0';
    if (f.empty())
      return;
    for (const char* a = allowed; *a && f.size() == 1; ++a)
      if (f[0] == *a)
      {
        out = f[0];
        return;
      }
    ++dropped;
  }
};

bool readTime(const std::string& f, std::optional<double>& out)
{
  if (f.empty())
    return true;
  // hhmmss or hhmmss.s+; receivers differ in the number of decimals (the Garmin 17N prints none).
  if (f.size() < 6 || (f.size() > 6 && (f[6] != '.' || f.size() == 7)))
    return false;
  int hh = 0, mm = 0;
  double ss = 0.0;
  if (!ascii::parseFixedDigits(f.substr(0, 2), 2, hh) || !ascii::parseFixedDigits(f.substr(2, 2), 2, mm))
    return false;
  const std::string sec = f.substr(4);
  if (sec[0] < '0' || sec[0] > '9' || sec[1] < '0' || sec[1] > '9' || !ascii::parseDecimal(sec, ss))
    return false;
  if (hh > 23 || mm > 59 || ss >= 61.0)  // 60.x: leap second
    return false;
  out = hh * 3600.0 + mm * 60.0 + ss;
  return true;
}

// ddmm.mmmm (int_digits 4) or dddmm.mmmm (5) plus the hemisphere letter; any number of decimals
// (Trimble prints 8).
bool readAngle(const std::string& f, const std::string& hemi, std::size_t int_digits, char pos,
               char neg, double limit, std::optional<double>& out)
{
  if (f.empty() && hemi.empty())
    return true;
  if (f.empty() || hemi.size() != 1 || (hemi[0] != pos && hemi[0] != neg))
    return false;
  const auto dot = f.find('.');
  if ((dot == std::string::npos ? f.size() : dot) != int_digits)
    return false;
  int deg = 0;
  double minutes = 0.0;
  if (!ascii::parseFixedDigits(f.substr(0, int_digits - 2), int_digits - 2, deg))
    return false;
  const std::string min = f.substr(int_digits - 2);
  if (min[0] < '0' || min[0] > '9' || !ascii::parseDecimal(min, minutes) || minutes >= 60.0)
    return false;
  const double value = deg + minutes / 60.0;
  if (value > limit)
    return false;
  out = (hemi[0] == neg) ? -value : value;
  return true;
}

bool readDouble(const std::string& f, std::optional<double>& out, bool allow_negative = true)
{
  if (f.empty())
    return true;
  double v = 0.0;
  if (!ascii::parseDecimal(f, v) || (!allow_negative && v < 0.0))
    return false;
  out = v;
  return true;
}

bool readInt(const std::string& f, int max_value, std::optional<int>& out)
{
  if (f.empty())
    return true;
  std::int64_t v = 0;
  if (!ascii::parseInteger(f, v) || v < 0 || v > max_value)
    return false;
  out = static_cast<int>(v);
  return true;
}

// A unit or reference letter after a value: either the expected letter or empty.
bool unitLetter(const std::string& f, char expected)
{
  return f.empty() || (f.size() == 1 && f[0] == expected);
}

bool readChar(const std::string& f, const char* allowed, char& out)
{
  if (f.empty())
  {
    out = '\0';
    return true;
  }
  if (f.size() != 1)
    return false;
  for (const char* a = allowed; *a; ++a)
    if (f[0] == *a)
    {
      out = f[0];
      return true;
    }
  return false;
}

bool readSpeed(const std::string& f, double unit, std::optional<double>& out)
{
  std::optional<double> raw;
  if (!readDouble(f, raw, false))
    return false;
  if (raw)
    out = *raw * unit;
  return true;
}

constexpr const char* kModes = "ADEFMNPRS";

// Standard field counts (address included); more are accepted and the extras ignored.
constexpr std::size_t kGgaFields = 15, kRmcFields = 12, kVtgFields = 9, kGstFields = 9;

DecodeStatus decodeGga(const Fields& f, Gga& g, Tolerant& t)
{
  if (f.size() < kGgaFields)
    return DecodeStatus::BadFieldCount;
  std::optional<int> quality;
  const bool ok = readTime(f[1], g.time) && readAngle(f[2], f[3], 4, 'N', 'S', 90.0, g.latitude) &&
                  readAngle(f[4], f[5], 5, 'E', 'W', 180.0, g.longitude) && readInt(f[6], 9, quality) &&
                  quality.has_value() && readDouble(f[8], g.hdop, false) && readDouble(f[9], g.altitude) &&
                  unitLetter(f[10], 'M') && readDouble(f[11], g.geoid_separation) && unitLetter(f[12], 'M');
  if (!ok)
    return DecodeStatus::BadField;
  g.quality = *quality;
  t.integer(f[7], 99, g.satellites);
  t.number(f[13], g.dgps_age, false);
  t.integer(f[14], 9999, g.station_id);
  return DecodeStatus::Decoded;
}

DecodeStatus decodeRmc(const Fields& f, Rmc& r, Tolerant& t)
{
  if (f.size() < kRmcFields)
    return DecodeStatus::BadFieldCount;
  if (f[2] != "A" && f[2] != "V")
    return DecodeStatus::BadField;
  r.valid = (f[2] == "A");
  const bool ok = readTime(f[1], r.time) && readAngle(f[3], f[4], 4, 'N', 'S', 90.0, r.latitude) &&
                  readAngle(f[5], f[6], 5, 'E', 'W', 180.0, r.longitude) &&
                  readSpeed(f[7], kKnotToMps, r.speed) && readDouble(f[8], r.course, false);
  if (!ok)
    return DecodeStatus::BadField;
  // The mode letter is used (D marks differential corrections in an RMC-only epoch).
  if (f.size() > 12 && !readChar(f[12], kModes, r.mode))
    return DecodeStatus::BadField;
  if (!f[9].empty())
  {
    int dd = 0, mm = 0, yy = 0;
    if (f[9].size() == 6 && ascii::parseFixedDigits(f[9].substr(0, 2), 2, dd) && ascii::parseFixedDigits(f[9].substr(2, 2), 2, mm) &&
        ascii::parseFixedDigits(f[9].substr(4, 2), 2, yy) && dd >= 1 && dd <= 31 && mm >= 1 && mm <= 12)
      r.date = Date{ dd, mm, yy >= 80 ? 1900 + yy : 2000 + yy };
    else
      ++t.dropped;
  }
  // Magnetic variation: value and E/W, both present or both empty.
  if (!f[10].empty() || !f[11].empty())
  {
    double v = 0.0;
    if (!f[10].empty() && ascii::parseDecimal(f[10], v) && v >= 0.0 && v <= 180.0 && (f[11] == "E" || f[11] == "W"))
      r.magnetic_variation = (f[11] == "W") ? -v : v;
    else
      ++t.dropped;
  }
  if (f.size() > 13)
    t.letter(f[13], "SCUV", r.nav_status);
  return DecodeStatus::Decoded;
}

DecodeStatus decodeVtg(const Fields& f, Vtg& v, Tolerant& t)
{
  if (f.size() < kVtgFields)
    return DecodeStatus::BadFieldCount;
  const bool ok = readDouble(f[1], v.course_true, false) && unitLetter(f[2], 'T') &&
                  readSpeed(f[5], kKnotToMps, v.speed) && unitLetter(f[6], 'N') &&
                  readSpeed(f[7], kKmhToMps, v.speed_kmh_field) && unitLetter(f[8], 'K');
  if (!ok)
    return DecodeStatus::BadField;
  t.number(f[3], v.course_magnetic, false);
  if (!unitLetter(f[4], 'M'))
    ++t.dropped;
  if (f.size() > 9)
    t.letter(f[9], kModes, v.mode);
  // The km/h field stands in when a receiver leaves the knots field empty.
  if (!v.speed && v.speed_kmh_field)
    v.speed = v.speed_kmh_field;
  return DecodeStatus::Decoded;
}

DecodeStatus decodeGst(const Fields& f, Gst& g, Tolerant& t)
{
  if (f.size() < kGstFields)
    return DecodeStatus::BadFieldCount;
  const bool ok = readTime(f[1], g.time) && readDouble(f[6], g.sigma_latitude, false) &&
                  readDouble(f[7], g.sigma_longitude, false) && readDouble(f[8], g.sigma_altitude, false);
  if (!ok)
    return DecodeStatus::BadField;
  t.number(f[2], g.rms, false);
  t.number(f[3], g.sigma_major, false);
  t.number(f[4], g.sigma_minor, false);
  // Kept as printed: negative (SkyTraq: -8.2) or beyond 180 (Septentrio: 317.7) both occur.
  t.number(f[5], g.orientation, true);
  return DecodeStatus::Decoded;
}

bool isUpperAlnum(char c)
{
  return (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
}

template <typename T>
DecodeStatus decodeInto(DecodeStatus (*fn)(const Fields&, T&, Tolerant&), const Fields& f, const std::string& talker,
                        Sentence& out, std::uint64_t* tolerated)
{
  T value;
  value.talker = talker;
  Tolerant t;
  const DecodeStatus s = fn(f, value, t);
  if (s == DecodeStatus::Decoded)
  {
    out = value;
    if (tolerated)
      *tolerated += t.dropped;
  }
  return s;
}
}  // namespace

bool isSatelliteTalker(const std::string& talker)
{
  for (const char* t : { "GP", "GN", "GL", "GA", "GB", "BD", "GQ", "GI" })
    if (talker == t)
      return true;
  return false;
}

void ParserConfig::validate() const
{
  requireInRange("max_line_length", static_cast<double>(max_line_length), 16.0, 8192.0);
}

DecodeStatus decodeBody(const std::string& body, const ParserConfig& config, Sentence& out, std::uint64_t* tolerated)
{
  const Fields f = ascii::splitFields(body);
  const std::string& address = f[0];
  if (address.empty())
    return DecodeStatus::BadAddress;
  for (char c : address)
    if (!isUpperAlnum(c))
      return DecodeStatus::BadAddress;
  if (address[0] == 'P')
    return DecodeStatus::Ignored;  // proprietary ($PGRME, $PUBX, $PSTI, ...): well-formed, not ours
  if (address.size() != 5)
    return DecodeStatus::Ignored;  // vendor sentences outside the TTSSS scheme ($GYOACC, $SNRSTAT)
  const std::string talker = address.substr(0, 2);
  const std::string type = address.substr(2);
  const bool ours = type == "GGA" || type == "RMC" || type == "VTG" || type == "GST";
  if (!ours || !(config.accept_any_talker || isSatelliteTalker(talker)))
    return DecodeStatus::Ignored;
  if (type == "GGA")
    return decodeInto(decodeGga, f, talker, out, tolerated);
  if (type == "RMC")
    return decodeInto(decodeRmc, f, talker, out, tolerated);
  if (type == "VTG")
    return decodeInto(decodeVtg, f, talker, out, tolerated);
  return decodeInto(decodeGst, f, talker, out, tolerated);
}

Parser::Parser(const ParserConfig& config) : config_(config), lines_(config.max_line_length)
{
}

std::vector<Sentence> Parser::feed(const char* data, std::size_t size)
{
  return lines_.feed(data, size, [this](const std::string& body, Sentence& s) {
    std::uint64_t dropped = 0;
    const DecodeStatus status = decodeBody(body, config_, s, &dropped);
    if (status == DecodeStatus::Decoded && dropped > 0)
      ++lines_.counts().tolerated;
    return status;
  });
}

}  // namespace nmea
}  // namespace romeo
