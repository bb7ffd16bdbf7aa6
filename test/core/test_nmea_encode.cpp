// NMEA encoding (byte-exact vectors, rounding edge cases, encode -> parse round trips) and the fix
// combiner (epoch grouping, covariance from GST or HDOP, the Garmin 17N log's expected fix).
// Vectors' checksums were computed independently of this code (a 3-line Python XOR).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>
#include <string>

#include "romeo/core/common/config_check.h"
#include "romeo/core/devices/nmea/nmea.h"
#include "romeo/core/devices/nmea/nmea_encode.h"
#include "romeo/core/devices/nmea/nmea_fix.h"

namespace romeo
{
namespace nmea
{
namespace
{
Sentence parseOne(const std::string& line)
{
  Parser p;
  auto out = p.feed(line);
  EXPECT_EQ(out.size(), 1u) << line;
  return out.empty() ? Sentence() : out[0];
}

Gga garminGga()
{
  Gga g;
  g.time = 9 * 3600 + 38 * 60 + 2.0;
  g.latitude = 52.0 + 13.1439 / 60.0;
  g.longitude = 21.0 + 0.6511 / 60.0;
  g.quality = 2;
  g.satellites = 10;
  g.hdop = 0.9;
  g.altitude = 137.2;
  g.geoid_separation = 36.2;
  return g;
}
}  // namespace

TEST(NmeaEncode, GgaMatchesTheRealReceiverByteForByte)
{
  EncodeOptions o;
  o.time_decimals = 0;
  EXPECT_EQ(encodeGga(garminGga(), o),
            "$GPGGA,093802,5213.1439,N,02100.6511,E,2,10,0.9,137.2,M,36.2,M,,*43\r\n");
}

TEST(NmeaEncode, ByteExactVectors)
{
  EXPECT_EQ(encodeGgaNoFix("GP", 9 * 3600 + 27 * 60 + 25.0), "$GPGGA,092725.00,,,,,0,00,,,,,,,*43\r\n");

  Rmc r;
  r.time = 12 * 3600 + 35 * 60 + 19.0;
  r.valid = true;
  r.latitude = 48.0 + 7.038 / 60.0;
  r.longitude = 11.0 + 31.0 / 60.0;
  r.speed = 22.4 * kKnotToMps;
  r.course = 84.4;
  r.date = Date{ 23, 3, 1994 };
  r.magnetic_variation = -3.1;
  r.mode = 'A';
  EXPECT_EQ(encodeRmc(r), "$GPRMC,123519.00,A,4807.0380,N,01131.0000,E,22.4,84.4,230394,3.1,W,A*29\r\n");

  Vtg v;
  v.course_true = 54.7;
  v.course_magnetic = 34.4;
  v.speed = 5.5 * kKnotToMps;
  v.speed_kmh_field = 10.2 * kKmhToMps;
  v.mode = 'A';
  EXPECT_EQ(encodeVtg(v), "$GPVTG,54.7,T,34.4,M,5.5,N,10.2,K,A*15\r\n");

  Gst s;
  s.time = 17 * 3600 + 28 * 60 + 14.0;
  s.rms = 0.006;
  s.sigma_major = 0.023;
  s.sigma_minor = 0.020;
  s.orientation = 273.6;
  s.sigma_latitude = 0.023;
  s.sigma_longitude = 0.020;
  s.sigma_altitude = 0.031;
  EncodeOptions o;
  o.sigma_decimals = 3;
  EXPECT_EQ(encodeGst(s, o), "$GPGST,172814.00,0.006,0.023,0.020,273.6,0.023,0.020,0.031*5A\r\n");

  Gga g;
  g.talker = "GN";
  g.time = 86399.99;
  g.latitude = -33.41;
  g.longitude = -70.6;
  g.quality = 4;
  g.satellites = 12;
  g.hdop = 0.6;
  g.altitude = -12.5;
  g.geoid_separation = -21.3;
  g.dgps_age = 1.2;
  g.station_id = 42;
  EXPECT_EQ(encodeGga(g), "$GNGGA,235959.99,3324.6000,S,07036.0000,W,4,12,0.6,-12.5,M,-21.3,M,1.2,0042*63\r\n");
}

TEST(NmeaEncode, RoundingNeverPrintsSixtyMinutesOrSeconds)
{
  EXPECT_EQ(formatLatitude(52.999999999, 4), "5300.0000,N");
  EXPECT_EQ(formatLongitude(-179.9999999999, 4), "18000.0000,W");
  EXPECT_EQ(formatLatitude(-0.0000000001, 4), "0000.0000,N");  // no "-0" south of nothing
  EXPECT_EQ(formatTime(59.999, 2), "000100.00");
  EXPECT_EQ(formatTime(86399.996, 2), "000000.00");  // wraps at midnight
  EXPECT_EQ(formatTime(-1.0, 0), "235959");
}

TEST(NmeaEncode, NonFiniteValuesBecomeEmptyFields)
{
  Gga g = garminGga();
  g.altitude = std::nan("");
  g.latitude = INFINITY;
  const Gga back = std::get<Gga>(parseOne(encodeGga(g)));
  EXPECT_FALSE(back.altitude.has_value());
  EXPECT_FALSE(back.latitude.has_value());
}

TEST(NmeaEncode, OptionsValidation)
{
  EncodeOptions o;
  EXPECT_NO_THROW(o.validate());
  o.minute_decimals = 9;
  EXPECT_THROW(o.validate(), ConfigError);
}

TEST(NmeaEncode, RandomRoundTripsAreExactToThePrintedPrecision)
{
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> lat(-90.0, 90.0), lon(-180.0, 180.0), t(0.0, 86399.0),
      alt(-100.0, 9000.0), unit(0.0, 1.0);
  const EncodeOptions o;
  const double minute_tol = 0.5e-4 / 60.0 + 1e-11;  // half a printed 1e-4 minute, in degrees
  for (int i = 0; i < 500; ++i)
  {
    Gga g;
    g.talker = (i % 3 == 0) ? "GP" : (i % 3 == 1) ? "GN" : "GL";
    g.time = t(rng);
    g.latitude = lat(rng);
    g.longitude = lon(rng);
    g.quality = std::vector<int>{ 1, 2, 4, 5, 9 }[i % 5];
    g.satellites = static_cast<int>(rng() % 30);
    g.hdop = 0.5 + 5.0 * unit(rng);
    g.altitude = alt(rng);
    g.geoid_separation = -50.0 + 100.0 * unit(rng);
    const std::string line = encodeGga(g, o);
    const Gga b = std::get<Gga>(parseOne(line));
    EXPECT_NEAR(*b.latitude, *g.latitude, minute_tol);
    EXPECT_NEAR(*b.longitude, *g.longitude, minute_tol);
    EXPECT_NEAR(*b.time, *g.time, 0.005 + 1e-9);
    EXPECT_NEAR(*b.hdop, *g.hdop, 0.05 + 1e-9);
    EXPECT_NEAR(*b.altitude, *g.altitude, 0.05 + 1e-9);
    EXPECT_EQ(b.quality, g.quality);
    EXPECT_EQ(b.talker, g.talker);
    EXPECT_EQ(encodeGga(b, o), line);  // re-encoding is byte-exact

    Rmc r;
    r.time = g.time;
    r.valid = (i % 2 == 0);
    r.latitude = g.latitude;
    r.longitude = g.longitude;
    r.speed = 40.0 * unit(rng);
    r.course = 359.9 * unit(rng);
    r.date = Date{ 1 + i % 28, 1 + i % 12, 2000 + i % 80 };
    r.magnetic_variation = -20.0 + 40.0 * unit(rng);
    r.mode = (i % 3 == 0) ? '\0' : 'A';
    r.nav_status = (i % 3 == 2) ? 'S' : '\0';
    const std::string rl = encodeRmc(r, o);
    const Rmc rb = std::get<Rmc>(parseOne(rl));
    EXPECT_NEAR(*rb.speed, *r.speed, 0.05 * kKnotToMps + 1e-9);
    EXPECT_NEAR(*rb.course, *r.course, 0.05 + 1e-9);
    EXPECT_NEAR(*rb.magnetic_variation, *r.magnetic_variation, 0.05 + 1e-9);
    EXPECT_EQ(*rb.date, *r.date);
    EXPECT_EQ(rb.mode, r.mode);
    EXPECT_EQ(rb.nav_status, r.nav_status);
    EXPECT_EQ(encodeRmc(rb, o), rl);

    Vtg v;
    v.course_true = r.course;
    v.course_magnetic = std::fmod(*r.course + 3.0, 360.0);
    v.speed = r.speed;
    v.mode = r.mode;
    const std::string vl = encodeVtg(v, o);
    const Vtg vb = std::get<Vtg>(parseOne(vl));
    EXPECT_NEAR(*vb.speed, *v.speed, 0.05 * kKnotToMps + 1e-9);
    EXPECT_NEAR(*vb.speed_kmh_field, *v.speed, 0.05 * kKmhToMps + 1e-9);
    EXPECT_EQ(encodeVtg(vb, o), vl);

    Gst s;
    s.time = g.time;
    s.rms = unit(rng);
    s.sigma_latitude = unit(rng);
    s.sigma_longitude = unit(rng);
    s.sigma_altitude = 2.0 * unit(rng);
    const std::string sl = encodeGst(s, o);
    const Gst sb = std::get<Gst>(parseOne(sl));
    EXPECT_NEAR(*sb.sigma_altitude, *s.sigma_altitude, 0.005 + 1e-9);
    EXPECT_FALSE(sb.sigma_major.has_value());
    EXPECT_EQ(encode(Sentence(sb), o), sl);
  }
}

// ---- fix combiner ----

TEST(NmeaFix, GarminLogGivesTheExpectedFix)
{
  std::ifstream in(ROMEO_GARMIN_LOG);
  std::string line, bytes;
  while (std::getline(in, line))
    if (!line.empty() && line[0] != '#')
      bytes += line + "\r\n";
  Parser p;
  FixCombiner c;
  std::vector<Fix> fixes;
  for (const Sentence& s : p.feed(bytes))
    for (const Fix& f : c.add(s))
      fixes.push_back(f);
  EXPECT_FALSE(c.flush().has_value());  // the second epoch closed itself once it was complete
  ASSERT_EQ(fixes.size(), 2u);
  const Fix& f = fixes[1];
  EXPECT_TRUE(f.has_gga && f.has_rmc && f.has_vtg && !f.has_gst);
  EXPECT_NEAR(*f.latitude, 52.0 + 13.1439 / 60.0, 1e-12);
  EXPECT_NEAR(*f.longitude, 21.0 + 0.6511 / 60.0, 1e-12);
  EXPECT_EQ(f.quality, 2);
  EXPECT_EQ(f.status, 2);  // ground-based augmentation
  EXPECT_DOUBLE_EQ(*f.hdop, 0.9);
  EXPECT_DOUBLE_EQ(*f.altitude_msl, 137.2);
  EXPECT_DOUBLE_EQ(*f.geoid_separation, 36.2);
  EXPECT_NEAR(*f.altitude_ellipsoid, 173.4, 1e-9);
  EXPECT_EQ(f.covariance_source, CovarianceSource::FromHdop);
  EXPECT_NEAR(f.position_covariance[0], std::pow(0.9 * 0.5, 2), 1e-12);  // (HDOP · σ_DGPS)²
  EXPECT_NEAR(f.position_covariance[8], std::pow(2.0 * 0.9 * 0.5, 2), 1e-12);
  EXPECT_DOUBLE_EQ(*f.speed, 0.0);
  EXPECT_DOUBLE_EQ(*f.course, 226.0);
  EXPECT_EQ(*f.date, (Date{ 16, 3, 2005 }));
  EXPECT_DOUBLE_EQ(*f.time, 9 * 3600 + 38 * 60 + 3.0);
}

TEST(NmeaFix, GstSigmasOverrideHdop)
{
  FixCombiner c;
  Gga g = garminGga();
  Gst s;
  s.time = g.time;
  s.sigma_latitude = 0.4;
  s.sigma_longitude = 0.5;
  s.sigma_altitude = 1.1;
  EXPECT_TRUE(c.add(g).empty());
  EXPECT_TRUE(c.add(s).empty());
  const auto f = c.flush();
  ASSERT_TRUE(f.has_value());
  EXPECT_EQ(f->covariance_source, CovarianceSource::FromGst);
  EXPECT_DOUBLE_EQ(f->position_covariance[0], 0.25);  // east = longitude sigma²
  EXPECT_DOUBLE_EQ(f->position_covariance[4], 0.16);  // north
  EXPECT_DOUBLE_EQ(f->position_covariance[8], 1.21);
}

TEST(NmeaFix, LearnsTheEpochAndEmitsWithoutWaiting)
{
  FixCombiner c;
  Gga g = garminGga();
  Gst s;
  s.sigma_latitude = s.sigma_longitude = s.sigma_altitude = 0.3;
  Rmc r;
  r.valid = true;
  std::vector<std::size_t> emitted;
  for (int k = 0; k < 4; ++k)
  {
    g.time = s.time = r.time = 1000.0 + k;
    std::size_t n = c.add(g).size();
    n += c.add(r).size();
    emitted.push_back(n);  // after GGA + RMC of epoch k
    if (k >= 1)
      emitted.back() += 100 * c.add(s).size();  // GST joins from epoch 1 on
  }
  // Epoch 0 closes when epoch 1's GGA arrives; from then on {GGA, RMC} is complete at the RMC.
  EXPECT_EQ(emitted[0], 0u);
  EXPECT_EQ(emitted[1], 2u);  // epoch 0 closed + epoch 1 completed; GST of epoch 1 is a straggler
  EXPECT_EQ(emitted[2], 100u);  // now {GGA, RMC, GST} expected: complete at the GST
  EXPECT_EQ(emitted[3], 100u);
  EXPECT_FALSE(c.flush().has_value());
}

TEST(NmeaFix, NoFixAndRmcOnlyEpochs)
{
  FixCombiner c;
  Gga nofix;
  nofix.time = 5.0;
  nofix.quality = 0;
  nofix.hdop = 99.99;
  c.add(nofix);
  auto f = c.flush();
  ASSERT_TRUE(f.has_value());
  EXPECT_EQ(f->status, -1);
  EXPECT_EQ(f->covariance_source, CovarianceSource::Unknown);

  Rmc r;
  r.time = 6.0;
  r.valid = true;
  r.mode = 'D';
  r.latitude = 1.0;
  r.longitude = 2.0;
  c.add(r);
  f = c.flush();
  ASSERT_TRUE(f.has_value());
  EXPECT_EQ(f->quality, 2);
  EXPECT_DOUBLE_EQ(*f->latitude, 1.0);

  Vtg v;
  c.add(v);
  EXPECT_FALSE(c.flush().has_value());  // no position in a VTG-only epoch
}

TEST(NmeaFix, ConfigValidation)
{
  FixCombinerConfig cfg;
  EXPECT_NO_THROW(cfg.validate());
  EXPECT_DOUBLE_EQ(cfg.sigmaForQuality(9), cfg.sigma_sbas);
  cfg.sigma_dgps = -1.0;
  try
  {
    cfg.validate();
    FAIL();
  }
  catch (const ConfigError& e)
  {
    EXPECT_EQ(e.param(), "sigma_dgps");
  }
}

}  // namespace nmea
}  // namespace romeo
