// The emulated SICK LMS 2xx against what real drivers send, without a line: every telegram of the
// LMS 2xx command set the emulator answers (byte-exact layouts, state changes: line speed after the
// reply, reset -> power-on telegram at 9600, monitoring mode stopping the stream, single scans), bad
// input (NAK, refusals), and the start-up sequences of three third-party drivers replayed telegram by
// telegram as their public source sends them, each reply checked the way that driver checks it:
// sicktoolbox's SickLMS2xx::Initialize (and ResetSick), Player's sicklms200 MainSetup/Main, MRPT's
// CSickLaserSerial::tryToOpenComms. Their framing is ours (STX, 0x00, length LE, command, data,
// CRC), so encodeTelegram(0x00, command, data) is the exact byte string each one writes.
#include <cmath>
#include <deque>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "romeo/core/config_check.h"
#include "romeo/core/sick_lms_device.h"
#include "romeo/core/sick_lms_startup.h"
#include "romeo/core/sick_lms_status.h"

using namespace romeo;
using namespace romeo::sick_lms;

namespace
{

/// A host on the line to the emulated sensor, in memory: it writes telegrams at its own rate and
/// collects the sensor's frames. When the two rates differ nothing gets through, as on a real line.
class Host
{
public:
  explicit Host(SickLmsDevice& device) : device_(device)
  {
    ParserConfig to_host;
    to_host.address = kSensorAddress;
    parser_ = FrameParser(to_host);
  }

  /// Writes command + data; returns what came back (ACK/NAK and telegrams).
  std::vector<Frame> send(std::uint8_t command, const Bytes& data = {})
  {
    return sendRaw(encodeTelegram(kHostAddress, command, data));
  }
  std::vector<Frame> sendRaw(const Bytes& bytes)
  {
    ++writes;
    if (baud != device_.baud())
      return {};
    FrameParser sensor_side;
    std::vector<Frame> out;
    for (const Frame& f : sensor_side.feed(bytes))
    {
      const SickLmsDevice::Answer a = device_.handle(f.telegram, now);
      last_answer = a;
      for (const Frame& r : parser_.feed(a.bytes))
        out.push_back(r);
    }
    return out;
  }
  /// The single reply telegram behind an ACK, or a failed expectation.
  Telegram reply(std::uint8_t command, const Bytes& data = {})
  {
    const std::vector<Frame> f = send(command, data);
    EXPECT_EQ(f.size(), 2u) << "command 0x" << std::hex << int(command);
    if (f.size() != 2u || f[0].kind != Frame::Kind::Ack || f[1].kind != Frame::Kind::Telegram)
    {
      ADD_FAILURE() << "no ACK + telegram for command 0x" << std::hex << int(command);
      return Telegram();
    }
    return f[1].telegram;
  }
  /// A reply as sicktoolbox's GetPayload and Player's ReadFromLaser index it: [0] is the command.
  static Bytes payload(const Telegram& t)
  {
    Bytes p;
    p.reserve(1 + t.data.size());  // (reserve first: GCC 12 warns falsely on insert into a 1-element vector)
    p.push_back(t.command);
    p.insert(p.end(), t.data.begin(), t.data.end());
    return p;
  }
  /// The whole telegram as MRPT's m_received_frame_buffer holds it: [0] STX, [4] command.
  static Bytes frame(const Telegram& t) { return encodeTelegram(t); }

  int baud = 9600;
  double now = 0.0;
  int writes = 0;
  SickLmsDevice::Answer last_answer;

private:
  SickLmsDevice& device_;
  FrameParser parser_;
};

unsigned le16(const Bytes& b, std::size_t i)
{
  return b[i] | (static_cast<unsigned>(b[i + 1]) << 8);
}

Bytes text(const std::string& s)
{
  return Bytes(s.begin(), s.end());
}

// ---------------------------------------------------------------------------------------------
// Each telegram, byte-exact.

TEST(SickLmsStatus, StatusBlockLayoutAtTheOffsetsSicktoolboxAndPlayerRead)
{
  SickLmsDevice sensor;
  Host host(sensor);
  const std::vector<Frame> f = host.send(kCmdStatus);
  ASSERT_EQ(f.size(), 2u);
  EXPECT_EQ(f[0].kind, Frame::Kind::Ack);
  const Bytes wire = encodeTelegram(f[1].telegram);
  // STX, 0x80, length 154 (command + 152 data + status), 0xB1; 160 bytes on the wire, as the Robotics
  // Library's SickLms200::dumpStatus expects (1 + 1 + 2 + 1 + 152 + 1 + 2).
  ASSERT_EQ(wire.size(), 160u);
  EXPECT_EQ((Bytes(wire.begin(), wire.begin() + 5)), (Bytes{ 0x02, 0x80, 0x9A, 0x00, 0xB1 }));
  const Bytes p = Host::payload(f[1].telegram);
  EXPECT_EQ(std::string(p.begin() + 1, p.begin() + 8), "V02.30 ");  // software version, 7 characters
  EXPECT_EQ(p[8], 0x25);       // operating mode: values on request (power-up)
  EXPECT_EQ(p[9], 0x00);       // device status: ok (sicktoolbox: non-zero is SICK_STATUS_ERROR)
  EXPECT_EQ(p[18], 0x00);      // variant type: standard
  EXPECT_EQ(p[102], 0x00);     // measuring mode 8 m / 80 m
  EXPECT_EQ(le16(p, 107), 180u);  // scan angle (Player's CheckLaserRes reads 107..110)
  EXPECT_EQ(le16(p, 109), 50u);   // resolution, 1/100 deg
  EXPECT_EQ(le16(p, 116), 0x8067u);  // 9600 baud
  EXPECT_EQ(p[119], 0x00);     // baud not permanent
  EXPECT_EQ(p[122], 0x00);     // units cm
  EXPECT_EQ(std::string(p.begin() + 124, p.begin() + 131), "V01.00 ");  // boot PROM version
  EXPECT_EQ(p[153], kDefaultStatus);
  EXPECT_EQ(p.size(), 154u);
  // The fields follow the state: continuous output, 38400, 1 degree, mm in the 32 m mode.
  host.reply(kCmdChangeMode, { 0x00, 'S', 'I', 'C', 'K', '_', 'L', 'M', 'S' });
  ConfigBlock b = defaultConfigBlock(Units::Millimetres);
  b[kConfigMeasuringModeOffset] = kMeasuringMode32m;
  host.reply(kCmdWriteConfig, Bytes(b.begin(), b.end()));
  host.reply(kCmdVariant, { 0xB4, 0x00, 0x64, 0x00 });
  host.reply(kCmdChangeMode, { 0x40 });
  host.baud = 38400;
  host.reply(kCmdChangeMode, { 0x24 });
  const Bytes q = Host::payload(host.reply(kCmdStatus));
  EXPECT_EQ(q[8], 0x24);
  EXPECT_EQ(q[102], kMeasuringMode32m);
  EXPECT_EQ(le16(q, 109), 100u);
  EXPECT_EQ(le16(q, 116), 0x8019u);  // 38400
  EXPECT_EQ(q[122], 0x01);
  StatusInfo info;
  ASSERT_TRUE(decodeStatusReply(host.reply(kCmdStatus), info));
  EXPECT_EQ(info.baud, Baud::B38400);
  EXPECT_EQ(info.resolution, Resolution::One);
  EXPECT_EQ(statusBaudWord(Baud::B19200), 0x8033);
  EXPECT_EQ(statusBaudWord(Baud::B500000), 0x8001);
}

TEST(SickLmsStatus, TypeErrorsResetAndPowerOnByteExact)
{
  SickLmsDevice sensor;
  Host host(sensor);
  // 0x3A -> 0xBA "LMS200;30106" + status.
  Bytes type = text("LMS200;30106");
  type.push_back(0x10);
  const Bytes ba = encodeTelegram(host.reply(kCmdType));
  EXPECT_EQ((Bytes(ba.begin(), ba.begin() + 5)), (Bytes{ 0x02, 0x80, 0x0E, 0x00, 0xBA }));
  EXPECT_EQ(Bytes(ba.begin() + 5, ba.end() - 2), type);
  std::string t;
  ASSERT_TRUE(decodeTypeReply(host.reply(kCmdType), t));
  EXPECT_EQ(t, "LMS200;30106");
  // 0x32 -> 0xB2 with no (type, code) pairs: sicktoolbox counts (payload length - 2) / 2 = 0 errors.
  const Bytes b2 = encodeTelegram(host.reply(kCmdErrors));
  ASSERT_EQ(b2.size(), 8u);
  EXPECT_EQ((Bytes(b2.begin(), b2.begin() + 6)), (Bytes{ 0x02, 0x80, 0x02, 0x00, 0xB2, 0x10 }));
  // 0x10 -> ACK, 0x91 + status, at the current rate.
  const std::vector<Frame> r = host.send(kCmdReset);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0].kind, Frame::Kind::Ack);
  EXPECT_EQ(encodeTelegram(r[1].telegram).size(), 8u);
  EXPECT_EQ(r[1].telegram.command, kReplyReset);
  EXPECT_EQ(r[1].telegram.data, (Bytes{ 0x10 }));
  // The power-on telegram: 0x90, the type designation, status.
  const Bytes on = encodePowerOnTelegram("LMS200;30106");
  EXPECT_EQ((Bytes(on.begin(), on.begin() + 5)), (Bytes{ 0x02, 0x80, 0x0E, 0x00, 0x90 }));
}

TEST(SickLmsDevice, ResetConfirmsThenRestartsAt9600AndSendsThePowerOnTelegram)
{
  SickLmsDeviceConfig c;
  c.reset_time = 2.0;
  c.validate();
  SickLmsDevice sensor(c);
  Host host(sensor);
  // Configure: mm, 100 deg x 0.25 deg, 38400, streaming.
  host.reply(kCmdChangeMode, { 0x00, 'S', 'I', 'C', 'K', '_', 'L', 'M', 'S' });
  const ConfigBlock mm = defaultConfigBlock(Units::Millimetres);
  host.reply(kCmdWriteConfig, Bytes(mm.begin(), mm.end()));
  host.reply(kCmdVariant, { 0x64, 0x00, 0x19, 0x00 });
  EXPECT_EQ(sensor.valueCount(), 401);
  host.reply(kCmdChangeMode, { 0x40 });
  host.baud = 38400;
  host.reply(kCmdChangeMode, { 0x24 });
  ASSERT_TRUE(sensor.streaming());
  // Reset at t = 10: the confirmation at 38400, then the line drops to 9600 and goes quiet.
  host.now = 10.0;
  const std::vector<Frame> r = host.send(kCmdReset);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[1].telegram.command, 0x91);
  EXPECT_EQ(host.last_answer.baud_after, 9600);
  EXPECT_TRUE(sensor.resetting());
  EXPECT_FALSE(sensor.streaming());
  EXPECT_EQ(sensor.baud(), 9600);
  host.baud = 9600;
  host.now = 11.0;
  EXPECT_TRUE(host.send(kCmdStatus).empty()) << "a restarting sensor answers nothing";
  EXPECT_EQ(sensor.stats().while_resetting, 1u);
  EXPECT_TRUE(sensor.poll(11.9).bytes.empty());
  const SickLmsDevice::Answer up = sensor.poll(12.0);
  Bytes expected = encodePowerOnTelegram("LMS200;30106");
  EXPECT_EQ(up.bytes, expected);
  EXPECT_FALSE(sensor.resetting());
  EXPECT_TRUE(sensor.poll(13.0).bytes.empty()) << "one power-on telegram per reset";
  // Up again at 9600, values on request, the power-up variant; the configuration block (EEPROM) kept.
  EXPECT_EQ(sensor.baud(), 9600);
  EXPECT_EQ(sensor.operatingMode(), kModeRequestOnly);
  EXPECT_EQ(sensor.valueCount(), 361);
  EXPECT_EQ(sensor.units(), Units::Millimetres);
  EXPECT_EQ(Host::payload(host.reply(kCmdStatus))[8], 0x25);
}

TEST(SickLmsDevice, LineSpeedsSwitchAfterTheReplyAtTheOldRate)
{
  const std::vector<std::pair<std::uint8_t, int>> codes = { { 0x40, 38400 }, { 0x41, 19200 }, { 0x48, 500000 },
                                                            { 0x42, 9600 } };
  SickLmsDevice sensor;
  Host host(sensor);
  for (const auto& c : codes)
  {
    const std::vector<Frame> f = host.send(kCmdChangeMode, { c.first });
    ASSERT_EQ(f.size(), 2u) << "answered at the old rate " << host.baud;
    bool done = false;
    ASSERT_TRUE(decodeModeReply(f[1].telegram, done));
    EXPECT_TRUE(done);
    EXPECT_EQ(host.last_answer.baud_after, c.second);
    EXPECT_EQ(sensor.baud(), c.second);
    EXPECT_TRUE(host.send(kCmdStatus).empty()) << "the host still at the old rate hears nothing";
    host.baud = c.second;
    EXPECT_EQ(host.send(kCmdStatus).size(), 2u);
  }
}

TEST(SickLmsDevice, OperatingModesMonitoringStopsTheStreamSingleScanOnRequest)
{
  SickLmsDevice sensor;
  Host host(sensor);
  EXPECT_EQ(sensor.operatingMode(), kModeRequestOnly);
  EXPECT_FALSE(sensor.streaming());
  host.reply(kCmdChangeMode, { 0x24 });
  EXPECT_TRUE(sensor.streaming());
  EXPECT_EQ(sensor.operatingMode(), 0x24);
  host.reply(kCmdChangeMode, { 0x25 });
  EXPECT_FALSE(sensor.streaming());
  EXPECT_EQ(sensor.operatingMode(), 0x25);
  // 0x30 0x01: ACK now, the scan behind it (the emulator casts it).
  const std::vector<Frame> f = host.send(kCmdRequestScan, { 0x01 });
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].kind, Frame::Kind::Ack);
  EXPECT_TRUE(host.last_answer.scan);
  EXPECT_FALSE(sensor.streaming()) << "a single scan does not start the stream";
  EXPECT_EQ(encodeScanRequest(), encodeTelegram(kHostAddress, 0x30, { 0x01 }));
  // Installation needs the password; a wrong one is refused (A0 01) and changes nothing.
  bool done = true;
  ASSERT_TRUE(decodeModeReply(host.reply(kCmdChangeMode, { 0x00, 'S', 'I', 'C', 'K', '_', 'P', 'L', 'S' }), done));
  EXPECT_FALSE(done);
  EXPECT_EQ(sensor.operatingMode(), 0x25);
  EXPECT_EQ(sensor.stats().refused, 1u);
  ASSERT_TRUE(decodeModeReply(host.reply(kCmdChangeMode, { 0x00, 'S', 'I', 'C', 'K', '_', 'L', 'M', 'S' }), done));
  EXPECT_TRUE(done);
  EXPECT_EQ(sensor.operatingMode(), kModeInstallation);
  // Continuous output leaves installation mode: a configuration write is refused again.
  host.reply(kCmdChangeMode, { 0x24 });
  bool accepted = true;
  ConfigBlock now{};
  const ConfigBlock mm = defaultConfigBlock(Units::Millimetres);
  ASSERT_TRUE(decodeWriteConfigReply(host.reply(kCmdWriteConfig, Bytes(mm.begin(), mm.end())), accepted, now));
  EXPECT_FALSE(accepted);
  EXPECT_EQ(unitsOf(now), Units::Centimetres);
}

TEST(SickLmsDevice, ConfigurationWritesFullPartialAndRefused)
{
  SickLmsDevice sensor;
  Host host(sensor);
  host.reply(kCmdChangeMode, { 0x00, 'S', 'I', 'C', 'K', '_', 'L', 'M', 'S' });
  ConfigBlock b = defaultConfigBlock();
  b[20] = 0x5A;  // a contour byte the emulator keeps but does not interpret
  bool accepted = false;
  ConfigBlock now{};
  ASSERT_TRUE(decodeWriteConfigReply(host.reply(kCmdWriteConfig, Bytes(b.begin(), b.end())), accepted, now));
  EXPECT_TRUE(accepted);
  EXPECT_EQ(now, b);
  // Player writes only the first 7 bytes (blanking 2, thresholds 2, availability, measuring mode,
  // units): those change, the rest is kept; the reply carries the whole block.
  ASSERT_TRUE(decodeWriteConfigReply(host.reply(kCmdWriteConfig, { 0, 0, 0, 0, 0x00, 0x01, 0x01 }), accepted, now));
  EXPECT_TRUE(accepted);
  EXPECT_EQ(now[kConfigMeasuringModeOffset], 0x01);
  EXPECT_EQ(unitsOf(now), Units::Millimetres);
  EXPECT_EQ(now[20], 0x5A);
  EXPECT_EQ(sensor.config(), now);
  // Values the emulator does not model are refused and change nothing: reflectivity mode 0x3F,
  // units 2, real-time indices (availability bit 0x02).
  for (const Bytes& bad : { Bytes{ 0, 0, 0, 0, 0x00, 0x3F, 0x01 }, Bytes{ 0, 0, 0, 0, 0x00, 0x00, 0x02 },
                            Bytes{ 0, 0, 0, 0, 0x02, 0x00, 0x01 } })
  {
    ASSERT_TRUE(decodeWriteConfigReply(host.reply(kCmdWriteConfig, bad), accepted, now));
    EXPECT_FALSE(accepted);
    EXPECT_EQ(now[kConfigMeasuringModeOffset], 0x01);
    EXPECT_EQ(unitsOf(now), Units::Millimetres);
  }
  EXPECT_EQ(sensor.stats().refused, 3u);
  // Too long (35 bytes) or empty is malformed: NAK.
  EXPECT_EQ(host.send(kCmdWriteConfig, Bytes(35, 0)).at(0).kind, Frame::Kind::Nak);
  EXPECT_EQ(host.send(kCmdWriteConfig).at(0).kind, Frame::Kind::Nak);
}

TEST(SickLmsDevice, MeasuringModeSetsTheRangeField)
{
  SickLmsDevice sensor;
  Host host(sensor);
  host.reply(kCmdChangeMode, { 0x00, 'S', 'I', 'C', 'K', '_', 'L', 'M', 'S' });
  const std::vector<float> ranges(361, 20.0f);
  // 8 m mode in mm: 20 m is beyond the 13-bit field's 8.182 m: no return (0x1FFF).
  host.reply(kCmdWriteConfig, { 0, 0, 0, 0, 0, kMeasuringMode8m, 0x01 });
  Scan s;
  FrameParser p;
  ASSERT_TRUE(decodeScan(p.feed(sensor.scanTelegram(ranges)).at(0).telegram, s));
  EXPECT_EQ(s.ranges[0], 0x1FFF);
  // 32 m mode (MRPT's mm set-up): 15 bits, 20000 mm; 33 m is beyond 32.758 m: 0x7FFF.
  host.reply(kCmdWriteConfig, { 0, 0, 0, 0, 0, kMeasuringMode32m, 0x01 });
  EXPECT_EQ(sensor.rangeMask(), 0x7FFF);
  std::vector<float> far = ranges;
  far[1] = 33.0f;
  ASSERT_TRUE(decodeScan(p.feed(sensor.scanTelegram(far)).at(0).telegram, s, 0x7FFF));
  EXPECT_EQ(s.ranges[0], 20000);
  EXPECT_EQ(s.ranges[1], 0x7FFF);
  EXPECT_EQ(s.units, Units::Millimetres);
  // 16 m mode: 14 bits.
  host.reply(kCmdWriteConfig, { 0, 0, 0, 0, 0, 0x04, 0x01 });
  EXPECT_EQ(sensor.rangeMask(), 0x3FFF);
  EXPECT_EQ(rangeToCounts(16.374, Units::Millimetres, 0x3FFF), 16374);
  EXPECT_EQ(rangeToCounts(16.375, Units::Millimetres, 0x3FFF), 0x3FFF);
  EXPECT_TRUE(std::isinf(countsToRange(0x3FF7, Units::Millimetres, 0x3FFF)));
}

TEST(SickLmsDevice, BadInputGetsNakAndChangesNothing)
{
  SickLmsDevice sensor;
  Host host(sensor);
  const std::vector<std::pair<std::uint8_t, Bytes>> bad = {
    { 0x66, { 1, 2 } },         // a command we do not model
    { kCmdStatus, { 0x00 } },   // status takes no data
    { kCmdChangeMode, { 0x27, 1, 0, 0x69, 1 } },  // a subrange mode we do not model
    { kCmdChangeMode, { 0x24, 0x00 } },           // the right mode with a stray byte
    { kCmdChangeMode, { 0x00, 'S', 'I', 'C', 'K' } },  // a short password
    { kCmdRequestScan, { 0x02 } },                // mean values: not modelled
    { kCmdVariant, { 0xB4, 0x00, 0x32 } },        // a short variant
  };
  for (const auto& b : bad)
  {
    const std::vector<Frame> f = host.send(b.first, b.second);
    ASSERT_EQ(f.size(), 1u);
    EXPECT_EQ(f[0].kind, Frame::Kind::Nak) << "command 0x" << std::hex << int(b.first);
    EXPECT_EQ(sensor.stats().last_nak_command, b.first);
  }
  EXPECT_EQ(sensor.stats().naks, bad.size());
  EXPECT_EQ(sensor.operatingMode(), kModeRequestOnly);
  EXPECT_EQ(sensor.baud(), 9600);
  // A telegram with a broken CRC never reaches the device: the frame parser counts and drops it.
  Bytes broken = encodeStatusRequest();
  broken.back() ^= 0x01;
  ParserConfig from_host;
  from_host.address = kHostAddress;
  FrameParser sensor_side(from_host);
  for (const Frame& f : sensor_side.feed(broken))
    EXPECT_NE(f.kind, Frame::Kind::Telegram);
  EXPECT_EQ(sensor_side.stats().crc_errors, 1u);
  EXPECT_EQ(sensor_side.stats().telegrams, 0u);
  // An unsupported variant (180 x 0.25, 90 deg) is acknowledged, refused, and the old one kept.
  bool accepted = true;
  int angle = 0;
  std::uint16_t res = 0;
  ASSERT_TRUE(decodeVariantReply(host.reply(kCmdVariant, { 0xB4, 0x00, 0x19, 0x00 }), accepted, angle, res));
  EXPECT_FALSE(accepted);
  EXPECT_EQ(angle, 180);
  EXPECT_EQ(res, 50);
  ASSERT_TRUE(decodeVariantReply(host.reply(kCmdVariant, { 0x5A, 0x00, 0x32, 0x00 }), accepted, angle, res));
  EXPECT_FALSE(accepted);
}

TEST(SickLmsDeviceConfig, BadValuesNamed)
{
  SickLmsDeviceConfig c;
  c.type = "";
  try
  {
    c.validate();
    ADD_FAILURE() << "empty type accepted";
  }
  catch (const ConfigError& e)
  {
    EXPECT_NE(std::string(e.what()).find("type"), std::string::npos);
  }
  c = SickLmsDeviceConfig();
  c.type = "LMS\x01";
  EXPECT_THROW(c.validate(), ConfigError);
  c = SickLmsDeviceConfig();
  c.reset_time = -1.0;
  EXPECT_THROW(c.validate(), ConfigError);
}

// ---------------------------------------------------------------------------------------------
// Third-party start-ups, replayed from their public source.

// MRPT 2.5.8 CSickLaserSerial::tryToOpenComms with COM_baudRate 38400 and mm_mode = 1:
// LMS_setupSerialComms tries 38400 first (the desired rate), then 9600: at each rate 20 25 (end
// continuous mode), then 31 (status) until a whole frame comes back; at the detected rate
// 20 40 (set 38400), checking frame[2] == 0x03, frame[4] == 0xA0, frame[6] == 0x10; then 31 at the
// new rate. LMS_sendMeasuringMode_cm_mm: 20 00 "SICK_LMS" (frame[4] == A0, [5] == 00), 74 (frame[4]
// == F4), the block sent back as 77 with frame[10] = 0x06 (32 m) and frame[11] = 0x01 (mm) (frame[4]
// == F7, [5] == 01), 20 25 (A0 00). LMS_startContinuousMode: 3B B4 00 32 00, 20 24 (any frame).
void mrptStartUp(Host& host, bool mm_mode)
{
  for (int rate : { 38400, 9600 })
  {
    host.baud = rate;
    host.send(0x20, { 0x25 });
    if (!host.send(0x31).empty())
      break;
  }
  ASSERT_EQ(host.baud, 9600) << "found at the power-up rate";
  const Bytes baud = Host::frame(host.reply(0x20, { 0x40 }));
  EXPECT_EQ(baud[2], 0x03);
  EXPECT_EQ(baud[4], 0xA0);
  EXPECT_EQ(baud[6], 0x10);
  host.baud = 38400;
  EXPECT_EQ(Host::frame(host.reply(0x31))[4], 0xB1);
  const Bytes inst = Host::frame(host.reply(0x20, text(std::string("\0SICK_LMS", 9))));
  EXPECT_EQ(inst[4], 0xA0);
  EXPECT_EQ(inst[5], 0x00);
  Bytes cfg = Host::frame(host.reply(0x74));
  ASSERT_EQ(cfg[4], 0xF4);
  ASSERT_GE(cfg.size(), 39u);
  cfg[10] = mm_mode ? 0x06 : 0x00;
  cfg[11] = mm_mode ? 0x01 : 0x00;
  const Bytes written = Host::frame(host.reply(0x77, Bytes(cfg.begin() + 5, cfg.begin() + 5 + 34)));
  EXPECT_EQ(written[4], 0xF7);
  EXPECT_EQ(written[5], 0x01);
  const Bytes mon = Host::frame(host.reply(0x20, { 0x25 }));
  EXPECT_EQ(mon[4], 0xA0);
  EXPECT_EQ(mon[5], 0x00);
  host.reply(0x3B, { 0xB4, 0x00, 0x32, 0x00 });
  host.reply(0x20, { 0x24 });
}

/// MRPT's waitContinuousSampleFrame on a 0xB0 frame: n = info & 0x1FF, mm if (info & 0xC000) >> 14,
/// value & (mm ? 0x7FFF : 0x1FFF) times 0.001 or 0.01.
std::vector<float> mrptRanges(const Bytes& frame)
{
  const int info = frame[5] | (frame[6] << 8);
  const int n = info & 0x01FF;
  const bool mm = ((info & 0xC000) >> 14) != 0;
  std::vector<float> out(n);
  for (int i = 0; i < n; ++i)
    out[i] = ((frame[7 + i * 2] | (frame[8 + i * 2] << 8)) & (mm ? 0x7FFF : 0x1FFF)) * (mm ? 0.001f : 0.01f);
  return out;
}

TEST(SickLmsThirdParty, MrptCSickLaserSerialStartUpMillimetres)
{
  SickLmsDevice sensor;
  Host host(sensor);
  mrptStartUp(host, true);
  EXPECT_TRUE(sensor.streaming());
  EXPECT_EQ(sensor.baud(), 38400);
  EXPECT_EQ(sensor.units(), Units::Millimetres);
  EXPECT_EQ(measuringModeOf(sensor.config()), kMeasuringMode32m);
  std::vector<float> ranges(361, 12.345f);  // beyond the 8 m mode, within the 32 m one
  ranges[7] = std::numeric_limits<float>::infinity();
  const std::vector<float> got = mrptRanges(sensor.scanTelegram(ranges));
  ASSERT_EQ(got.size(), 361u);
  EXPECT_NEAR(got[0], 12.345f, 1e-6);
  EXPECT_GT(got[7], 32.7f) << "no return lands above MRPT's maxRange (32.7 m in mm mode): invalid";
  // Our own driver afterwards (the block kept the 32 m mode): it writes the 8 m mode back.
  host.baud = 9600;
  class Link : public SickLmsLink
  {
  public:
    explicit Link(Host& h) : h_(h) {}
    void send(const Bytes& b) override
    {
      for (const Frame& f : h_.sendRaw(b))
        rx_.push_back(f);
    }
    void setBaud(int baud) override { h_.baud = baud; }
    int baud() const override { return h_.baud; }
    std::optional<Frame> receive(double) override
    {
      if (rx_.empty())
        return std::nullopt;
      Frame f = rx_.front();
      rx_.pop_front();
      return f;
    }

  private:
    Host& h_;
    std::deque<Frame> rx_;
  } link(host);
  SickLmsStartupConfig c;
  c.reply_timeout = 0.02;
  const SickLmsSetup s = startSickLms(link, c);
  EXPECT_EQ(s.found_baud, 38400);
  EXPECT_EQ(measuringModeOf(sensor.config()), kMeasuringMode8m);
  EXPECT_EQ(sensor.units(), Units::Millimetres);
  EXPECT_TRUE(sensor.streaming());
}

TEST(SickLmsThirdParty, MrptCSickLaserSerialStartUpCentimetres)
{
  SickLmsDevice sensor;
  Host host(sensor);
  mrptStartUp(host, false);
  EXPECT_TRUE(sensor.streaming());
  EXPECT_EQ(sensor.units(), Units::Centimetres);
  const std::vector<float> got = mrptRanges(sensor.scanTelegram(std::vector<float>(361, 12.34f)));
  ASSERT_EQ(got.size(), 361u);
  EXPECT_NEAR(got[100], 12.34f, 1e-5);
}

// sicktoolbox SickLMS2xx::Initialize(38400): _setSessionBaud(0x40) at 9600 (reply 0xA0, then the
// terminal at 38400); on a timeout _testSickBaud at 9600, 19200, 38400, 500k with _getSickErrors
// (0x32 -> 0xB2) and _setSessionBaud again. Then _setSickOpModeMonitorRequestValues (20 25, payload
// [1] == 0x00), _getSickType (0x3A; type string found by substring), _getSickStatus (0x31: operating
// mode [8], status [9], measuring mode [102], angle [107], resolution [109], units [122]),
// _getSickConfig (0x74: block at payload [1]). SetSickMeasuringUnits(mm) -> _setSickConfig:
// installation (20 00 SICK_LMS), 77 + 34 bytes (payload [1] == 0x01), 20 25, 0x31. GetSickScan:
// 20 24, then 0xB0 frames.
void sicktoolboxInitialize(Host& host)
{
  host.baud = 9600;
  std::vector<Frame> f = host.send(0x20, { 0x40 });
  if (f.empty())
  {
    for (int rate : { 9600, 19200, 38400, 500000 })
    {
      host.baud = rate;
      if (!host.send(0x32).empty())
        break;
    }
    f = host.send(0x20, { 0x40 });
  }
  ASSERT_EQ(f.size(), 2u);
  EXPECT_EQ(f[1].telegram.command, 0xA0);
  host.baud = 38400;
  EXPECT_EQ(Host::payload(host.reply(0x20, { 0x25 }))[1], 0x00);
  const Bytes type = Host::payload(host.reply(0x3A));
  EXPECT_NE(std::string(type.begin() + 1, type.end() - 1).find("LMS200;30106"), std::string::npos);
  const Bytes status = Host::payload(host.reply(0x31));
  EXPECT_EQ(status[8], 0x25);
  EXPECT_EQ(status[9], 0x00);
  EXPECT_EQ(le16(status, 107), 180u);
  EXPECT_EQ(le16(status, 109), 50u);
  const Bytes cfg = Host::payload(host.reply(0x74));
  ASSERT_EQ(cfg.size(), 1u + 34u + 1u);
}

TEST(SickLmsThirdParty, SicktoolboxInitializeUnitsAndScan)
{
  SickLmsDevice sensor;
  Host host(sensor);
  sicktoolboxInitialize(host);
  // SetSickMeasuringUnits(SICK_MEASURING_UNITS_MM)
  EXPECT_EQ(Host::payload(host.reply(0x20, text(std::string("\0SICK_LMS", 9))))[1], 0x00);
  ConfigBlock b = defaultConfigBlock(Units::Millimetres);
  const Bytes w = Host::payload(host.reply(0x77, Bytes(b.begin(), b.end())));
  EXPECT_EQ(w[1], 0x01);
  EXPECT_EQ(w[2 + kConfigUnitsOffset], 0x01);
  EXPECT_EQ(Host::payload(host.reply(0x20, { 0x25 }))[1], 0x00);
  EXPECT_EQ(Host::payload(host.reply(0x31))[122], 0x01);
  // GetSickScan
  EXPECT_EQ(Host::payload(host.reply(0x20, { 0x24 }))[1], 0x00);
  EXPECT_TRUE(sensor.streaming());
  Scan s;
  FrameParser p;
  ASSERT_TRUE(decodeScan(p.feed(sensor.scanTelegram(std::vector<float>(361, 3.0f))).at(0).telegram, s));
  EXPECT_EQ(s.ranges[0], 3000);
}

TEST(SickLmsThirdParty, SicktoolboxFindsASensorAlreadyAt38400AndResets)
{
  SickLmsDevice sensor;
  Host host(sensor);
  sicktoolboxInitialize(host);
  host.reply(0x20, { 0x24 });
  // A second Initialize (driver restart): 20 40 at 9600 goes unheard, the baud test finds 38400.
  const int before = host.writes;
  sicktoolboxInitialize(host);
  EXPECT_EQ(host.writes - before, 1 + 3 + 1 + 4) << "20 40, 32 at 9600, 19200, 38400, 20 40, then 4 requests";
  // ResetSick: 0x10 -> 0x91 (60 s), the terminal at 9600, the power-on telegram 0x90 (30 s), Initialize.
  host.now = 100.0;
  const Telegram r = host.reply(0x10);
  EXPECT_EQ(r.command, 0x91);
  host.baud = 9600;
  const SickLmsDevice::Answer up = sensor.poll(101.0);
  FrameParser p;
  const std::vector<Frame> f = p.feed(up.bytes);
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].telegram.command, 0x90);
  sicktoolboxInitialize(host);
}

// Player's sicklms200 MainSetup with its defaults (connect rates 9600, 38400, 500000; transfer 38400;
// resolution 50, intensity on, range_res 1 mm, high_avail off). Player calls the 0xA0 reply "ACK"
// and 0x92 "NACK"; ReadFromLaser returns the payload from the command byte without the status.
// RequestLaserStopStream (20 25 -> A0), SetLaserSpeed (20 40 -> A0), GetLaserType (3A -> BA, the
// type copied as a C string), SetLaserMode (20 00 "SICK_" + the type's first three letters -> A0),
// SetLaserRes: GetLaserStatus (31 -> B1; [107..110] against 180/50, 3B only if they differ),
// SetLaserConfig: 74 -> F4, compared at [5] (availability), [6] (measuring mode = intensity),
// [7] (units), and if any differs 77 + the first 7 block bytes (F7). Main: RequestLaserData 20 24 (A0),
// then ReadLaserData: count = [1] | ([2] & 0x3F) << 8, ranges (v & 0x1FFF) mm.
TEST(SickLmsThirdParty, PlayerSicklms200MainSetupAndData)
{
  SickLmsDevice sensor;
  Host host(sensor);
  host.baud = 9600;
  EXPECT_EQ(host.reply(0x20, { 0x25 }).command, 0xA0);
  EXPECT_EQ(host.reply(0x20, { 0x40 }).command, 0xA0);
  host.baud = 38400;
  const Bytes type = Host::payload(host.reply(0x3A));
  ASSERT_EQ(type[0], 0xBA);
  const std::string laser_type(type.begin() + 1, type.end() - 1);
  EXPECT_EQ(laser_type, "LMS200;30106");
  Bytes pw = text(std::string("\0SICK_", 6) + laser_type.substr(0, 3));
  EXPECT_EQ(host.reply(0x20, pw).command, 0xA0);
  EXPECT_EQ(sensor.operatingMode(), kModeInstallation) << "SICK_ + LMS is the password";
  const Bytes status = Host::payload(host.reply(0x31));
  ASSERT_EQ(status[0], 0xB1);
  EXPECT_EQ(status[107], 180);
  EXPECT_EQ(status[108], 0);
  EXPECT_EQ(status[109], 50);
  EXPECT_EQ(status[110], 0);
  Bytes cfg = Host::payload(host.reply(0x74));
  ASSERT_EQ(cfg[0], 0xF4);
  const bool differs = cfg[5] != 0 || cfg[6] != 1 || cfg[7] != 1;
  ASSERT_TRUE(differs) << "the power-up block has neither intensity mode nor mm";
  cfg[5] = 0x00;
  cfg[6] = 0x01;
  cfg[7] = 0x01;
  EXPECT_EQ(host.reply(0x77, Bytes(cfg.begin() + 1, cfg.begin() + 8)).command, 0xF7);
  EXPECT_EQ(measuringModeOf(sensor.config()), 0x01);
  EXPECT_EQ(sensor.units(), Units::Millimetres);
  EXPECT_EQ(host.reply(0x20, { 0x24 }).command, 0xA0);
  ASSERT_TRUE(sensor.streaming());
  FrameParser p;
  const Bytes raw = Host::payload(p.feed(sensor.scanTelegram(std::vector<float>(361, 4.321f))).at(0).telegram);
  ASSERT_EQ(raw[0], 0xB0);
  const int count = raw[1] | ((raw[2] & 0x3F) << 8);
  ASSERT_EQ(count, 361);
  const int v = raw[3] | (raw[4] << 8);
  EXPECT_EQ(v & 0x1FFF, 4321);
}

}  // namespace
