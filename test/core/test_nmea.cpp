// NMEA parsing: splitter framing and rejection counters, GGA/RMC/VTG/GST decoding, the real Garmin
// 17N log, chunked feeding and random bytes. The log path comes from the compile definition
// ROMEO_GARMIN_LOG (absolute path of testdata/nmea/garmin17n.log).
#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "romeo/core/config_check.h"
#include "romeo/core/nmea.h"

#ifndef ROMEO_GARMIN_LOG
#error "define ROMEO_GARMIN_LOG as the path of testdata/nmea/garmin17n.log"
#endif

namespace romeo
{
namespace nmea
{
namespace
{
// The log without its '#' header lines, as the receiver sent it.
std::string garminBytes()
{
  std::ifstream in(ROMEO_GARMIN_LOG);
  EXPECT_TRUE(in.good()) << "cannot open " << ROMEO_GARMIN_LOG;
  std::string line, out;
  while (std::getline(in, line))
    if (!line.empty() && line[0] != '#')
      out += line + "\n";
  return out;
}

template <typename T>
std::vector<T> only(const std::vector<Sentence>& all)
{
  std::vector<T> out;
  for (const Sentence& s : all)
    if (const T* t = std::get_if<T>(&s))
      out.push_back(*t);
  return out;
}

const std::string kGga = "$GPGGA,092750.000,5321.6802,N,00630.3372,W,1,8,1.03,61.7,M,55.2,M,,*76\r\n";
const std::string kRmc = "$GPRMC,123519,A,4807.038,N,01131.000,E,022.4,084.4,230394,003.1,W*6A\r\n";
const std::string kVtg = "$GPVTG,054.7,T,034.4,M,005.5,N,010.2,K*48\r\n";
const std::string kGst = "$GPGST,172814.0,0.006,0.023,0.020,273.6,0.023,0.020,0.031*6A\r\n";
}  // namespace

TEST(NmeaChecksum, XorBetweenDollarAndStar)
{
  EXPECT_EQ(checksum("GPVTG,054.7,T,034.4,M,005.5,N,010.2,K"), 0x48);
  EXPECT_EQ(frame("GPVTG,054.7,T,034.4,M,005.5,N,010.2,K"), kVtg);
  EXPECT_EQ(frame("PGRMM,WGS 84"), "$PGRMM,WGS 84*06\r\n");  // from the Garmin log
}

TEST(NmeaParser, DecodesGgaToDegreesAndMetres)
{
  Parser p;
  const auto gga = only<Gga>(p.feed(kGga));
  ASSERT_EQ(gga.size(), 1u);
  EXPECT_EQ(gga[0].talker, "GP");
  EXPECT_DOUBLE_EQ(*gga[0].time, 9 * 3600 + 27 * 60 + 50.0);
  EXPECT_NEAR(*gga[0].latitude, 53 + 21.6802 / 60, 1e-12);
  EXPECT_NEAR(*gga[0].longitude, -(6 + 30.3372 / 60), 1e-12);
  EXPECT_EQ(gga[0].quality, 1);
  EXPECT_EQ(*gga[0].satellites, 8);
  EXPECT_DOUBLE_EQ(*gga[0].hdop, 1.03);
  EXPECT_DOUBLE_EQ(*gga[0].altitude, 61.7);
  EXPECT_DOUBLE_EQ(*gga[0].geoid_separation, 55.2);
  EXPECT_FALSE(gga[0].dgps_age.has_value());
  EXPECT_FALSE(gga[0].station_id.has_value());
}

TEST(NmeaParser, DecodesNoFixGgaWithEmptyFields)
{
  Parser p;
  const auto gga = only<Gga>(p.feed(frame("GPGGA,092725.00,,,,,0,00,99.99,,,,,,")));
  ASSERT_EQ(gga.size(), 1u);
  EXPECT_EQ(gga[0].quality, 0);
  EXPECT_FALSE(gga[0].latitude || gga[0].longitude || gga[0].altitude || gga[0].geoid_separation);
  EXPECT_EQ(p.stats().errors(), 0u);
}

TEST(NmeaParser, DecodesRmcOf12_13_14Fields)
{
  Parser p;
  auto rmc = only<Rmc>(p.feed(kRmc));
  ASSERT_EQ(rmc.size(), 1u);
  EXPECT_TRUE(rmc[0].valid);
  EXPECT_NEAR(*rmc[0].speed, 22.4 * 1852.0 / 3600.0, 1e-12);
  EXPECT_DOUBLE_EQ(*rmc[0].course, 84.4);
  EXPECT_EQ(*rmc[0].date, (Date{ 23, 3, 1994 }));
  EXPECT_DOUBLE_EQ(*rmc[0].magnetic_variation, -3.1);  // W is negative
  EXPECT_EQ(rmc[0].mode, '\0');

  rmc = only<Rmc>(p.feed(frame("GNRMC,001043.00,A,4404.14036,N,12118.85961,W,0.046,,120724,,,D")));
  ASSERT_EQ(rmc.size(), 1u);
  EXPECT_EQ(rmc[0].mode, 'D');
  EXPECT_FALSE(rmc[0].course.has_value());
  EXPECT_FALSE(rmc[0].magnetic_variation.has_value());
  EXPECT_EQ(rmc[0].date->year, 2024);

  rmc = only<Rmc>(p.feed(frame("GLRMC,001043.00,V,,,,,,,120724,,,N,V")));
  ASSERT_EQ(rmc.size(), 1u);
  EXPECT_FALSE(rmc[0].valid);
  EXPECT_EQ(rmc[0].nav_status, 'V');
  EXPECT_EQ(p.stats().errors(), 0u);

  p.feed(frame("GPRMC,123519,A,4807.038,N,01131.000,E,022.4,084.4,230394,003.1"));  // 11 fields
  EXPECT_EQ(p.stats().bad_field_count, 1u);
}

TEST(NmeaParser, DecodesVtgAndGst)
{
  Parser p;
  const auto all = p.feed(kVtg + kGst + frame("GNVTG,,T,,M,0.00,N,0.00,K,N"));
  const auto vtg = only<Vtg>(all);
  ASSERT_EQ(vtg.size(), 2u);
  EXPECT_DOUBLE_EQ(*vtg[0].course_true, 54.7);
  EXPECT_DOUBLE_EQ(*vtg[0].course_magnetic, 34.4);
  EXPECT_NEAR(*vtg[0].speed, 5.5 * kKnotToMps, 1e-12);
  EXPECT_NEAR(*vtg[0].speed_kmh_field, 10.2 / 3.6, 1e-12);
  EXPECT_EQ(vtg[1].mode, 'N');
  EXPECT_FALSE(vtg[1].course_true.has_value());
  const auto gst = only<Gst>(all);
  ASSERT_EQ(gst.size(), 1u);
  EXPECT_DOUBLE_EQ(*gst[0].rms, 0.006);
  EXPECT_DOUBLE_EQ(*gst[0].orientation, 273.6);
  EXPECT_DOUBLE_EQ(*gst[0].sigma_latitude, 0.023);
  EXPECT_DOUBLE_EQ(*gst[0].sigma_longitude, 0.020);
  EXPECT_DOUBLE_EQ(*gst[0].sigma_altitude, 0.031);
}

TEST(NmeaParser, GnssTalkersDecodedOthersIgnoredNotErrors)
{
  Parser p;
  const std::string body = "GGA,092750.000,5321.6802,N,00630.3372,W,1,8,1.03,61.7,M,55.2,M,,";
  for (const char* talker : { "GP", "GN", "GL", "GA", "GB", "BD", "GQ", "GI" })
  {
    const auto gga = only<Gga>(p.feed(frame(talker + body)));
    ASSERT_EQ(gga.size(), 1u) << talker;
    EXPECT_EQ(gga[0].talker, talker);
  }
  EXPECT_TRUE(p.feed(frame("II" + body)).empty());  // integrated instrumentation: not a GNSS receiver
  EXPECT_TRUE(p.feed(frame("GPGSA,A,3,03,06,,,,,,,,,,,1.6,0.9,1.3") + frame("PGRME,1.7,M,2.4,M,3.0,M")).empty());
  // Vendor sentences outside the TTSSS scheme (Unicore) and a proprietary one with any address.
  EXPECT_TRUE(p.feed(frame("GYOACC,1,2,3") + frame("SNRSTAT,1") + frame("PSTMANTENNASTATUS,0")).empty());
  EXPECT_EQ(p.stats().ignored, 6u);
  EXPECT_EQ(p.stats().decoded, 8u);
  EXPECT_EQ(p.stats().errors(), 0u);

  ParserConfig any;
  any.accept_any_talker = true;
  Parser q(any);
  EXPECT_EQ(q.feed(frame("II" + body)).size(), 1u);
}

// Sentences as real receivers print them (each from a GPSD regression log, test/data/nmea/README.md):
// fields the fix does not use never reject them.
TEST(NmeaParser, RealReceiversQuirksDecode)
{
  Parser p;
  // SkyTraq: negative GST orientation, 7-decimal minutes, negative geoid separation, station 0000.
  auto all = p.feed(frame("GPGST,213122.000,15.7,22.8,11.6,-1.1,0.4,0.6,1.3") +
                    frame("GPGGA,213122.000,4404.1296266,N,12118.8685655,W,2,08,1.2,1102.396,M,-20.300,M,,0000"));
  ASSERT_EQ(all.size(), 2u);
  EXPECT_DOUBLE_EQ(*std::get<Gst>(all[0]).orientation, -1.1);
  EXPECT_DOUBLE_EQ(*std::get<Gst>(all[0]).sigma_altitude, 1.3);
  const Gga sky = std::get<Gga>(all[1]);
  EXPECT_NEAR(*sky.latitude, 44 + 4.1296266 / 60, 1e-13);
  EXPECT_NEAR(*sky.longitude, -(121 + 18.8685655 / 60), 1e-13);
  EXPECT_DOUBLE_EQ(*sky.geoid_separation, -20.3);
  // Septentrio: GST before GGA, semi-major of 318 m; empty altitude (2D fix). u-blox NEO-M9N: RMS 228650.
  all = p.feed(frame("GPGST,112257.00,0.387,317.719,3.872,1.791,317.563,10.659,180.746") +
               frame("GPGGA,112257.00,3844.24011,N,00908.43828,W,1,03,10.5,,,,,,") +
               frame("GNGST,223745.00,228650,2.5,2.4,126,0.98,1.0,3.1"));
  ASSERT_EQ(all.size(), 3u);
  EXPECT_DOUBLE_EQ(*std::get<Gst>(all[0]).sigma_major, 317.719);
  EXPECT_DOUBLE_EQ(*std::get<Gst>(all[0]).sigma_latitude, 317.563);
  EXPECT_FALSE(std::get<Gga>(all[1]).altitude.has_value());
  // u-blox: empty ellipse fields; u-blox 5 before a fix: sigmas of 300 km.
  all = p.feed(frame("GPGST,131519.00,11,,,,0.70,0.49,1.1") + frame("GPGST,001901.00,0.0000,,,,304885,304880,62123"));
  ASSERT_EQ(all.size(), 2u);
  EXPECT_FALSE(std::get<Gst>(all[0]).orientation.has_value());
  EXPECT_DOUBLE_EQ(*std::get<Gst>(all[1]).sigma_latitude, 304885.0);
  // Trimble: 8 decimals of a minute, DGPS age, 10 Hz.
  all = p.feed(frame("GNGGA,132819.60,4134.49795459,N,09345.03431408,W,2,10,0.9,278.161,M,-31.442,M,6.6,0133"));
  ASSERT_EQ(all.size(), 1u);
  EXPECT_NEAR(*std::get<Gga>(all[0]).latitude, 41 + 34.49795459 / 60, 1e-13);
  EXPECT_DOUBLE_EQ(*std::get<Gga>(all[0]).time, 13 * 3600 + 28 * 60 + 19.6);
  // SiRF-TriG: a 16th GGA field; u-blox/ST NMEA 4.1 RMC with nav status, ST's doubled '$'.
  all = p.feed(frame("GNGGA,074155.799,3114.8770,N,12135.2463,E,1,05,1.3,156.9,M,8.3,M,,0000,4.9") +
               "$" + frame("GNRMC,135806.000,A,4723.00484,N,00045.88150,E,0.5,120.9,210325,,,A,C"));
  ASSERT_EQ(all.size(), 2u);
  EXPECT_DOUBLE_EQ(*std::get<Gga>(all[0]).altitude, 156.9);
  EXPECT_EQ(std::get<Rmc>(all[1]).nav_status, 'C');
  // Unicore: empty geoid separation with its unit letter.
  all = p.feed(frame("GNGGA,000653.00,4404.12994,N,12118.84613,W,1,29,0.69,1109.2,M,,M,,"));
  ASSERT_EQ(all.size(), 1u);
  EXPECT_FALSE(std::get<Gga>(all[0]).geoid_separation.has_value());
  // Orientation as the issue saw it (-8.2), and out of range: kept as printed, never a rejection.
  all = p.feed(frame("GPGST,213122.000,15.7,22.8,11.6,-8.2,0.4,0.6,1.3") +
               frame("GPGST,213122.000,15.7,22.8,11.6,540.0,0.4,0.6,1.3"));
  ASSERT_EQ(all.size(), 2u);
  EXPECT_DOUBLE_EQ(*std::get<Gst>(all[0]).orientation, -8.2);
  EXPECT_DOUBLE_EQ(*std::get<Gst>(all[1]).orientation, 540.0);
  // A line of 105 characters (Unicore's longest).
  const std::string long_line = frame("GPTXT," + std::string(105 - 10, 'A'));
  ASSERT_EQ(long_line.size(), 105u + 2u);
  p.feed(long_line);
  EXPECT_EQ(p.stats().errors(), 0u);
  EXPECT_EQ(p.stats().tolerated, 0u) << "all of these are valid values, not malformed ones";
  EXPECT_EQ(p.stats().lines.truncated, 0u) << "'$$' is one start";
}

TEST(NmeaParser, MalformedUnusedFieldsAreLeftEmptyAndCounted)
{
  Parser p;
  auto all = p.feed(frame("GPGST,172814.0,x,0.023,-0.020,27x3.6,0.023,0.020,0.031") +
                    frame("GPGGA,092750.000,5321.6802,N,00630.3372,W,1,?,1.03,61.7,M,55.2,M,-1,ABC") +
                    frame("GPRMC,123519,A,4807.038,N,01131.000,E,022.4,084.4,320394,003.1,Q,A,Z") +
                    frame("GPVTG,054.7,T,abc,X,005.5,N,010.2,K,?"));
  ASSERT_EQ(all.size(), 4u);
  const Gst g = std::get<Gst>(all[0]);
  EXPECT_FALSE(g.rms || g.sigma_minor || g.orientation);
  EXPECT_DOUBLE_EQ(*g.sigma_major, 0.023);
  EXPECT_DOUBLE_EQ(*g.sigma_longitude, 0.020);
  const Gga a = std::get<Gga>(all[1]);
  EXPECT_FALSE(a.satellites || a.dgps_age || a.station_id);
  EXPECT_DOUBLE_EQ(*a.altitude, 61.7);
  const Rmc r = std::get<Rmc>(all[2]);
  EXPECT_FALSE(r.date || r.magnetic_variation);  // day 32; hemisphere Q
  EXPECT_EQ(r.nav_status, '\0');
  EXPECT_EQ(r.mode, 'A');
  EXPECT_DOUBLE_EQ(*r.course, 84.4);
  const Vtg v = std::get<Vtg>(all[3]);
  EXPECT_FALSE(v.course_magnetic.has_value());
  EXPECT_EQ(v.mode, '\0');
  EXPECT_DOUBLE_EQ(*v.course_true, 54.7);
  EXPECT_EQ(p.stats().tolerated, 4u);
  EXPECT_EQ(p.stats().errors(), 0u);
}

TEST(NmeaParser, RejectsAndCountsByReason)
{
  Parser p;
  std::string bad = kGga;
  bad[20] = '9';  // corrupt a digit, keep the checksum
  p.feed(bad);
  EXPECT_EQ(p.stats().lines.bad_checksum, 1u);
  p.feed("$GPGGA,092750.000,5321.6802,N\r\n");  // no checksum
  p.feed("$GPVTG,054.7,T*4\r\n");               // one hex digit
  EXPECT_EQ(p.stats().lines.malformed_checksum, 2u);
  p.feed("$GPGGA,0927");  // truncated by the next '$'
  p.feed(kVtg);
  EXPECT_EQ(p.stats().lines.truncated, 1u);
  p.feed("$" + std::string(1100, 'A') + "\r\n" + kVtg);
  EXPECT_EQ(p.stats().lines.too_long, 1u);
  p.feed(std::string("$GPV\x01TG") + "\r\n");
  EXPECT_EQ(p.stats().lines.bad_character, 1u);
  // Malformed fields the fix uses still reject the sentence.
  p.feed(frame("GPGGA,092750.000,5371.6802,N,00630.3372,W,1,8,1.03,61.7,M,55.2,M,,"));  // 71 minutes
  p.feed(frame("GPGGA,256000,5321.6802,N,00630.3372,W,1,8,1.03,61.7,M,55.2,M,,"));     // hour 25
  p.feed(frame("GPGGA,092750,5321.6802,Q,00630.3372,W,1,8,1.03,61.7,M,55.2,M,,"));     // hemisphere
  p.feed(frame("GPGGA,092750,5321.6802,N,00630.3372,W,,8,1.03,61.7,M,55.2,M,,"));      // no quality
  p.feed(frame("GPGGA,092750,5321.6802,N,00630.3372,W,1,8,1.03,61.7,F,55.2,M,,"));     // altitude in feet
  p.feed(frame("GPGGA,092750,5321.6802,N,00630.3372,W,1,8,1.03,61.7,M,5x.2,M,,"));     // separation
  p.feed(frame("GPGGA,092750,5321.6802,N,00630.3372,W,1,8,-1.0,61.7,M,55.2,M,,"));     // HDOP
  p.feed(frame("GPRMC,123519,X,4807.038,N,01131.000,E,022.4,084.4,230394,003.1,W"));  // status X
  p.feed(frame("GPRMC,123519,A,4807.038,N,01131.000,E,022.4,084.4,230394,003.1,W,Q"));  // mode Q
  p.feed(frame("GPVTG,1e2,T,034.4,M,005.5,N,010.2,K"));                              // exponent
  p.feed(frame("GPGST,172814.0,0.006,0.023,0.020,273.6,-0.023,0.020,0.031"));         // negative sigma
  p.feed(frame("GPGST,172814.0,0.006,0.023,0.020,273.6,0.023,0.020,1.3.1"));          // sigma syntax
  EXPECT_EQ(p.stats().bad_field, 12u);
  p.feed(frame("GPGGA,092750.000,5321.6802,N,00630.3372,W,1,8,1.03,61.7,M,55.2,M,"));  // 14 fields
  p.feed(frame("GPGST,172814.0,0.006,0.023,0.020,273.6,0.023,0.020"));                 // 8 fields
  EXPECT_EQ(p.stats().bad_field_count, 2u);
  p.feed(frame("gpgga,1") + frame("GP GGA,1") + frame(""));
  EXPECT_EQ(p.stats().bad_address, 3u);
  EXPECT_EQ(p.stats().decoded, 2u);  // the two VTGs that followed a bad line
  EXPECT_EQ(p.stats().tolerated, 0u);
  p.feed("junk\r\n");
  EXPECT_EQ(p.stats().lines.garbage_bytes, 4u);
  // Nothing lost around the rejections: the next good sentence decodes.
  EXPECT_EQ(only<Gga>(p.feed(kGga)).size(), 1u);
}

TEST(NmeaParser, AcceptsLinesUpToTheLimitOnly)
{
  ParserConfig c;
  c.max_line_length = 40;
  Parser p(c);
  const std::string body38 = "GPXXX," + std::string(40 - 6 - 4, 'A');  // '$' + body + '*hh' = 40
  ASSERT_EQ(frame(body38).size(), 42u);
  p.feed(frame(body38));
  EXPECT_EQ(p.stats().ignored, 1u);
  p.feed(frame(body38 + "A"));
  EXPECT_EQ(p.stats().lines.too_long, 1u);
  EXPECT_LE(p.buffered(), c.max_line_length);
}

TEST(NmeaParser, ConfigValidation)
{
  ParserConfig c;
  EXPECT_NO_THROW(c.validate());
  c.max_line_length = 9000;
  EXPECT_THROW(c.validate(), ConfigError);
  c.max_line_length = 4;
  try
  {
    c.validate();
    FAIL() << "max_line_length 4 accepted";
  }
  catch (const ConfigError& e)
  {
    EXPECT_EQ(e.param(), "max_line_length");
  }
}

TEST(NmeaGarminLog, ExpectedFixAndCountsWithoutErrors)
{
  const std::string log = garminBytes();
  Parser p;
  const auto all = p.feed(log);
  const ParserStats s = p.stats();
  EXPECT_EQ(s.lines.lines, 22u);
  EXPECT_EQ(s.decoded, 6u);   // 2 RMC, 2 GGA, 2 VTG
  EXPECT_EQ(s.ignored, 16u);  // GSA, GSV, GLL and the $PGRM* sentences
  EXPECT_EQ(s.lines.bad_checksum, 0u);
  EXPECT_EQ(s.errors(), 0u);
  EXPECT_EQ(s.lines.garbage_bytes, 0u);

  const auto gga = only<Gga>(all);
  ASSERT_EQ(gga.size(), 2u);
  EXPECT_NEAR(*gga[0].latitude, 52.0 + 13.1439 / 60.0, 1e-12);   // 52° 13.1439' N
  EXPECT_NEAR(*gga[0].longitude, 21.0 + 0.6511 / 60.0, 1e-12);   // 21° 00.6511' E
  EXPECT_EQ(gga[0].quality, 2);                                   // DGPS
  EXPECT_DOUBLE_EQ(*gga[0].hdop, 0.9);
  EXPECT_DOUBLE_EQ(*gga[0].altitude, 137.2);
  EXPECT_DOUBLE_EQ(*gga[0].geoid_separation, 36.2);
  EXPECT_EQ(*gga[0].satellites, 10);
  EXPECT_DOUBLE_EQ(*gga[1].time, 9 * 3600 + 38 * 60 + 3.0);
  const auto rmc = only<Rmc>(all);
  ASSERT_EQ(rmc.size(), 2u);
  EXPECT_EQ(rmc[0].mode, 'D');
  EXPECT_EQ(*rmc[0].date, (Date{ 16, 3, 2005 }));
  EXPECT_DOUBLE_EQ(*rmc[0].magnetic_variation, 4.2);
  const auto vtg = only<Vtg>(all);
  ASSERT_EQ(vtg.size(), 2u);
  EXPECT_DOUBLE_EQ(*vtg[0].course_true, 226.0);
  EXPECT_DOUBLE_EQ(*vtg[0].speed, 0.0);
}

TEST(NmeaGarminLog, HeaderLinesAreGarbageButDoNotDisturb)
{
  std::ifstream in(ROMEO_GARMIN_LOG);
  std::stringstream raw;
  raw << in.rdbuf();
  Parser p;
  EXPECT_EQ(p.feed(raw.str()).size(), 6u);
  EXPECT_EQ(p.stats().errors(), 0u);
  EXPECT_GT(p.stats().lines.garbage_bytes, 0u);
}

TEST(NmeaGarminLog, RandomChunksGiveTheSameResult)
{
  const std::string log = garminBytes();
  Parser whole;
  const auto expected = whole.feed(log);
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 50; ++trial)
  {
    Parser p;
    std::vector<Sentence> got;
    std::size_t pos = 0;
    while (pos < log.size())
    {
      const std::size_t n = std::min<std::size_t>(log.size() - pos, 1 + rng() % 37);
      for (auto& s : p.feed(log.data() + pos, n))
        got.push_back(s);
      pos += n;
    }
    ASSERT_EQ(got.size(), expected.size());
    for (std::size_t i = 0; i < got.size(); ++i)
      EXPECT_EQ(got[i].index(), expected[i].index());
    EXPECT_EQ(only<Gga>(got)[1].time, only<Gga>(expected)[1].time);
    EXPECT_EQ(p.stats().errors(), 0u);
    EXPECT_EQ(p.stats().ignored, whole.stats().ignored);
  }
}

TEST(NmeaParser, RandomBytesNeverCrashAndStayBounded)
{
  std::mt19937_64 rng(42);
  Parser p;
  const std::string alphabet = "$*,.0123456789ABCDEFGPNSWEMTK\r\n";
  for (int i = 0; i < 2000; ++i)
  {
    std::string chunk(1 + rng() % 200, '\0');
    for (char& c : chunk)
      c = (rng() % 4 == 0) ? static_cast<char>(rng() % 256) : alphabet[rng() % alphabet.size()];
    p.feed(chunk);
    ASSERT_LE(p.buffered(), ParserConfig().max_line_length);
  }
  // Resynchronises: a valid sentence right after the noise decodes.
  p.feed("\r\n");
  EXPECT_EQ(only<Gga>(p.feed(kGga)).size(), 1u);
}

}  // namespace nmea
}  // namespace romeo
