// The device logic on each end of the emulated lines, without a line: the SICK start-up against the
// emulated sensor (baud search, variant, units, continuous output, failures named by step), the
// sensor's byte-exact replies, the DSP-3000's output modes, the DCX controller's status bits.
#include <cmath>
#include <deque>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "romeo/core/config_check.h"
#include "romeo/core/dcx_controller.h"
#include "romeo/core/dsp3000_device.h"
#include "romeo/core/sick_lms_device.h"
#include "romeo/core/sick_lms_startup.h"

using namespace romeo;
using namespace romeo::sick_lms;

namespace
{

Bytes hex(std::initializer_list<int> v)
{
  Bytes b;
  for (int x : v)
    b.push_back(static_cast<std::uint8_t>(x));
  return b;
}

/// The line between the driver's start-up and the emulated sensor, in memory. Bytes sent while the
/// two ends' rates differ are lost, as on a real line.
class MemoryLink : public SickLmsLink
{
public:
  explicit MemoryLink(SickLmsDevice& device) : device_(device)
  {
    ParserConfig to_sensor;
    to_sensor.address = kHostAddress;
    sensor_side_ = FrameParser(to_sensor);
    ParserConfig to_host;
    to_host.address = kSensorAddress;
    host_side_ = FrameParser(to_host);
  }
  void send(const Bytes& bytes) override
  {
    ++requests;
    if (baud_ != device_.baud() || dead)
      return;
    for (const Frame& f : sensor_side_.feed(bytes))
    {
      if (f.kind != Frame::Kind::Telegram)
        continue;
      const SickLmsDevice::Answer a = device_.handle(f.telegram, 0.0);
      for (const Frame& r : host_side_.feed(a.bytes))
        rx_.push_back(r);
    }
  }
  void setBaud(int baud) override { baud_ = baud; }
  int baud() const override { return baud_; }
  std::optional<Frame> receive(double) override
  {
    if (rx_.empty())
      return std::nullopt;
    Frame f = rx_.front();
    rx_.pop_front();
    return f;
  }
  int requests = 0;
  bool dead = false;

private:
  SickLmsDevice& device_;
  FrameParser sensor_side_, host_side_;
  std::deque<Frame> rx_;
  int baud_ = 9600;
};

SickLmsStartupConfig fastConfig()
{
  SickLmsStartupConfig c;
  c.reply_timeout = 0.02;
  c.validate();
  return c;
}

TEST(SickStartup, FromPowerUpTo38400MillimetresStreaming)
{
  SickLmsDevice sensor;
  MemoryLink link(sensor);
  const SickLmsSetup s = startSickLms(link, fastConfig());
  EXPECT_EQ(s.found_baud, 9600);
  EXPECT_EQ(s.baud, 38400);
  EXPECT_EQ(link.baud(), 38400);
  EXPECT_EQ(sensor.baud(), 38400);
  EXPECT_TRUE(sensor.streaming());
  EXPECT_EQ(sensor.units(), Units::Millimetres);
  EXPECT_EQ(sensor.angle(), 180);
  EXPECT_EQ(sensor.resolution(), Resolution::Half);
  EXPECT_EQ(sensor.valueCount(), 361);
  EXPECT_EQ(s.units, Units::Millimetres);
}

TEST(SickStartup, FindsASensorAlreadyAtTheWorkingRate)
{
  SickLmsDevice sensor;
  MemoryLink first(sensor);
  startSickLms(first, fastConfig());
  // A driver restart: the sensor kept 38400 and is streaming; the host starts at 9600 again.
  MemoryLink again(sensor);
  const SickLmsSetup s = startSickLms(again, fastConfig());
  EXPECT_EQ(s.found_baud, 38400);
  EXPECT_TRUE(sensor.streaming());
}

TEST(SickStartup, OneDegreeCentimetres)
{
  SickLmsDevice sensor;
  MemoryLink link(sensor);
  SickLmsStartupConfig c = fastConfig();
  c.resolution_cdeg = 100;
  c.millimetres = false;
  c.baud = 9600;
  const SickLmsSetup s = startSickLms(link, c);
  EXPECT_EQ(s.baud, 9600);
  EXPECT_EQ(sensor.valueCount(), 181);
  EXPECT_EQ(sensor.units(), Units::Centimetres);
}

std::string startupError(MemoryLink& link, const SickLmsStartupConfig& c)
{
  try
  {
    startSickLms(link, c);
  }
  catch (const SerialError& e)
  {
    return e.what();
  }
  return "(started)";
}

TEST(SickStartup, NoSensorNamesTheRatesTried)
{
  SickLmsDevice sensor;
  MemoryLink link(sensor);
  link.dead = true;
  EXPECT_EQ(startupError(link, fastConfig()), "no answer from the sensor at 9600, 38400, 19200, 500000 baud");
}

TEST(SickStartup, WrongPasswordNamesTheStep)
{
  SickLmsDevice sensor;
  MemoryLink link(sensor);
  SickLmsStartupConfig c = fastConfig();
  c.password = "NOT_SICK";
  EXPECT_EQ(startupError(link, c), "installation mode: refused (wrong password?)");
  EXPECT_FALSE(sensor.streaming());
}

TEST(SickStartupConfig, BadValuesNamed)
{
  SickLmsStartupConfig c;
  c.resolution_cdeg = 25;
  EXPECT_THROW(c.validate(), ConfigError);
  c = SickLmsStartupConfig();
  c.baud = 115200;
  EXPECT_THROW(c.validate(), ConfigError);
  c = SickLmsStartupConfig();
  c.angle_deg = 90;
  EXPECT_THROW(c.validate(), ConfigError);
}

TEST(SickDevice, ByteExactAnswers)
{
  SickLmsDevice sensor;
  FrameParser p;
  auto answer = [&](const Bytes& request) {
    const std::vector<Frame> f = p.feed(request);
    EXPECT_EQ(f.size(), 1u);
    return sensor.handle(f.at(0).telegram, 0.0);
  };
  // Stop continuous output: ACK, then the published LMS 200 reply 02 80 03 00 A0 00 10 16 0A.
  EXPECT_EQ(answer(hex({ 0x02, 0x00, 0x02, 0x00, 0x20, 0x25, 0x35, 0x08 })).bytes,
            hex({ 0x06, 0x02, 0x80, 0x03, 0x00, 0xA0, 0x00, 0x10, 0x16, 0x0A }));
  // Set 38400: the same reply at the old rate, then the switch.
  const SickLmsDevice::Answer baud = answer(hex({ 0x02, 0x00, 0x02, 0x00, 0x20, 0x40, 0x50, 0x08 }));
  EXPECT_EQ(baud.bytes, hex({ 0x06, 0x02, 0x80, 0x03, 0x00, 0xA0, 0x00, 0x10, 0x16, 0x0A }));
  EXPECT_EQ(baud.baud_after, 38400);
  // The status request: ACK, then the 0xB1 status block (test_sick_lms_clients.cpp has its layout).
  const SickLmsDevice::Answer status = answer(hex({ 0x02, 0x00, 0x01, 0x00, 0x31, 0x15, 0x12 }));
  ASSERT_EQ(status.bytes.size(), 1u + 160u);
  EXPECT_EQ(Bytes(status.bytes.begin(), status.bytes.begin() + 6), hex({ 0x06, 0x02, 0x80, 0x9A, 0x00, 0xB1 }));
  // A command the emulator does not know: NAK.
  EXPECT_EQ(answer(encodeTelegram(kHostAddress, 0x66, { 0x01 })).bytes, hex({ 0x15 }));
  // Writing the configuration outside installation mode is refused.
  const Bytes w = encodeSetUnits(defaultConfigBlock(), Units::Millimetres);
  const SickLmsDevice::Answer refused = answer(w);
  FrameParser host;
  const std::vector<Frame> r = host.feed(refused.bytes);
  ASSERT_EQ(r.size(), 2u);
  bool accepted = true;
  ConfigBlock now{};
  ASSERT_TRUE(decodeWriteConfigReply(r[1].telegram, accepted, now));
  EXPECT_FALSE(accepted);
  EXPECT_EQ(unitsOf(now), Units::Centimetres);
}

TEST(SickDevice, ScanTelegramOfRangesInMetres)
{
  SickLmsDevice sensor;
  MemoryLink link(sensor);
  startSickLms(link, fastConfig());  // mm
  std::vector<float> ranges(361, 2.5f);
  ranges[0] = std::numeric_limits<float>::infinity();
  ranges[1] = -std::numeric_limits<float>::infinity();
  ranges[2] = 9.0f;  // beyond the 8.18 m of mm mode
  const Bytes t = sensor.scanTelegram(ranges);
  ASSERT_EQ(t.size(), 732u);
  EXPECT_EQ(Bytes(t.begin(), t.begin() + 7), hex({ 0x02, 0x80, 0xD6, 0x02, 0xB0, 0x69, 0x41 }));
  FrameParser p;
  const std::vector<Frame> f = p.feed(t);
  ASSERT_EQ(f.size(), 1u);
  Scan scan;
  ASSERT_TRUE(decodeScan(f[0].telegram, scan));
  EXPECT_EQ(scan.ranges[0], kNoReturn);
  EXPECT_EQ(scan.ranges[1], 0);  // too close
  EXPECT_EQ(scan.ranges[2], kNoReturn);
  EXPECT_EQ(scan.ranges[3], 2500);
}

TEST(Dsp3000Device, OutputModes)
{
  Dsp3000Device gyro;
  dsp3000::Sample s;
  ASSERT_TRUE(dsp3000::decodeLine(gyro.line(10.0, 0.02, true).substr(0, 19), s));
  EXPECT_DOUBLE_EQ(s.value, 10.0);  // R: rate, deg/s
  EXPECT_TRUE(s.valid);
  gyro.command(dsp3000::Command::IncrementalAngle);
  ASSERT_TRUE(dsp3000::decodeLine(gyro.line(10.0, 0.02, true).substr(0, 19), s));
  EXPECT_DOUBLE_EQ(s.value, 0.2);  // A: degrees in this period
  gyro.command(dsp3000::Command::IntegratedAngle);
  ASSERT_TRUE(dsp3000::decodeLine(gyro.line(10.0, 0.02, true).substr(0, 19), s));
  EXPECT_NEAR(s.value, 0.6, 1e-6);  // P: degrees since power-up (no Z yet)
  gyro.command(dsp3000::Command::Zero);
  EXPECT_EQ(gyro.mode(), dsp3000::Mode::IntegratedAngle);
  ASSERT_TRUE(dsp3000::decodeLine(gyro.line(-5.0, 0.02, false).substr(0, 19), s));
  EXPECT_NEAR(s.value, -0.1, 1e-6);
  EXPECT_FALSE(s.valid);
}

// MRPT's integrated mode on the device: "P\n\0" then "Z\n\0" give the angle since the zero.
TEST(Dsp3000Device, MrptIntegratedModeStartsFromZero)
{
  Dsp3000Device gyro;
  dsp3000::CommandParser commands;
  dsp3000::Sample s;
  for (int i = 0; i < 50; ++i)
    gyro.line(10.0, 0.02, true);  // 10 degrees before the driver starts
  for (dsp3000::Command c : commands.feed(std::string("P\n\0Z\n\0", 6)))
    gyro.command(c);
  EXPECT_EQ(gyro.mode(), dsp3000::Mode::IntegratedAngle);
  ASSERT_TRUE(dsp3000::decodeLine(gyro.line(10.0, 0.02, true).substr(0, 19), s));
  EXPECT_NEAR(s.value, 0.2, 1e-6);
}

TEST(DcxController, SetpointsStatusAndWatchdog)
{
  VehicleConfig v;
  DcxController dcx(v, 0.5);
  DcxMeasurement m;
  EXPECT_EQ(dcx.status(0.0), dcx::kStatusWatchdog) << "no set-point yet";
  dcx::Setpoint sp;
  sp.seq = 41;
  sp.speed = 1.5;
  sp.steering = 0.1;
  auto ref = dcx.apply(sp, 1.0);
  ASSERT_TRUE(ref);
  EXPECT_EQ(ref->speed, 1.5);
  EXPECT_EQ(ref->curvature, 0.1);
  dcx::Feedback f = dcx.feedback(m, 1.2, 12.345);
  EXPECT_EQ(f.seq, 41u);
  EXPECT_EQ(f.time, 12.345);
  EXPECT_EQ(f.status, 0);
  // Steering as an angle: curvature tan(angle) / D; beyond the limits: clamped, LIMITED.
  sp.seq = 42;
  sp.kind = dcx::SteeringKind::Angle;
  sp.steering = 1.0;
  sp.speed = 9.0;
  ref = dcx.apply(sp, 1.3);
  ASSERT_TRUE(ref);
  EXPECT_EQ(ref->speed, v.max_speed);
  EXPECT_NEAR(ref->curvature, v.maxCurvature(), 1e-12);
  EXPECT_EQ(dcx.status(1.3), dcx::kStatusLimited);
  // A bad line: REJECTED until the next valid set-point; the last one stays applied.
  dcx.rejected();
  EXPECT_EQ(dcx.status(1.35), dcx::kStatusLimited | dcx::kStatusRejected);
  sp.speed = std::nan("");
  EXPECT_FALSE(dcx.apply(sp, 1.4));
  EXPECT_EQ(dcx.feedback(m, 1.4, 0.0).seq, 42u);
  sp.seq = 43;
  sp.speed = 1.0;
  sp.kind = dcx::SteeringKind::Curvature;
  sp.steering = 0.0;
  ASSERT_TRUE(dcx.apply(sp, 1.5));
  EXPECT_EQ(dcx.status(1.5), 0);
  EXPECT_EQ(dcx.status(2.01), dcx::kStatusWatchdog) << "0.5 s without a set-point";
}

}  // namespace
