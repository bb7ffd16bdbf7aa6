// SICK LMS 2xx: CRC and command vectors from docs/reference.md (byte-exact), reply and scan encoding and
// decoding, the frame parser's resync after garbage, truncation and CRC errors, chunked feeding,
// wire time, and random bytes.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "romeo/core/config_check.h"
#include "romeo/core/sick_lms.h"
#include "romeo/core/sick_lms_commands.h"

namespace romeo
{
namespace sick_lms
{
namespace
{
std::vector<Frame> feedChunked(FrameParser& p, const Bytes& bytes, std::mt19937_64& rng, std::size_t max_chunk)
{
  std::vector<Frame> out;
  for (std::size_t pos = 0; pos < bytes.size();)
  {
    const std::size_t n = std::min<std::size_t>(bytes.size() - pos, 1 + rng() % max_chunk);
    for (Frame& f : p.feed(bytes.data() + pos, n))
      out.push_back(f);
    pos += n;
  }
  return out;
}

Bytes cat(std::initializer_list<Bytes> parts)
{
  Bytes out;
  for (const Bytes& b : parts)
    out.insert(out.end(), b.begin(), b.end());
  return out;
}
}  // namespace

TEST(SickLmsVectors, ReferenceTelegramsByteExact)
{
  EXPECT_EQ(encodeStatusRequest(), (Bytes{ 0x02, 0x00, 0x01, 0x00, 0x31, 0x15, 0x12 }));
  EXPECT_EQ(encodeStartContinuous(), (Bytes{ 0x02, 0x00, 0x02, 0x00, 0x20, 0x24, 0x34, 0x08 }));
  EXPECT_EQ(encodeStopContinuous(), (Bytes{ 0x02, 0x00, 0x02, 0x00, 0x20, 0x25, 0x35, 0x08 }));
  EXPECT_EQ(encodeSetBaud(Baud::B38400), (Bytes{ 0x02, 0x00, 0x02, 0x00, 0x20, 0x40, 0x50, 0x08 }));
  EXPECT_EQ(encodeSetVariant(180, Resolution::Half),
            (Bytes{ 0x02, 0x00, 0x05, 0x00, 0x3B, 0xB4, 0x00, 0x32, 0x00, 0x3B, 0x1F }));
  EXPECT_EQ(kAck, 0x06);
  // A published LMS 200 reply to a mode change (status byte 0x10, counted in the length).
  EXPECT_EQ(encodeModeReply(true), (Bytes{ 0x02, 0x80, 0x03, 0x00, 0xA0, 0x00, 0x10, 0x16, 0x0A }));
}

TEST(SickLmsVectors, CrcOfTheVectors)
{
  const Bytes status{ 0x02, 0x00, 0x01, 0x00, 0x31 };
  EXPECT_EQ(crc16(status), 0x1215);
  EXPECT_EQ(crc16(nullptr, 0), 0);
}

TEST(SickLmsCommands, BaudCodesAndOtherCommands)
{
  EXPECT_EQ(encodeSetBaud(Baud::B9600)[5], 0x42);
  EXPECT_EQ(encodeSetBaud(Baud::B19200)[5], 0x41);
  EXPECT_EQ(encodeSetBaud(Baud::B500000)[5], 0x48);
  Baud b = Baud::B9600;
  EXPECT_TRUE(baudFromRate(500000, b));
  EXPECT_EQ(b, Baud::B500000);
  EXPECT_FALSE(baudFromRate(57600, b));
  const Bytes inst = encodeInstallationMode();
  EXPECT_EQ(inst.size(), 4u + 10u + 2u);
  EXPECT_EQ(std::string(inst.begin() + 6, inst.begin() + 14), "SICK_LMS");
  EXPECT_EQ(valueCount(180, Resolution::Half), 361);
  EXPECT_EQ(valueCount(180, Resolution::One), 181);
  EXPECT_EQ(valueCount(100, Resolution::Quarter), 401);
  EXPECT_FALSE(supportedVariant(180, Resolution::Quarter));
  EXPECT_TRUE(supportedVariant(100, Resolution::Quarter));
  const Bytes units = encodeSetUnits(defaultConfigBlock(Units::Centimetres), Units::Millimetres);
  EXPECT_EQ(units.size(), 4u + 35u + 2u);
  EXPECT_EQ(units[4], kCmdWriteConfig);
  EXPECT_EQ(units[5 + kConfigUnitsOffset], 0x01);
}

TEST(SickLmsCommands, EmulatorDecodesEveryStartUpRequest)
{
  FrameParser p;
  const Bytes stream = cat({ encodeStatusRequest(), encodeSetBaud(Baud::B38400), encodeStartContinuous(),
                             encodeStopContinuous(), encodeInstallationMode(), encodeSetVariant(100, Resolution::Quarter),
                             encodeReadConfig(), encodeSetUnits(defaultConfigBlock(), Units::Millimetres),
                             encodeTelegram(0x00, 0x66, { 1, 2 }) });
  const auto frames = p.feed(stream);
  ASSERT_EQ(frames.size(), 9u);
  std::vector<Request> r;
  for (const Frame& f : frames)
    r.push_back(decodeRequest(f.telegram));
  EXPECT_EQ(r[0].kind, Request::Kind::Status);
  EXPECT_EQ(r[1].kind, Request::Kind::SetBaud);
  EXPECT_EQ(r[1].baud, Baud::B38400);
  EXPECT_EQ(r[2].kind, Request::Kind::StartContinuous);
  EXPECT_EQ(r[3].kind, Request::Kind::StopContinuous);
  EXPECT_EQ(r[4].kind, Request::Kind::Installation);
  EXPECT_EQ(r[4].password, "SICK_LMS");
  EXPECT_EQ(r[5].kind, Request::Kind::SetVariant);
  EXPECT_EQ(r[5].angle_deg, 100);
  EXPECT_EQ(r[5].resolution, 25);
  EXPECT_EQ(r[6].kind, Request::Kind::ReadConfig);
  EXPECT_EQ(r[7].kind, Request::Kind::WriteConfig);
  EXPECT_EQ(unitsOf(r[7].config), Units::Millimetres);
  EXPECT_EQ(r[8].kind, Request::Kind::Unknown);
}

TEST(SickLmsReplies, DriverDecodesTheEmulatorsReplies)
{
  FrameParser p;
  const ConfigBlock block = defaultConfigBlock(Units::Millimetres);
  const Bytes stream = cat({ { kAck }, encodeModeReply(false), { kAck }, encodeVariantReply(true, 180, Resolution::Half),
                             { kAck }, encodeConfigReply(block), { kAck }, encodeWriteConfigReply(true, block), { kNak } });
  const auto frames = p.feed(stream);
  ASSERT_EQ(frames.size(), 9u);
  EXPECT_EQ(frames[0].kind, Frame::Kind::Ack);
  EXPECT_EQ(frames[8].kind, Frame::Kind::Nak);
  bool done = true, accepted = false;
  int angle = 0;
  std::uint16_t res = 0;
  ConfigBlock got{};
  ASSERT_TRUE(decodeModeReply(frames[1].telegram, done));
  EXPECT_FALSE(done);
  EXPECT_EQ(*frames[1].telegram.status(), kDefaultStatus);
  ASSERT_TRUE(decodeVariantReply(frames[3].telegram, accepted, angle, res));
  EXPECT_TRUE(accepted);
  EXPECT_EQ(angle, 180);
  EXPECT_EQ(res, 50);
  ASSERT_TRUE(decodeConfigReply(frames[5].telegram, got));
  EXPECT_EQ(got, block);
  accepted = false;
  ASSERT_TRUE(decodeWriteConfigReply(frames[7].telegram, accepted, got));
  EXPECT_TRUE(accepted);
  EXPECT_FALSE(decodeModeReply(frames[3].telegram, done));  // not that reply
  EXPECT_EQ(p.stats().acks, 4u);
  EXPECT_EQ(p.stats().naks, 1u);
  EXPECT_EQ(p.stats().errors(), 0u);
}

TEST(SickLmsScan, EncodeDecode361ValuesWithFlagsAndUnits)
{
  std::vector<std::uint16_t> ranges(361);
  for (std::size_t i = 0; i < ranges.size(); ++i)
    ranges[i] = static_cast<std::uint16_t>(i * 20);
  ranges[10] = kNoReturn;
  const Bytes t = encodeScan(ranges, Units::Millimetres);
  // Header as a real 361-value scan: length 726 = command + count word + 722 + status.
  EXPECT_EQ(t.size(), 4u + 726u + 2u);
  EXPECT_EQ((Bytes(t.begin(), t.begin() + 7)), (Bytes{ 0x02, 0x80, 0xD6, 0x02, 0xB0, 0x69, 0x41 }));
  FrameParser p;
  const auto frames = p.feed(t);
  ASSERT_EQ(frames.size(), 1u);
  Scan s;
  ASSERT_TRUE(decodeScan(frames[0].telegram, s));
  EXPECT_EQ(s.ranges, ranges);
  EXPECT_EQ(s.units, Units::Millimetres);
  EXPECT_EQ(s.status, kDefaultStatus);
  EXPECT_TRUE(std::isinf(countsToRange(s.ranges[10], s.units)));
  EXPECT_DOUBLE_EQ(countsToRange(s.ranges[100], s.units), 2.0);
}

TEST(SickLmsScan, RangeWordMaskAndFlagBits)
{
  // Word 0xE123: range 0x0123 (291), flag bits 13-15 = 7 (fields A, B, C in 8 m mode).
  Bytes data{ 0x01, 0x00, 0x23, 0xE1, 0x10 };
  Telegram t;
  t.address = kSensorAddress;
  t.command = kReplyScan;
  t.data = data;
  Scan s;
  ASSERT_TRUE(decodeScan(t, s));
  EXPECT_EQ(s.ranges[0], 291);
  EXPECT_EQ(s.flags[0], 7);
  EXPECT_EQ(s.units, Units::Centimetres);
  t.data.push_back(0);  // size no longer matches the count
  EXPECT_FALSE(decodeScan(t, s));
  // Value count uses the low 2 bits of b1 only; b1's bits 3-4 give the partial-scan index.
  const Bytes big = encodeScan(std::vector<std::uint16_t>(401, 500), Units::Centimetres, 0x10, 2);
  FrameParser p;
  const auto frames = p.feed(big);
  ASSERT_EQ(frames.size(), 1u);
  ASSERT_TRUE(decodeScan(frames[0].telegram, s));
  EXPECT_EQ(s.ranges.size(), 401u);
  EXPECT_EQ(s.partial_index, 2);
}

TEST(SickLmsScan, MetresToCounts)
{
  EXPECT_EQ(rangeToCounts(1.2345, Units::Millimetres), 1235);  // rounded (1234.5 -> 1235 under binary rounding)
  EXPECT_EQ(rangeToCounts(12.34, Units::Centimetres), 1234);
  EXPECT_EQ(rangeToCounts(8.5, Units::Millimetres), kNoReturn);  // beyond the 8 m mode
  EXPECT_EQ(rangeToCounts(INFINITY, Units::Millimetres), kNoReturn);
  EXPECT_EQ(rangeToCounts(-1.0, Units::Millimetres), kNoReturn);
  EXPECT_EQ(rangeToCounts(NAN, Units::Centimetres), kNoReturn);
}

TEST(SickLmsTiming, WireTimeAt8N1)
{
  const Bytes scan = encodeScan(std::vector<std::uint16_t>(361, 1000), Units::Millimetres);
  EXPECT_NEAR(wireTime(scan, 38400.0), 732 * 10 / 38400.0, 1e-12);
  EXPECT_NEAR(wireTime(scan, 38400.0), 0.19, 0.01);  // docs/reference.md: ≈ 0.19 s
  EXPECT_DOUBLE_EQ(wireTime(7, 9600.0), 70.0 / 9600.0);
}

TEST(SickLmsParser, ResyncsAfterGarbageCrcErrorsAndTruncation)
{
  const Bytes good = encodeStartContinuous();
  Bytes crc_bad = good;
  crc_bad[5] ^= 0x01;
  Bytes truncated(good.begin(), good.begin() + 5);
  const Bytes stream = cat({ { 0x55, 0xAA, 0x02, 0x00, 0xFF, 0x7F }, good,  // STX with an absurd length
                             crc_bad, good, truncated, good,               // truncated then a real frame
                             { 0x02, 0x00, 0x00, 0x00 }, good });          // zero length
  FrameParser p;
  auto frames = p.feed(stream);
  // The truncated start reads the next telegram's bytes as its own, fails its CRC, and then a stray
  // STX inside announces 544 bytes: the last two telegrams wait behind it until the line is idle.
  EXPECT_EQ(frames.size(), 2u);
  EXPECT_GT(p.buffered(), 0u);
  for (Frame& f : p.idle())
    frames.push_back(f);
  ASSERT_EQ(frames.size(), 4u);
  for (const Frame& f : frames)
    EXPECT_EQ(f.telegram.data, (Bytes{ kModeContinuous }));
  EXPECT_GE(p.stats().bad_length, 2u);  // the absurd and the zero length (and strays inside)
  EXPECT_GE(p.stats().crc_errors, 2u);  // the corrupt frame and the truncated one
  EXPECT_EQ(p.stats().truncated, 1u);
  EXPECT_GT(p.stats().garbage_bytes, 0u);
  EXPECT_EQ(p.buffered(), 0u);
  EXPECT_TRUE(p.idle().empty());

  ParserConfig cfg;
  cfg.address = kSensorAddress;  // the driver side hears only the sensor
  FrameParser d(cfg);
  EXPECT_TRUE(d.feed(good).empty());
  EXPECT_EQ(d.stats().bad_address, 2u);  // its STX, and the 0x02 of its length field
  EXPECT_EQ(d.feed(encodeModeReply(true)).size(), 1u);
}

TEST(SickLmsParser, ChunkedFeedingMatchesWholeFeeding)
{
  std::vector<std::uint16_t> ranges(181);
  for (std::size_t i = 0; i < ranges.size(); ++i)
    ranges[i] = static_cast<std::uint16_t>(100 + i);
  Bytes stream;
  for (int k = 0; k < 20; ++k)
    stream = cat({ stream, { kAck }, encodeScan(ranges, Units::Centimetres), { 0x02, 0x13 } });
  FrameParser whole;
  auto expected = whole.feed(stream);
  for (Frame& f : whole.idle())
    expected.push_back(f);
  ASSERT_EQ(whole.stats().telegrams, 20u);
  ASSERT_EQ(expected.size(), 40u);  // 20 ACKs, 20 scans
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 20; ++trial)
  {
    FrameParser p;
    auto got = feedChunked(p, stream, rng, 64);
    for (Frame& f : p.idle())
      got.push_back(f);
    ASSERT_EQ(got.size(), expected.size());
    for (std::size_t i = 0; i < got.size(); ++i)
    {
      EXPECT_EQ(got[i].kind, expected[i].kind);
      EXPECT_EQ(got[i].telegram.data, expected[i].telegram.data);
    }
  }
  // With the driver's address filter the stray "02 13" is refused at once: nothing waits.
  ParserConfig cfg;
  cfg.address = kSensorAddress;
  FrameParser d(cfg);
  EXPECT_EQ(d.feed(stream).size(), 40u);
  EXPECT_EQ(d.stats().bad_address, 20u);
}

TEST(SickLmsParser, ConfigValidation)
{
  ParserConfig c;
  EXPECT_NO_THROW(c.validate());
  c.max_length = 0;
  EXPECT_THROW(c.validate(), ConfigError);
}

TEST(SickLmsFuzz, RandomBytesNeverCrashAndStayBounded)
{
  std::mt19937_64 rng(1234);
  FrameParser p;
  for (int i = 0; i < 3000; ++i)
  {
    Bytes chunk(1 + rng() % 300);
    for (auto& b : chunk)
      b = (rng() % 8 == 0) ? kStx : static_cast<std::uint8_t>(rng() % 256);
    p.feed(chunk);
    ASSERT_LE(p.buffered(), kMaxLength + 5);
  }
  // A real telegram after the noise is found once the noise's last candidate has failed.
  Bytes flush(kMaxLength + 6, 0x00);
  p.feed(flush);
  const auto frames = p.feed(encodeStatusRequest());
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].telegram.command, kCmdStatus);
}

}  // namespace sick_lms
}  // namespace romeo
