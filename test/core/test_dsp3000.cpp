// KVH DSP-3000: fixed-width line encoding, line parsing with rejection counters and resync, the
// tripled command stream, chunked feeding and random bytes.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "romeo/core/dsp3000.h"

namespace romeo
{
namespace dsp3000
{

TEST(Dsp3000Encode, FixedWidthLinesAsTheDevicePrintsThem)
{
  EXPECT_EQ(encodeLine(0.015733, true), "       0.015733   1\r\n");
  EXPECT_EQ(encodeLine(-12.5, true), "     -12.500000   1\r\n");
  EXPECT_EQ(encodeLine(0.0, false), "       0.000000   0\r\n");
  EXPECT_EQ(encodeLine(-0.0000001, true), "       0.000000   1\r\n");  // no "-0.000000"
  EXPECT_EQ(encodeLine(374.999999, true).size(), 21u);
  EXPECT_EQ(encodeLine(NAN, true), "       0.000000   0\r\n");         // never a "nan" on the wire
  EXPECT_EQ(encodeLine(123456789.0, true), "123456789.000000   1\r\n"); // widened, still parseable
}

TEST(Dsp3000Encode, CommandsAreTripled)
{
  EXPECT_EQ(encodeCommand(Command::Rate), "RRR");
  EXPECT_EQ(encodeCommand(Command::IncrementalAngle), "AAA");
  EXPECT_EQ(encodeCommand(Command::IntegratedAngle), "PPP");
  EXPECT_EQ(encodeCommand(Command::Zero), "ZZZ");
}

TEST(Dsp3000Mode, CommandsSelectModesAndZeroKeepsIt)
{
  EXPECT_EQ(modeAfter(Command::IncrementalAngle, Mode::Rate), Mode::IncrementalAngle);
  EXPECT_EQ(modeAfter(Command::IntegratedAngle, Mode::Rate), Mode::IntegratedAngle);
  EXPECT_EQ(modeAfter(Command::Rate, Mode::IntegratedAngle), Mode::Rate);
  EXPECT_EQ(modeAfter(Command::Zero, Mode::IntegratedAngle), Mode::IntegratedAngle);
}

TEST(Dsp3000Parser, DecodesLinesAndFlags)
{
  LineParser p;
  const auto s = p.feed("       0.015733   1\r\n      -3.250000   0\r\n");
  ASSERT_EQ(s.size(), 2u);
  EXPECT_DOUBLE_EQ(s[0].value, 0.015733);
  EXPECT_TRUE(s[0].valid);
  EXPECT_DOUBLE_EQ(s[1].value, -3.25);
  EXPECT_FALSE(s[1].valid);
  EXPECT_EQ(p.stats().errors(), 0u);
  EXPECT_EQ(p.stats().empty_lines, 0u);  // CR LF is one terminator
}

TEST(Dsp3000Parser, RoundTripIsExactToSixDecimals)
{
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> rate(-375.0, 375.0);
  LineParser p;
  for (int i = 0; i < 1000; ++i)
  {
    const double v = rate(rng);
    const bool valid = (i % 7) != 0;
    const std::string line = encodeLine(v, valid);
    const auto s = p.feed(line);
    ASSERT_EQ(s.size(), 1u);
    EXPECT_NEAR(s[0].value, v, 0.5e-6 + 1e-12);
    EXPECT_EQ(s[0].valid, valid);
    EXPECT_EQ(encodeLine(s[0].value, s[0].valid), line);
  }
}

TEST(Dsp3000Parser, RejectsAndResyncsAtTheNextLine)
{
  LineParser p;
  const std::string good = "       0.015733   1\r\n";
  std::vector<Sample> got;
  auto feed = [&](const std::string& b) {
    for (const Sample& s : p.feed(b))
      got.push_back(s);
  };
  feed("KVH DSP-3000 v1.2\r\n" + good);           // banner text
  feed("       0.015733   2\r\n" + good);         // flag not 0/1
  feed("       0.0157.33   1\r\n" + good);        // two points
  feed("       0.015733\r\n" + good);             // truncated: no flag
  feed("       0.015733   1   7\r\n" + good);     // extra token
  feed("       1e-3   1\r\n" + good);             // exponent
  EXPECT_EQ(p.stats().bad_syntax, 6u);
  feed(std::string(60, ' ') + "1.0 1\r\n" + good);  // over-long
  EXPECT_EQ(p.stats().too_long, 1u);
  feed(std::string("   0.01\x00" "5733   1\r\n", 18) + good);  // NUL inside
  feed("   0.015733 \xff  1\r\n" + good);
  EXPECT_EQ(p.stats().bad_character, 2u);
  feed("\r\n\n");  // an empty CR LF line, then an empty LF line
  EXPECT_EQ(p.stats().empty_lines, 2u);
  EXPECT_EQ(got.size(), 9u);  // every good line after a bad one survived
  for (const Sample& s : got)
    EXPECT_DOUBLE_EQ(s.value, 0.015733);
  EXPECT_LE(p.buffered(), 40u);
}

TEST(Dsp3000Parser, ChunkedFeedingMatchesWholeFeeding)
{
  std::string stream;
  for (int i = 0; i < 200; ++i)
    stream += encodeLine(0.001 * i - 0.1, i % 11 != 0);
  stream.insert(1000, "garbage\r\n");
  LineParser whole;
  const auto expected = whole.feed(stream);
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 20; ++trial)
  {
    LineParser p;
    std::vector<Sample> got;
    for (std::size_t pos = 0; pos < stream.size();)
    {
      const std::size_t n = std::min<std::size_t>(stream.size() - pos, 1 + rng() % 25);
      for (const Sample& s : p.feed(stream.data() + pos, n))
        got.push_back(s);
      pos += n;
    }
    ASSERT_EQ(got.size(), expected.size());
    for (std::size_t i = 0; i < got.size(); ++i)
    {
      EXPECT_EQ(got[i].value, expected[i].value);
      EXPECT_EQ(got[i].valid, expected[i].valid);
    }
    EXPECT_EQ(p.stats().empty_lines, whole.stats().empty_lines);  // a CR LF split across reads
    EXPECT_EQ(p.stats().bad_syntax, whole.stats().bad_syntax);
  }
}

TEST(Dsp3000Commands, TripledCommandsCountOnceEvenWhenSplit)
{
  CommandParser c;
  auto cmds = c.feed("ZZ");
  ASSERT_EQ(cmds.size(), 1u);
  EXPECT_EQ(cmds[0], Command::Zero);
  EXPECT_TRUE(c.feed("Z").empty());                    // the third Z of the same command
  cmds = c.feed("RRRAAAPPP");
  ASSERT_EQ(cmds.size(), 3u);
  EXPECT_EQ(cmds[0], Command::Rate);
  EXPECT_EQ(cmds[1], Command::IncrementalAngle);
  EXPECT_EQ(cmds[2], Command::IntegratedAngle);
  EXPECT_EQ(c.feed("ZZZZZZ").size(), 2u);             // two tripled zeros back to back
  EXPECT_EQ(c.feed("Z\r\nZ").size(), 2u);             // separated: two commands
  EXPECT_EQ(c.feed("P").size(), 1u);                  // a single letter still counts
  EXPECT_EQ(c.feed("xQ?").size(), 0u);
  EXPECT_EQ(c.stats().garbage_bytes, 3u);
  EXPECT_EQ(c.stats().commands, 9u);
}

// What public DSP-3000 drivers write, byte for byte: MRPT's CGyroKVHDSP3000 sends 3 bytes per command,
// the letter, LF and the string's NUL ("R\n\0"; "P\n\0" then "Z\n\0" in its integrated mode);
// Clearpath's kvh dsp3000 node "ZZZ" then "RRR"/"AAA"/"PPP"; a rospy driver writes a letter three
// times in three writes.
TEST(Dsp3000Commands, WhatThirdPartyDriversSend)
{
  CommandParser c;
  auto cmds = c.feed(std::string("R\n\0", 3));
  ASSERT_EQ(cmds.size(), 1u);
  EXPECT_EQ(cmds[0], Command::Rate);
  cmds = c.feed(std::string("P\n\0", 3) + std::string("Z\n\0", 3));
  ASSERT_EQ(cmds.size(), 2u);
  EXPECT_EQ(cmds[0], Command::IntegratedAngle);
  EXPECT_EQ(cmds[1], Command::Zero);
  EXPECT_EQ(c.stats().garbage_bytes, 0u) << "LF and NUL are separators";
  cmds = c.feed("ZZZAAA");
  ASSERT_EQ(cmds.size(), 2u);
  EXPECT_EQ(cmds[0], Command::Zero);
  EXPECT_EQ(cmds[1], Command::IncrementalAngle);
  EXPECT_EQ(c.feed("P").size(), 1u);
  EXPECT_TRUE(c.feed("P").empty());
  EXPECT_TRUE(c.feed("P").empty());
  EXPECT_EQ(c.stats().commands, 6u);
  EXPECT_EQ(c.stats().garbage_bytes, 0u);
}

TEST(Dsp3000Fuzz, RandomBytesNeverCrashAndStayBounded)
{
  std::mt19937_64 rng(99);
  LineParser p;
  CommandParser c;
  const std::string alphabet = " 0123456789.-\r\n01RAPZ";
  for (int i = 0; i < 2000; ++i)
  {
    std::string chunk(1 + rng() % 100, '\0');
    for (char& ch : chunk)
      ch = (rng() % 5 == 0) ? static_cast<char>(rng() % 256) : alphabet[rng() % alphabet.size()];
    p.feed(chunk);
    c.feed(chunk);
    ASSERT_LE(p.buffered(), 40u);
  }
  p.feed("\n");
  EXPECT_EQ(p.feed("       0.015733   1\r\n").size(), 1u);
}

}  // namespace dsp3000
}  // namespace romeo
