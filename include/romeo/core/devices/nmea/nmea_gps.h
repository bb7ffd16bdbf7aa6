// GPS fixes and NMEA 0183, both ways. The GPS emulator prints the model's fixes as a receiver would
// (GGA, GST, RMC and VTG each epoch); the NMEA driver turns an epoch's combined sentences (nmea_fix.h)
// back into the GpsFix that GpsPublisher publishes, so a fix published through the serial path
// matches the simulator's to the printed precision. ROS-free.
//
// Time: NMEA carries UTC time of day (and a date in RMC); our stamps are Unix time in seconds (UTC
// without leap seconds, like ros::Time). Velocity: NMEA carries speed and course over ground only,
// so the vertical velocity is not measured (published with kUnmeasuredSigma).
#ifndef ROMEO_CORE_DEVICES_NMEA_NMEA_GPS_H
#define ROMEO_CORE_DEVICES_NMEA_NMEA_GPS_H

#include <string>

#include "romeo/core/noise/gps_model.h"
#include "romeo/core/devices/nmea/nmea.h"
#include "romeo/core/devices/nmea/nmea_encode.h"
#include "romeo/core/devices/nmea/nmea_fix.h"

namespace romeo
{

/// 1σ marking a velocity component a receiver does not measure (m/s; variance 1e6).
constexpr double kUnmeasuredSigma = 1000.0;

/// GGA fix quality of a fix type: 1 standalone, 9 SBAS, 2 DGPS, 4 RTK fixed; 0 no fix.
int ggaQualityOf(GpsFixType type);
/// Fix type of a GGA quality: 0 -> no fix, 2 -> DGPS, 4 and 5 -> RTK, 9 -> SBAS, others -> standalone.
GpsFixType fixTypeOfQuality(int quality);

/// UTC seconds since midnight of a Unix time (s).
double utcTimeOfDay(double unix_s);
/// UTC calendar date of a Unix time (s).
nmea::Date utcDate(double unix_s);
/// The Unix time (s) nearest to `reference` whose UTC time of day is tod (s): a fix stamped just
/// before midnight and received just after keeps its own day.
double stampFromTimeOfDay(double tod, double reference);

/// How the emulator prints a fix; field names are the ROS parameter names.
struct NmeaOutputConfig
{
  std::string talker = "GP";
  int minute_decimals = 5;        ///< ddmm.mmmmm: 0.019 m in latitude (receivers print 4 to 7)
  int speed_decimals = 3;         ///< knots and km/h
  int course_decimals = 2;        ///< degrees
  int sigma_decimals = 3;         ///< GST sigmas, m
  int altitude_decimals = 2;      ///< m
  double geoid_separation = 0.0;  ///< m, geoid above the WGS-84 ellipsoid; GGA altitude = ellipsoidal - this
  int satellites = 10;            ///< satellites used, as printed in GGA
  /// σ per quality behind the printed HDOP (HDOP = σ_east / σ_quality), so that a driver falling
  /// back on HDOP gets about the model's σ.
  nmea::FixCombinerConfig sigmas;

  /// Throws ConfigError naming the first offending parameter.
  void validate() const;
  nmea::EncodeOptions encodeOptions() const;
};

/// One epoch as a receiver sends it: GGA, GST, RMC, VTG ("\r\n"-terminated). At fix.stamp's UTC time;
/// during an outage GGA with quality 0, RMC status V and empty GST and VTG fields.
std::string encodeFixSentences(const GpsFix& fix, const NmeaOutputConfig& config);

/// How the driver completes what NMEA does not say.
struct NmeaFixConfig
{
  double vel_sigma_h = 0.05;  ///< m/s, 1σ per horizontal axis of the velocity over ground
};

/// The GpsFix of one combined epoch, stamped `stamp` (s): position as sent; position_sigma and
/// covariance from the combiner (GST: kKnown; HDOP and quality: kApproximated; neither: kUnknown);
/// velocity east/north from speed and course, up not measured. No position, or quality 0: kNoFix.
/// position_enu stays zero (the driver knows no datum).
GpsFix gpsFixOf(const nmea::Fix& fix, double stamp, const NmeaFixConfig& config);

}  // namespace romeo

#endif  // ROMEO_CORE_DEVICES_NMEA_NMEA_GPS_H
