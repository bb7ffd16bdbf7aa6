// NMEA 0183 encoders for the GPS emulator: GGA, RMC, VTG and GST sentences from the records of
// nmea.h (same units: degrees, metres, m/s, seconds since UTC midnight), framed "$...*HH\r\n".
// Empty optionals become empty fields. Decoding an encoded sentence gives the values back to the
// printed precision, and re-encoding the decoded record reproduces the bytes exactly.
#ifndef ROMEO_CORE_DEVICES_NMEA_NMEA_ENCODE_H
#define ROMEO_CORE_DEVICES_NMEA_NMEA_ENCODE_H

#include <string>

#include "romeo/core/devices/nmea/nmea.h"

namespace romeo
{
namespace nmea
{

/// Printed precision (digits after the decimal point) of each kind of field.
struct EncodeOptions
{
  int time_decimals = 2;      ///< hhmmss.ss (0..3)
  int minute_decimals = 4;    ///< ddmm.mmmm (1..7); 4 digits = 0.19 m in latitude
  int hdop_decimals = 1;      ///< (0..3)
  int altitude_decimals = 1;  ///< altitude, geoid separation, DGPS age (0..4)
  int speed_decimals = 1;     ///< knots and km/h (0..4)
  int course_decimals = 1;    ///< degrees (0..4)
  int sigma_decimals = 2;     ///< GST sigmas and RMS (0..4)

  /// Throws ConfigError naming the first field outside its range.
  void validate() const;
};

/// Latitude as "ddmm.mmmm,N" (two fields), rounded exactly in integer arithmetic so that minutes
/// never print as 60. Non-finite input gives ",".
std::string formatLatitude(double deg, int minute_decimals);
/// Longitude as "dddmm.mmmm,E".
std::string formatLongitude(double deg, int minute_decimals);
/// Time of day as "hhmmss.ss"; wraps at 24 h. Non-finite gives "".
std::string formatTime(double seconds_of_day, int decimals);

/// Body of a GGA sentence (without '$' and checksum), for tests and custom framing.
std::string ggaBody(const Gga& gga, const EncodeOptions& options = EncodeOptions());
/// Complete GGA sentence.
std::string encodeGga(const Gga& gga, const EncodeOptions& options = EncodeOptions());
/// The no-fix GGA a receiver sends while it has no position: time (if known), quality 0,
/// satellites 00 and every other field empty.
std::string encodeGgaNoFix(const std::string& talker, const std::optional<double>& time,
                           const EncodeOptions& options = EncodeOptions());
/// Complete RMC sentence: 12 fields, 13 when mode != '\0', 14 when nav_status != '\0' too.
std::string encodeRmc(const Rmc& rmc, const EncodeOptions& options = EncodeOptions());
/// Complete VTG sentence (10 fields with mode, 9 without). The km/h field prints speed_kmh_field
/// when set, else speed converted.
std::string encodeVtg(const Vtg& vtg, const EncodeOptions& options = EncodeOptions());
/// Complete GST sentence.
std::string encodeGst(const Gst& gst, const EncodeOptions& options = EncodeOptions());
/// Any decoded sentence.
std::string encode(const Sentence& sentence, const EncodeOptions& options = EncodeOptions());

}  // namespace nmea
}  // namespace romeo

#endif  // ROMEO_CORE_DEVICES_NMEA_NMEA_ENCODE_H
