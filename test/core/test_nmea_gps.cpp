// GPS fixes through NMEA and back, as the emulator prints them and the driver reads them: position to
// the printed precision, the GST sigmas as a known covariance, HDOP as an approximated one, no-fix
// epochs, speed and course as ENU velocity, UTC time and date from Unix stamps.
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "romeo/core/common/config_check.h"
#include "romeo/core/devices/nmea/nmea_gps.h"

using namespace romeo;

namespace
{

GpsFix modelFix(double stamp)
{
  GpsFix f;
  f.stamp = stamp;
  f.release_time = stamp + 0.1;
  f.fix_type = GpsFixType::kDgps;
  f.lat_deg = 37.4101234567;
  f.lon_deg = -6.0009876543;
  f.alt_m = 12.345;
  f.position_sigma = Eigen::Vector3d(0.583, 0.583, 1.166);
  f.velocity_enu = Eigen::Vector3d(1.2, -0.5, 0.1);
  f.velocity_sigma = Eigen::Vector3d(0.05, 0.05, 0.1);
  return f;
}

/// Feeds sentences through the driver's parser and combiner; returns the combined fixes.
std::vector<nmea::Fix> readBack(const std::string& bytes)
{
  nmea::Parser parser;
  nmea::FixCombiner combiner;
  std::vector<nmea::Fix> out;
  for (const nmea::Sentence& s : parser.feed(bytes))
    for (const nmea::Fix& f : combiner.add(s))
      out.push_back(f);
  EXPECT_EQ(parser.stats().errors(), 0u);
  return out;
}

const double kT0 = 1700000000.2;  // 2023-11-14 22:13:20.2 UTC

TEST(NmeaGps, RoundTripToThePrintedPrecision)
{
  NmeaOutputConfig out;
  out.geoid_separation = 51.3;
  std::string bytes;
  for (int k = 0; k < 3; ++k)
    bytes += encodeFixSentences(modelFix(kT0 + 0.2 * k), out);
  const std::vector<nmea::Fix> fixes = readBack(bytes);
  ASSERT_GE(fixes.size(), 2u) << "complete epochs close as soon as all their sentences are in";
  const nmea::Fix& f = fixes[0];
  ASSERT_TRUE(f.time);
  const double stamp = stampFromTimeOfDay(*f.time, kT0 + 0.35);
  EXPECT_NEAR(stamp, kT0, 1e-3);
  ASSERT_TRUE(f.date);
  EXPECT_EQ(f.date->year, 2023);
  EXPECT_EQ(f.date->month, 11);
  EXPECT_EQ(f.date->day, 14);

  const GpsFix g = gpsFixOf(f, stamp, NmeaFixConfig());
  const GpsFix m = modelFix(kT0);
  EXPECT_EQ(g.fix_type, GpsFixType::kDgps);
  // 5 decimals of a minute: 1/60e5 deg = 1.7e-7 deg (2 cm); half of it after rounding.
  EXPECT_NEAR(g.lat_deg, m.lat_deg, 1e-7);
  EXPECT_NEAR(g.lon_deg, m.lon_deg, 1e-7);
  EXPECT_NEAR(g.alt_m, m.alt_m, 0.006);
  EXPECT_EQ(g.covariance, GpsCovarianceType::kKnown);
  EXPECT_NEAR(g.position_sigma.x(), 0.583, 1e-9);
  EXPECT_NEAR(g.position_sigma.z(), 1.166, 1e-9);
  EXPECT_NEAR(g.velocity_enu.x(), 1.2, 0.003);
  EXPECT_NEAR(g.velocity_enu.y(), -0.5, 0.003);
  EXPECT_EQ(g.velocity_enu.z(), 0.0);
  EXPECT_EQ(g.velocity_sigma.x(), 0.05);
  EXPECT_EQ(g.velocity_sigma.z(), kUnmeasuredSigma) << "NMEA carries no vertical velocity";
}

TEST(NmeaGps, HdopFallbackIsApproximated)
{
  std::string bytes;
  for (int k = 0; k < 3; ++k)
  {
    const std::string epoch = encodeFixSentences(modelFix(kT0 + 0.2 * k), NmeaOutputConfig());
    // A receiver without GST: drop that sentence.
    const std::size_t a = epoch.find("$GPGST"), b = epoch.find("$GPRMC");
    bytes += epoch.substr(0, a) + epoch.substr(b);
  }
  const std::vector<nmea::Fix> fixes = readBack(bytes);
  ASSERT_FALSE(fixes.empty());
  const GpsFix g = gpsFixOf(fixes[0], kT0, NmeaFixConfig());
  EXPECT_EQ(g.covariance, GpsCovarianceType::kApproximated);
  // HDOP printed as 0.583 / 0.5 = 1.2 (one decimal), times the DGPS sigma 0.5 m.
  EXPECT_NEAR(g.position_sigma.x(), 0.6, 1e-9);
  EXPECT_NEAR(g.position_sigma.z(), 1.2, 1e-9);
}

TEST(NmeaGps, OutageIsNoFix)
{
  GpsFix lost;
  lost.stamp = kT0;
  lost.fix_type = GpsFixType::kNoFix;
  std::string bytes;
  for (int k = 0; k < 3; ++k)
  {
    lost.stamp = kT0 + 0.2 * k;
    bytes += encodeFixSentences(lost, NmeaOutputConfig());
  }
  EXPECT_NE(bytes.find("$GPGGA,221320.20,,,,,0,00,"), std::string::npos) << bytes;
  const std::vector<nmea::Fix> fixes = readBack(bytes);
  ASSERT_FALSE(fixes.empty());
  const GpsFix g = gpsFixOf(fixes[0], kT0, NmeaFixConfig());
  EXPECT_EQ(g.fix_type, GpsFixType::kNoFix);
  EXPECT_FALSE(g.valid());
}

TEST(NmeaGps, FixTypeAndQuality)
{
  for (GpsFixType t : { GpsFixType::kStandalone, GpsFixType::kSbas, GpsFixType::kDgps, GpsFixType::kRtk })
    EXPECT_EQ(fixTypeOfQuality(ggaQualityOf(t)), t);
  EXPECT_EQ(ggaQualityOf(GpsFixType::kNoFix), 0);
  EXPECT_EQ(fixTypeOfQuality(5), GpsFixType::kRtk);   // RTK float
  EXPECT_EQ(fixTypeOfQuality(6), GpsFixType::kStandalone);
}

TEST(NmeaGps, UtcDatesAndTimes)
{
  auto date = [](double t) {
    const nmea::Date d = utcDate(t);
    return std::to_string(d.year) + "-" + std::to_string(d.month) + "-" + std::to_string(d.day);
  };
  EXPECT_EQ(date(0.0), "1970-1-1");
  EXPECT_EQ(date(951782400.0), "2000-2-29");
  EXPECT_EQ(date(951868799.0), "2000-2-29");
  EXPECT_EQ(date(951868800.0), "2000-3-1");
  EXPECT_EQ(date(1700000000.0), "2023-11-14");
  EXPECT_EQ(date(4102444800.0), "2100-1-1");
  EXPECT_DOUBLE_EQ(utcTimeOfDay(1700000000.25), 80000.25);
  // Received just after midnight, the fix of 23:59:59.8 belongs to the day before.
  const double midnight = 1700006400.0;  // 2023-11-15 00:00:00
  EXPECT_DOUBLE_EQ(stampFromTimeOfDay(86399.8, midnight + 0.1), midnight - 0.2);
  EXPECT_DOUBLE_EQ(stampFromTimeOfDay(0.2, midnight - 0.1), midnight + 0.2);
  EXPECT_DOUBLE_EQ(stampFromTimeOfDay(43200.0, midnight + 43200.3), midnight + 43200.0);
}

TEST(NmeaOutputConfig, BadValuesNamed)
{
  NmeaOutputConfig c;
  c.talker = "gp";
  EXPECT_THROW(c.validate(), ConfigError);
  c = NmeaOutputConfig();
  c.minute_decimals = 9;
  EXPECT_THROW(c.validate(), ConfigError);
  c = NmeaOutputConfig();
  c.satellites = 100;
  EXPECT_THROW(c.validate(), ConfigError);
}

}  // namespace
