#include "romeo/core/devices/nmea/nmea_gps.h"

#include <cmath>
#include <cstdint>

#include "romeo/core/common/config_check.h"

namespace romeo
{
namespace
{
constexpr double kDay = 86400.0;
constexpr double kDegToRad = M_PI / 180.0;

// Civil date of a day count since 1970-01-01 (proleptic Gregorian): shift the year to start in March
// so the leap day is the year's last, then split into 400-year eras of 146097 days.
nmea::Date civilFromDays(std::int64_t days)
{
  const std::int64_t z = days + 719468;  // days since 0000-03-01
  const std::int64_t era = (z >= 0 ? z : z - 146096) / 146097;
  const std::int64_t doe = z - era * 146097;                              // [0, 146096]
  const std::int64_t yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;  // [0, 399]
  const std::int64_t doy = doe - (365 * yoe + yoe / 4 - yoe / 100);       // [0, 365], from March 1
  const std::int64_t mp = (5 * doy + 2) / 153;                            // [0, 11], March = 0
  nmea::Date d;
  d.day = static_cast<int>(doy - (153 * mp + 2) / 5 + 1);
  d.month = static_cast<int>(mp < 10 ? mp + 3 : mp - 9);
  d.year = static_cast<int>(yoe + era * 400 + (d.month <= 2 ? 1 : 0));
  return d;
}
}  // namespace

int ggaQualityOf(GpsFixType type)
{
  switch (type)
  {
    case GpsFixType::kStandalone:
      return 1;
    case GpsFixType::kSbas:
      return 9;
    case GpsFixType::kDgps:
      return 2;
    case GpsFixType::kRtk:
      return 4;
    case GpsFixType::kNoFix:
      break;
  }
  return 0;
}

GpsFixType fixTypeOfQuality(int quality)
{
  switch (quality)
  {
    case 0:
      return GpsFixType::kNoFix;
    case 2:
      return GpsFixType::kDgps;
    case 4:
    case 5:
      return GpsFixType::kRtk;
    case 9:
      return GpsFixType::kSbas;
    default:
      return GpsFixType::kStandalone;
  }
}

double utcTimeOfDay(double unix_s)
{
  const double t = std::fmod(unix_s, kDay);
  return t < 0.0 ? t + kDay : t;
}

nmea::Date utcDate(double unix_s)
{
  return civilFromDays(static_cast<std::int64_t>(std::floor(unix_s / kDay)));
}

double stampFromTimeOfDay(double tod, double reference)
{
  const double midnight = std::floor(reference / kDay) * kDay;
  double best = midnight + tod;
  for (double candidate : { midnight - kDay + tod, midnight + kDay + tod })
    if (std::fabs(candidate - reference) < std::fabs(best - reference))
      best = candidate;
  return best;
}

void NmeaOutputConfig::validate() const
{
  if (talker.size() != 2 || talker.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZ") != std::string::npos)
    throw ConfigError("talker", "must be two upper-case letters, e.g. GP or GN (got '" + talker + "')");
  encodeOptions().validate();
  requireFinite("geoid_separation", geoid_separation);
  if (satellites < 0 || satellites > 99)
    throw ConfigError("satellites", "must be within [0, 99] (got " + std::to_string(satellites) + ")");
  sigmas.validate();
}

nmea::EncodeOptions NmeaOutputConfig::encodeOptions() const
{
  nmea::EncodeOptions o;
  o.minute_decimals = minute_decimals;
  o.speed_decimals = speed_decimals;
  o.course_decimals = course_decimals;
  o.sigma_decimals = sigma_decimals;
  o.altitude_decimals = altitude_decimals;
  return o;
}

std::string encodeFixSentences(const GpsFix& fix, const NmeaOutputConfig& c)
{
  const nmea::EncodeOptions o = c.encodeOptions();
  const double tod = utcTimeOfDay(fix.stamp);
  nmea::Gst gst;
  gst.talker = c.talker;
  gst.time = tod;
  nmea::Rmc rmc;
  rmc.talker = c.talker;
  rmc.time = tod;
  rmc.date = utcDate(fix.stamp);
  nmea::Vtg vtg;
  vtg.talker = c.talker;
  if (!fix.valid())
  {
    rmc.valid = false;
    rmc.mode = 'N';
    vtg.mode = 'N';
    return nmea::encodeGgaNoFix(c.talker, tod, o) + nmea::encodeGst(gst, o) + nmea::encodeRmc(rmc, o) +
           nmea::encodeVtg(vtg, o);
  }
  const int quality = ggaQualityOf(fix.fix_type);
  nmea::Gga gga;
  gga.talker = c.talker;
  gga.time = tod;
  gga.latitude = fix.lat_deg;
  gga.longitude = fix.lon_deg;
  gga.quality = quality;
  gga.satellites = c.satellites;
  gga.hdop = fix.position_sigma.x() / c.sigmas.sigmaForQuality(quality);
  gga.altitude = fix.alt_m - c.geoid_separation;
  gga.geoid_separation = c.geoid_separation;
  if (fix.fix_type == GpsFixType::kDgps || fix.fix_type == GpsFixType::kRtk)
    gga.dgps_age = 1.0;

  gst.rms = fix.position_sigma.x();
  gst.sigma_major = fix.position_sigma.head<2>().maxCoeff();
  gst.sigma_minor = fix.position_sigma.head<2>().minCoeff();
  gst.orientation = 0.0;
  gst.sigma_latitude = fix.position_sigma.y();
  gst.sigma_longitude = fix.position_sigma.x();
  gst.sigma_altitude = fix.position_sigma.z();

  // Course over ground, clockwise from true north; speed over ground is the horizontal magnitude.
  const double ve = fix.velocity_enu.x(), vn = fix.velocity_enu.y();
  const double course = std::fmod(std::atan2(ve, vn) / kDegToRad + 360.0, 360.0);
  const double speed = std::hypot(ve, vn);
  const char mode = (quality == 2 || quality == 4) ? 'D' : 'A';
  rmc.valid = true;
  rmc.latitude = fix.lat_deg;
  rmc.longitude = fix.lon_deg;
  rmc.speed = speed;
  rmc.course = course;
  rmc.mode = mode;
  vtg.course_true = course;
  vtg.speed = speed;
  vtg.mode = mode;
  return nmea::encodeGga(gga, o) + nmea::encodeGst(gst, o) + nmea::encodeRmc(rmc, o) + nmea::encodeVtg(vtg, o);
}

GpsFix gpsFixOf(const nmea::Fix& fix, double stamp, const NmeaFixConfig& config)
{
  GpsFix g;
  g.stamp = stamp;
  g.release_time = stamp;
  if (fix.status < 0 || !fix.latitude || !fix.longitude)
  {
    g.fix_type = GpsFixType::kNoFix;
    g.covariance = GpsCovarianceType::kUnknown;
    return g;
  }
  g.fix_type = fixTypeOfQuality(fix.quality);
  g.lat_deg = *fix.latitude;
  g.lon_deg = *fix.longitude;
  g.alt_m = fix.altitude_ellipsoid ? *fix.altitude_ellipsoid : 0.0;
  for (int i = 0; i < 3; ++i)
    g.position_sigma[i] = std::sqrt(fix.position_covariance[i * 4]);
  switch (fix.covariance_source)
  {
    case nmea::CovarianceSource::FromGst:
      g.covariance = GpsCovarianceType::kKnown;
      break;
    case nmea::CovarianceSource::FromHdop:
      g.covariance = GpsCovarianceType::kApproximated;
      break;
    case nmea::CovarianceSource::Unknown:
      g.covariance = GpsCovarianceType::kUnknown;
      break;
  }
  if (fix.speed && fix.course)
  {
    g.velocity_enu = Eigen::Vector3d(*fix.speed * std::sin(*fix.course * kDegToRad),
                                     *fix.speed * std::cos(*fix.course * kDegToRad), 0.0);
    g.velocity_sigma = Eigen::Vector3d(config.vel_sigma_h, config.vel_sigma_h, kUnmeasuredSigma);
  }
  else
  {
    g.velocity_sigma = Eigen::Vector3d::Constant(kUnmeasuredSigma);
  }
  return g;
}

}  // namespace romeo
