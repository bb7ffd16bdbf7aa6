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

TEST(NmeaParser, TalkersAndUnknownSentencesAreIgnoredNotErrors)
{
  Parser p;
  EXPECT_TRUE(p.feed(frame("GAGGA,092750.000,5321.6802,N,00630.3372,W,1,8,1.03,61.7,M,55.2,M,,")).empty());
  EXPECT_TRUE(p.feed(frame("GPGSA,A,3,03,06,,,,,,,,,,,1.6,0.9,1.3") + frame("PGRME,1.7,M,2.4,M,3.0,M")).empty());
  EXPECT_EQ(p.stats().ignored, 3u);
  EXPECT_EQ(p.stats().errors(), 0u);

  ParserConfig any;
  any.accept_any_talker = true;
  Parser q(any);
  EXPECT_EQ(q.feed(frame("GAGGA,092750.000,5321.6802,N,00630.3372,W,1,8,1.03,61.7,M,55.2,M,,")).size(), 1u);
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
  p.feed("$" + std::string(120, 'A') + "\r\n" + kVtg);
  EXPECT_EQ(p.stats().lines.too_long, 1u);
  p.feed(std::string("$GPV\x01TG") + "\r\n");
  EXPECT_EQ(p.stats().lines.bad_character, 1u);
  p.feed(frame("GPGGA,092750.000,5371.6802,N,00630.3372,W,1,8,1.03,61.7,M,55.2,M,,"));  // 71 minutes
  p.feed(frame("GPGGA,256000,5321.6802,N,00630.3372,W,1,8,1.03,61.7,M,55.2,M,,"));     // hour 25
  p.feed(frame("GPGGA,092750,5321.6802,Q,00630.3372,W,1,8,1.03,61.7,M,55.2,M,,"));     // hemisphere
  p.feed(frame("GPGGA,092750,5321.6802,N,00630.3372,W,,8,1.03,61.7,M,55.2,M,,"));      // no quality
  p.feed(frame("GPRMC,123519,X,4807.038,N,01131.000,E,022.4,084.4,230394,003.1,W"));  // status X
  p.feed(frame("GPVTG,1e2,T,034.4,M,005.5,N,010.2,K"));                              // exponent
  EXPECT_EQ(p.stats().bad_field, 6u);
  p.feed(frame("gpgga,1") + frame("GPGGAX,1") + frame(""));
  EXPECT_EQ(p.stats().bad_address, 3u);
  EXPECT_EQ(p.stats().decoded, 2u);  // the two VTGs that followed a bad line
  p.feed("junk\r\n");
  EXPECT_EQ(p.stats().lines.garbage_bytes, 4u);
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
    ASSERT_LE(p.buffered(), 100u);
  }
  // Resynchronises: a valid sentence right after the noise decodes.
  p.feed("\r\n");
  EXPECT_EQ(only<Gga>(p.feed(kGga)).size(), 1u);
}

}  // namespace nmea
}  // namespace romeo
