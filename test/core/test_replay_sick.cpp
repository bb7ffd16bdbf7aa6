// Whole SICK LMS start-ups (a baud search with a timeout among them) with scans recorded on an emulated
// line and replayed through a SerialSession, as fast as possible and 4x, giving the same setups and
// telegrams. Without ROS.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <fstream>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "capture_fixture.h"
#include "session_doubles.h"

#include "romeo/core/serial/emulated_port.h"
#include "romeo/core/serial/line_capture.h"
#include "romeo/core/serial/replay_line.h"
#include "romeo/core/serial/serial_port.h"
#include "romeo/core/serial/serial_session.h"
#include "romeo/core/devices/sick_lms/sick_lms_device.h"
#include "romeo/core/devices/sick_lms/sick_lms_startup.h"
#include "wait_helpers.h"

using namespace romeo;
using namespace romeo::capture_test;
using romeo_test::steadyNow;
using romeo_test::tmpPath;
using romeo_test::waitUntil;

namespace
{

// A suite of its own: gtest wants one fixture class per suite, and this file is another unit than Replay's.
class ReplaySick : public Replay
{
};

// --- a whole SICK start-up and its scans, recorded and replayed ---

/// The LMS on an emulated line, as the emulator nodelet runs it (answers, then scans on request).
class SickOnALine
{
public:
  explicit SickOnALine(const std::string& link)
  {
    sick_lms::ParserConfig from_host;
    from_host.address = sick_lms::kHostAddress;
    parser_ = sick_lms::FrameParser(from_host);
    EmulatedPortConfig c;
    c.port = link;
    c.baud = 9600;
    port_ = std::make_unique<EmulatedPort>(c, [this](const char* d, std::size_t n) {
      std::lock_guard<std::mutex> lock(mutex_);
      for (const sick_lms::Frame& f : parser_.feed(reinterpret_cast<const std::uint8_t*>(d), n))
      {
        if (f.kind != sick_lms::Frame::Kind::Telegram)
          continue;
        // The device's clock only times a reset, which these start-ups do not ask for.
        const double now_s = std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
        const SickLmsDevice::Answer a = device_.handle(f.telegram, now_s);
        port_->send(std::string(a.bytes.begin(), a.bytes.end()), a.baud_after);
      }
    });
    port_->open();
  }
  /// Sends one scan of `count` values at metres m if the sensor is streaming; true if sent.
  bool scan(float m)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!device_.streaming() || port_->busy())
      return false;
    const sick_lms::Bytes t = device_.scanTelegram(std::vector<float>(device_.valueCount(), m));
    port_->send(std::string(t.begin(), t.end()));
    return true;
  }
  void unplug() { port_->close(); }
  void plug() { port_->open(); }

private:
  std::mutex mutex_;
  SickLmsDevice device_;
  sick_lms::FrameParser parser_;
  std::unique_ptr<EmulatedPort> port_;
};

/// The driver's side: the start-up in configure(), the telegrams after.
struct SickHost : SerialDevice
{
  SickHost()
  {
    sick_lms::ParserConfig c;
    c.address = sick_lms::kSensorAddress;
    parser = sick_lms::FrameParser(c);
    startup.reply_timeout = 0.1;
    startup.validate();
  }
  void configure(SerialLine& line, const StopFlag& stop) override
  {
    parser.reset();
    SerialSickLink link(line, parser);
    const SickLmsSetup s = startSickLms(link, startup, &stop);
    std::lock_guard<std::mutex> lock(mutex);
    setups.push_back(s);
  }
  void receive(const char* d, std::size_t n) override
  {
    for (const sick_lms::Frame& f : parser.feed(reinterpret_cast<const std::uint8_t*>(d), n))
      if (f.kind == sick_lms::Frame::Kind::Telegram && f.telegram.command == 0xB0)
      {
        std::lock_guard<std::mutex> lock(mutex);
        scans.push_back(f.telegram.data);
      }
  }
  void idle() override { parser.idle(); }
  std::size_t scanCount()
  {
    std::lock_guard<std::mutex> lock(mutex);
    return scans.size();
  }

  SickLmsStartupConfig startup;
  sick_lms::FrameParser parser;
  std::mutex mutex;
  std::vector<SickLmsSetup> setups;
  std::vector<sick_lms::Bytes> scans;
};

TEST_F(ReplaySick, ASickStartUpAndItsScansReplayAsRecorded)
{
  const std::string link = tmpPath("sick_link");
  SickOnALine sensor(link);
  SerialSessionConfig live_config;
  live_config.port = link;
  live_config.baud = 38400;
  live_config.data_timeout = 0.0;
  live_config.capture = path_;
  live_config.validate();
  SickHost live;
  Events live_events;
  {
    SerialSession session(live_config, live, live_events.reporter());
    session.start();
    // Scans of different ranges, so that an order or a repeat would show.
    float m = 1.0f;
    auto scansUntil = [&](std::size_t n) {
      return waitUntil(
          [&] {
            if (sensor.scan(m))
              m += 0.01f;
            return live.scanCount() >= n;
          },
          20.0);
    };
    ASSERT_TRUE(waitUntil([&] { return session.connected(); }, 10.0)) << live_events.last();
    ASSERT_TRUE(scansUntil(8));
    // Unplugged and back: the sensor stays at 38400, so the second start-up's request at 9600 goes
    // unanswered (a timeout) before 38400 answers. Replayed without waiting for the driver's requests,
    // the 38400 answer would arrive during the 9600 attempt.
    sensor.unplug();
    ASSERT_TRUE(waitUntil([&] { return live_events.count(SessionEvent::Lost) == 1; }, 3.0));
    sensor.plug();
    ASSERT_TRUE(waitUntil([&] { return session.connections() == 2; }, 10.0)) << live_events.last();
    ASSERT_TRUE(scansUntil(20));
    sensor.unplug();
    ASSERT_TRUE(waitUntil([&] { return live_events.count(SessionEvent::Lost) == 2; }, 3.0));
  }
  ASSERT_EQ(live.setups.size(), 2u);
  EXPECT_EQ(live.setups[0].found_baud, 9600);
  EXPECT_EQ(live.setups[1].found_baud, 38400);
  EXPECT_EQ(live.setups[1].baud, 38400);

  for (const double rate : { 0.0, 4.0 })
  {
    SickHost replayed;
    Events events;
    SerialSessionConfig c = replayConfig(path_);
    c.replay_rate = rate;
    SerialSession session(c, replayed, events.reporter());
    session.start();
    ASSERT_TRUE(waitUntil([&] { return events.count(SessionEvent::Finished) == 1; }, 20.0)) << events.last();
    EXPECT_EQ(events.count(SessionEvent::ConfigureFailed), 0) << "the replayed start-up failed, rate " << rate;
    ASSERT_EQ(replayed.setups.size(), 2u) << "rate " << rate;
    for (int i = 0; i < 2; ++i)
    {
      EXPECT_EQ(replayed.setups[i].found_baud, live.setups[i].found_baud) << "rate " << rate;
      EXPECT_EQ(replayed.setups[i].baud, 38400);
      EXPECT_EQ(replayed.setups[i].units, live.setups[i].units);
    }
    EXPECT_EQ(replayed.scans, live.scans) << "rate " << rate;
    EXPECT_EQ(session.replay()->write_mismatches, 0u) << "the replayed start-up sent what was recorded";
    EXPECT_EQ(session.replay()->baud_mismatches, 0u);
  }
  unlink(link.c_str());
}

}  // namespace
