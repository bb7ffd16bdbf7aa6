// Sonar ring line protocol: byte-exact lines, no-echo encoding, round trips, rejection by reason
// with resync at the next 'S', chunked feeding and random bytes.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "romeo/core/devices/sonar_line/sonar_line.h"

namespace romeo
{
namespace sonar_line
{

TEST(SonarLineEncode, ByteExactLines)
{
  // Checksums computed independently (Python XOR): "S03R01234" -> 0x36, "S11R-----" -> 0x2C.
  EXPECT_EQ(encodeReading(3, 1.234), "S03R01234*36\r");
  EXPECT_EQ(encodeNoEcho(11), "S11R-----*2C\r");
  EXPECT_EQ(encodeReading(11, INFINITY), encodeNoEcho(11));
  EXPECT_EQ(encodeReading(11, NAN), encodeNoEcho(11));
  EXPECT_EQ(encodeReading(11, -0.5), encodeNoEcho(11));
  EXPECT_EQ(encodeReading(11, 100.0), encodeNoEcho(11));  // beyond 99.999 m
  EXPECT_EQ(encodeReading(0, 0.0).substr(0, 9), "S00R00000");
  EXPECT_EQ(encodeReading(7, 6.0004).substr(0, 9), "S07R06000");  // millimetre rounding
  EXPECT_EQ(encodeReading(123, 1.0).substr(0, 3), "S99");          // index clamped
  EXPECT_EQ(encodeReading(5, 1.0).size(), kLineLength + 1);
}

TEST(SonarLineParser, DecodesReadingsAndNoEcho)
{
  Parser p;
  const auto r = p.feed("S03R01234*36\rS11R-----*2C\r\n");
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0].index, 3);
  EXPECT_TRUE(r[0].echo);
  EXPECT_DOUBLE_EQ(r[0].range_m, 1.234);
  EXPECT_EQ(r[0].range_mm, 1234u);
  EXPECT_EQ(r[1].index, 11);
  EXPECT_FALSE(r[1].echo);
  EXPECT_TRUE(std::isinf(r[1].range_m));
  EXPECT_EQ(p.stats().errors(), 0u);
  EXPECT_EQ(p.stats().garbage_bytes, 0u);  // the LF after CR is not garbage
}

TEST(SonarLineParser, RoundTripToTheMillimetre)
{
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> range(0.0, 10.0);
  Parser p;
  for (int i = 0; i < 1000; ++i)
  {
    const int index = i % 24;
    const double m = (i % 13 == 0) ? INFINITY : range(rng);
    const std::string line = encodeReading(index, m);
    const auto r = p.feed(line);
    ASSERT_EQ(r.size(), 1u);
    EXPECT_EQ(r[0].index, index);
    EXPECT_EQ(r[0].echo, std::isfinite(m));
    if (std::isfinite(m))
    {
      EXPECT_NEAR(r[0].range_m, m, 0.0005 + 1e-12);
    }
    EXPECT_EQ(encodeReading(r[0].index, r[0].range_m), line);
  }
}

TEST(SonarLineParser, RejectsByReasonAndResyncsAtTheNextS)
{
  Parser p;
  const std::string good = "S03R01234*36\r";
  std::size_t got = 0;
  auto feed = [&](const std::string& b) { got += p.feed(b).size(); };
  feed("S03R01234*37\r" + good);    // checksum
  feed("S11R-----*2c\r" + good);    // lower-case hex: the format says upper case
  feed("S3R001234*36\r" + good);    // one-digit index
  feed("S03R0-234*36\r" + good);    // bad range digit
  feed("S03X01234*36\r" + good);    // no R
  EXPECT_EQ(p.stats().bad_checksum, 2u);
  EXPECT_EQ(p.stats().bad_syntax, 3u);
  feed("S03R012" + good);           // truncated by the next S
  feed("S03R0\r" + good);           // truncated by CR
  EXPECT_EQ(p.stats().truncated, 2u);
  feed("S03R01234*36XYZ\r" + good); // over-long
  EXPECT_EQ(p.stats().too_long, 1u);
  feed("R123\r" + good);            // MaxBotix line without index: garbage
  EXPECT_EQ(p.stats().garbage_bytes, 4u);
  EXPECT_EQ(got, 9u);
  EXPECT_LE(p.buffered(), kLineLength);
}

TEST(SonarLineParser, ChunkedFeedingMatchesWholeFeeding)
{
  std::string stream;
  for (int i = 0; i < 300; ++i)
    stream += encodeReading(i % 16, 0.15 + 0.01 * i);
  stream.insert(500, "noise\x01\x02");
  Parser whole;
  const auto expected = whole.feed(stream);
  std::mt19937_64 rng(13);
  for (int trial = 0; trial < 20; ++trial)
  {
    Parser p;
    std::vector<Reading> got;
    for (std::size_t pos = 0; pos < stream.size();)
    {
      const std::size_t n = std::min<std::size_t>(stream.size() - pos, 1 + rng() % 17);
      for (const Reading& r : p.feed(stream.data() + pos, n))
        got.push_back(r);
      pos += n;
    }
    ASSERT_EQ(got.size(), expected.size());
    for (std::size_t i = 0; i < got.size(); ++i)
    {
      EXPECT_EQ(got[i].index, expected[i].index);
      EXPECT_EQ(got[i].range_mm, expected[i].range_mm);
    }
    EXPECT_EQ(p.stats().errors(), whole.stats().errors());
  }
}

TEST(SonarLineFuzz, RandomBytesNeverCrashAndStayBounded)
{
  std::mt19937_64 rng(77);
  Parser p;
  const std::string alphabet = "SR*-0123456789ABCDEF\r\n";
  for (int i = 0; i < 3000; ++i)
  {
    std::string chunk(1 + rng() % 64, '\0');
    for (char& c : chunk)
      c = (rng() % 6 == 0) ? static_cast<char>(rng() % 256) : alphabet[rng() % alphabet.size()];
    p.feed(chunk);
    ASSERT_LE(p.buffered(), kLineLength);
  }
  EXPECT_EQ(p.feed("S03R01234*36\r").size(), 1u);  // 'S' resynchronises without a terminator first
}

}  // namespace sonar_line
}  // namespace romeo
