// line_framing: the XOR checksum and hex digits against published sentences, the frame, the "*hh" tail
// check (bad checksum, no '*', short, wrong case), the line cutter's rejections and resynchronisation
// (both start conventions), and the parse-and-count loop's counters.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "romeo/core/devices/line_framing.h"

namespace romeo
{
namespace line_framing
{
namespace
{
// The NMEA 0183 GGA example printed in most references (e.g. gpsd's NMEA documentation): "*47".
const std::string kGgaBody = "GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,";

std::vector<std::string> split(LineSplitter& s, const std::string& bytes)
{
  std::vector<std::string> bodies;
  s.feed(bytes.data(), bytes.size(), bodies);
  return bodies;
}

std::vector<std::string> cut(LineCutter& c, const std::string& bytes)
{
  std::vector<std::string> lines;
  const char* d = bytes.data();
  std::size_t n = bytes.size();
  while (c.next(d, n))
    lines.push_back(c.line());
  EXPECT_EQ(n, 0u);
  return lines;
}
}  // namespace

TEST(LineFraming, ChecksumIsTheXorOfTheBody)
{
  EXPECT_EQ(checksum(kGgaBody), 0x47);
  EXPECT_EQ(checksum("S03R01234"), 0x36);  // values computed by a separate script
  EXPECT_EQ(checksum(""), 0x00);
  EXPECT_EQ(checksum("A"), 0x41);
  EXPECT_EQ(checksum("AA"), 0x00) << "XOR, not a sum";
  const std::string s = "GPGGA";
  EXPECT_EQ(checksum(s.data(), 2), 'G' ^ 'P');
}

TEST(LineFraming, HexDigitsBothCases)
{
  EXPECT_EQ(hexDigit('0', HexCase::Upper), 0);
  EXPECT_EQ(hexDigit('9', HexCase::Upper), 9);
  EXPECT_EQ(hexDigit('A', HexCase::Upper), 10);
  EXPECT_EQ(hexDigit('F', HexCase::Upper), 15);
  EXPECT_EQ(hexDigit('f', HexCase::Upper), -1) << "our own formats print upper case only";
  EXPECT_EQ(hexDigit('f', HexCase::Any), 15);
  EXPECT_EQ(hexDigit('a', HexCase::Any), 10);
  for (char c : std::string("Gg*/:@` \r"))
    EXPECT_EQ(hexDigit(c, HexCase::Any), -1) << c;
  EXPECT_EQ(hexByte('4', '7', HexCase::Upper), 0x47);
  EXPECT_EQ(hexByte('f', 'F', HexCase::Any), 0xFF);
  EXPECT_EQ(hexByte('f', 'F', HexCase::Upper), -1);
  EXPECT_EQ(hexByte('0', 'G', HexCase::Any), -1);
  std::string out;
  appendHex(out, 0x00);
  appendHex(out, 0x0A);
  appendHex(out, 0xA0);
  appendHex(out, 0xFF);
  EXPECT_EQ(out, "000AA0FF");
}

TEST(LineFraming, FrameAndWithChecksum)
{
  EXPECT_EQ(frame(kGgaBody), "$" + kGgaBody + "*47\r\n");
  EXPECT_EQ(frame(""), "$*00\r\n");
  EXPECT_EQ(frame("DCXSP,1,C,1.000,0.10000"), "$DCXSP,1,C,1.000,0.10000*2E\r\n");
  EXPECT_EQ(withChecksum("S03R01234", "\r"), "S03R01234*36\r");
  EXPECT_EQ(withChecksum("A", ""), "A*41");
}

TEST(LineFraming, CheckTail)
{
  EXPECT_EQ(checkTail(kGgaBody + "*47", HexCase::Upper), Check::Ok);
  EXPECT_EQ(checkTail(kGgaBody + "*46", HexCase::Upper), Check::BadChecksum);
  EXPECT_EQ(checkTail(kGgaBody + "*74", HexCase::Upper), Check::BadChecksum) << "digits swapped";
  EXPECT_EQ(checkTail("*00", HexCase::Upper), Check::Ok) << "an empty payload has checksum 0";
  EXPECT_EQ(checkTail(kGgaBody, HexCase::Any), Check::Malformed) << "no '*'";
  EXPECT_EQ(checkTail(kGgaBody + "*4", HexCase::Any), Check::Malformed) << "one digit";
  EXPECT_EQ(checkTail(kGgaBody + "*477", HexCase::Any), Check::Malformed) << "three digits";
  EXPECT_EQ(checkTail(kGgaBody + "*4G", HexCase::Any), Check::Malformed);
  EXPECT_EQ(checkTail("", HexCase::Any), Check::Malformed);
  EXPECT_EQ(checkTail("*0", HexCase::Any), Check::Malformed);
  // 0x2E: the hex of ".", lower case only matters for the letters.
  EXPECT_EQ(checkTail("DCXSP,1,C,1.000,0.10000*2e", HexCase::Any), Check::Ok);
  EXPECT_EQ(checkTail("DCXSP,1,C,1.000,0.10000*2e", HexCase::Upper), Check::Malformed);
}

TEST(LineSplitter, PassesVerifiedBodiesAndCountsEachRejection)
{
  LineSplitter s(1024);
  const std::string good = frame(kGgaBody);
  std::string bytes;
  bytes += "xy";                          // 2 garbage bytes
  bytes += good;                          // 1
  bytes += "$" + kGgaBody + "*46\r\n";    // bad checksum
  bytes += "$" + kGgaBody + "\r\n";       // no '*': malformed checksum
  bytes += "$GPGGA,1*4\r\n";              // one digit: malformed checksum
  bytes += "$GPGGA,12";                   // truncated by the next '$'
  bytes += good;                          // 2
  bytes += "$GPG\x01GA*00\r\n";           // control byte
  bytes += "$$" + kGgaBody + "*47\r\n";   // doubled start: one line, 3
  bytes += "$" + kGgaBody + "*47\n";      // LF alone ends a line too: 4
  const std::vector<std::string> bodies = split(s, bytes);
  ASSERT_EQ(bodies.size(), 4u);
  for (const std::string& b : bodies)
    EXPECT_EQ(b, kGgaBody);
  const SplitterStats st = s.stats();
  EXPECT_EQ(st.lines, 4u);
  EXPECT_EQ(st.garbage_bytes, 2u) << "CR and LF between lines are not garbage";
  EXPECT_EQ(st.bad_checksum, 1u);
  EXPECT_EQ(st.malformed_checksum, 2u);
  EXPECT_EQ(st.truncated, 1u);
  EXPECT_EQ(st.bad_character, 1u);
  EXPECT_EQ(st.too_long, 0u);
  EXPECT_EQ(st.rejected(), 5u);
  EXPECT_EQ(st.checksumErrors(), 3u);
  EXPECT_EQ(s.buffered(), 0u);
}

TEST(LineSplitter, LowerCaseDigitsAndAnEmptyLine)
{
  LineSplitter s;
  EXPECT_EQ(split(s, "$DCXSP,1,C,1.000,0.10000*2e\r\n").size(), 1u) << "receivers printing lower case";
  EXPECT_EQ(split(s, "$\r\n").size(), 0u);
  EXPECT_EQ(s.stats().malformed_checksum, 1u) << "'$' then the end: no checksum field";
  EXPECT_EQ(split(s, "$*00\r\n"), std::vector<std::string>{ "" }) << "an empty body is well framed";
}

TEST(LineSplitter, LengthCapCountsFromTheDollarToTheLastDigit)
{
  // max 16: "$" + 12 characters + "*hh" is 16 and passes; one more character is too long.
  const std::string twelve = "ABCDEFGHIJKL";
  LineSplitter s(16);
  ASSERT_EQ(frame(twelve).size(), 16u + 2u);
  EXPECT_EQ(split(s, frame(twelve)).size(), 1u);
  EXPECT_EQ(split(s, frame(twelve + "M")).size(), 0u);
  EXPECT_EQ(s.stats().too_long, 1u);
  EXPECT_LE(s.buffered(), 16u);
  EXPECT_EQ(split(s, frame(twelve)).size(), 1u) << "resynchronised at the next '$'";
}

TEST(LineSplitter, AnyChunkingGivesTheSameLinesAndCounts)
{
  std::string bytes = "junk" + frame(kGgaBody) + "$GPGGA,*00\r\n" + frame("A") + "$GPG" + frame(kGgaBody);
  LineSplitter whole;
  const std::vector<std::string> expected = split(whole, bytes);
  LineSplitter bytewise;
  std::vector<std::string> got;
  for (char c : bytes)
    bytewise.feed(&c, 1, got);
  EXPECT_EQ(got, expected);
  EXPECT_EQ(bytewise.stats().lines, whole.stats().lines);
  EXPECT_EQ(bytewise.stats().rejected(), whole.stats().rejected());
  EXPECT_EQ(bytewise.stats().garbage_bytes, whole.stats().garbage_bytes);
  EXPECT_EQ(whole.stats().lines, 3u);
}

TEST(LineCutter, KeptStartByteTruncatesARepeatedStart)
{
  // The sonar's convention: 'S' is part of the line, so "SS" ends a line of one byte.
  LineCutter c(CutterConfig{ 'S', true, 12, false });
  EXPECT_EQ(cut(c, "SS03R01234*36\r"), std::vector<std::string>{ "S03R01234*36" });
  EXPECT_EQ(c.stats().truncated, 1u);
  EXPECT_EQ(cut(c, "S03R0\x01" "234*36\r"), std::vector<std::string>{ "S03R0\x01" "234*36" })
      << "control bytes are left to the decoder when reject_control is off";
  EXPECT_EQ(cut(c, "S03R012345*36\r").size(), 0u);
  EXPECT_EQ(c.stats().too_long, 1u);
  EXPECT_EQ(cut(c, "xS03R01234*36").size(), 0u) << "no terminator yet";
  EXPECT_EQ(c.buffered(), 12u);
  EXPECT_EQ(c.stats().garbage_bytes, 1u);
  c.reset();
  EXPECT_EQ(c.buffered(), 0u);
  EXPECT_EQ(cut(c, "\r").size(), 0u) << "the partial line was dropped";
}

TEST(FramedParser, CountsEveryBodyOnceByOutcome)
{
  FramedParser<int> p(64);
  // A toy protocol: "OK,<n>" decodes to n, "IGN" is ignored, "ADDR", "COUNT", "FIELD" are rejected.
  auto decode = [](const std::string& body, int& out) {
    if (body.rfind("OK,", 0) == 0)
    {
      out = std::stoi(body.substr(3));
      return DecodeStatus::Decoded;
    }
    if (body == "IGN")
      return DecodeStatus::Ignored;
    if (body == "ADDR")
      return DecodeStatus::BadAddress;
    if (body == "COUNT")
      return DecodeStatus::BadFieldCount;
    return DecodeStatus::BadField;
  };
  const std::string bytes = frame("OK,7") + frame("IGN") + frame("ADDR") + frame("COUNT") + frame("FIELD") +
                            "$OK,8*00\r\n" + frame("OK,9");
  const std::vector<int> out = p.feed(bytes.data(), bytes.size(), decode);
  EXPECT_EQ(out, (std::vector<int>{ 7, 9 }));
  const FramedStats s = p.stats();
  EXPECT_EQ(s.decoded, 2u);
  EXPECT_EQ(s.ignored, 1u);
  EXPECT_EQ(s.bad_address, 1u);
  EXPECT_EQ(s.bad_field_count, 1u);
  EXPECT_EQ(s.bad_field, 1u);
  EXPECT_EQ(s.lines.lines, 6u);
  EXPECT_EQ(s.lines.bad_checksum, 1u);
  EXPECT_EQ(s.errors(), 4u) << "ignored is not an error";
  EXPECT_EQ(s.malformed(), 3u) << "the checksum error is counted apart";
  ++p.counts().decoded;
  EXPECT_EQ(p.stats().decoded, 3u) << "counts() reaches the counters stats() reports";
}

}  // namespace line_framing
}  // namespace romeo
