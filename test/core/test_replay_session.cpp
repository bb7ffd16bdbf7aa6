// A SerialSession on a replay, without ROS: every session of a capture replayed then finished, the wait
// for subscribers, a bad file refused before anything starts, and a live session's status.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <fstream>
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
class ReplaySession : public Replay
{
};

TEST_F(ReplaySession, ASessionReplaysEverySessionThenFinishes)
{
  write({ { 0, CaptureKind::Opened, opened(38400) },
          { 1 * kMs, CaptureKind::Written, "RRR" },
          { 2 * kMs, CaptureKind::Configured, "" },
          { 3 * kMs, CaptureKind::Read, "one," },
          { 4 * kMs, CaptureKind::Closed, "hang-up" },
          { 5000 * kMs, CaptureKind::Opened, opened(38400) },
          { 5001 * kMs, CaptureKind::Written, "RRR" },
          { 5002 * kMs, CaptureKind::Configured, "" },
          { 5003 * kMs, CaptureKind::Read, "two" } });
  FakeDevice device;
  Events events;
  SerialSession session(replayConfig(path_), device, events.reporter());
  EXPECT_EQ(session.linePath(), path_);
  EXPECT_EQ(session.describe(), "replay '" + path_ + "'");
  EXPECT_EQ(session.status().state, LineState::Starting);
  session.start();
  ASSERT_TRUE(waitUntil([&] { return events.count(SessionEvent::Finished) == 1; }, 5.0)) << events.last();
  EXPECT_EQ(device.get(), "one,two");
  EXPECT_EQ(device.configured, 2) << "reconnected after the recorded hang-up, as live";
  EXPECT_EQ(events.count(SessionEvent::Lost), 1);
  EXPECT_EQ(events.count(SessionEvent::Connected), 2);
  EXPECT_NE(events.last().find("end of the capture (9 records played)"), std::string::npos) << events.last();
  // Finished for good: no retries follow.
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_EQ(events.count(SessionEvent::OpenFailed), 0);
  const SessionStatus st = session.status();
  EXPECT_EQ(st.state, LineState::Finished);
  EXPECT_EQ(st.connections, 2u);
  EXPECT_EQ(st.losses, 1u);
  EXPECT_EQ(st.bytes_read, 7u);
  EXPECT_EQ(st.bytes_written, 6u);
  ASSERT_TRUE(session.replay());
  EXPECT_TRUE(session.replay()->finished);
  EXPECT_EQ(session.replay()->write_mismatches, 0u);
  EXPECT_FALSE(session.modemLines());
}

TEST_F(ReplaySession, WaitingForSubscribersHoldsTheReplayUntilTheGateOpens)
{
  write({ { 0, CaptureKind::Opened, opened(38400) },
          { 1 * kMs, CaptureKind::Written, "RRR" },
          { 2 * kMs, CaptureKind::Configured, "" },
          { 3 * kMs, CaptureKind::Read, "first" } });
  SerialSessionConfig c = replayConfig(path_);
  c.wait_for_subscribers = true;
  FakeDevice device;
  Events events;
  std::atomic<int> asked{ 0 };
  std::atomic<bool> open{ false };
  SerialSession session(c, device, events.reporter());
  session.start([&] {
    ++asked;
    return open.load();
  });
  // Asked over and over, and nothing played meanwhile.
  ASSERT_TRUE(waitUntil([&] { return asked >= 5; }, 5.0));
  EXPECT_EQ(device.get(), "");
  EXPECT_EQ(device.configured, 0);
  EXPECT_EQ(session.status().state, LineState::Starting);
  EXPECT_EQ(session.replay()->records_played, 0u);
  open = true;
  ASSERT_TRUE(waitUntil([&] { return events.count(SessionEvent::Finished) == 1; }, 5.0)) << events.last();
  EXPECT_EQ(device.get(), "first");

  // Without wait_for_subscribers the gate is not asked; stop() ends a wait that never opens.
  {
    FakeDevice d2;
    Events e2;
    std::atomic<int> asked2{ 0 };
    SerialSession s2(replayConfig(path_), d2, e2.reporter());
    s2.start([&] {
      ++asked2;
      return false;
    });
    ASSERT_TRUE(waitUntil([&] { return e2.count(SessionEvent::Finished) == 1; }, 5.0));
    EXPECT_EQ(asked2, 0);
  }
  {
    FakeDevice d3;
    Events e3;
    SerialSession s3(c, d3, e3.reporter());
    s3.start([] { return false; });
    const auto t0 = std::chrono::steady_clock::now();
    s3.stop();
    EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(1));
    EXPECT_EQ(d3.get(), "");
  }
  // Only a replay waits: on a live port the setting is refused by name.
  SerialSessionConfig live;
  live.port = "/dev/ttyUSB0";
  live.wait_for_subscribers = true;
  try
  {
    live.validate();
    FAIL();
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("wait_for_subscribers"), std::string::npos) << e.what();
  }
}

TEST_F(ReplaySession, ABadReplayFileStopsTheSessionBeforeItStarts)
{
  spit(path_, std::string("\x89RLC\r\n\x1a\n\x01\x00\x00\x00", 12) + "12345");
  FakeDevice device;
  Events events;
  try
  {
    SerialSession session(replayConfig(path_), device, events.reporter());
    FAIL();
  }
  catch (const CaptureError& e)
  {
    EXPECT_NE(std::string(e.what()).find("capture '" + path_ + "' at offset 12: truncated: record 1"),
              std::string::npos)
        << e.what();
  }
  SerialSessionConfig c = replayConfig(path_);
  c.capture = "/tmp/x.rlc";
  EXPECT_THROW(c.validate(), std::invalid_argument);
  c.capture.clear();
  c.replay_rate = -1;
  EXPECT_THROW(c.validate(), std::invalid_argument);
}

TEST_F(ReplaySession, LiveStatusCountsAndModemLinesNotAvailableOnAPty)
{
  const std::string link = tmpPath("status_link");
  EmulatedPort emulator(deviceAt(link), [](const char*, std::size_t) {});
  emulator.open();
  SerialSessionConfig c;
  c.port = link;
  c.baud = 38400;
  c.backoff.retry_initial = 0.05;
  c.backoff.retry_max = 0.1;
  c.data_timeout = 0.0;
  c.capture = path_;
  c.validate();
  FakeDevice device;
  Events events;
  {
    SerialSession session(c, device, events.reporter());
    EXPECT_EQ(session.describe(), "port '" + link + "'");
    ASSERT_TRUE(session.capture());
    EXPECT_EQ(session.capture()->path, path_);
    session.start();
    ASSERT_TRUE(waitUntil([&] { return session.connected() && emulator.listening(); }, 3.0));
    emulator.send("abc");
    ASSERT_TRUE(waitUntil([&] { return device.get() == "abc"; }, 2.0));
    SessionStatus st = session.status();
    EXPECT_EQ(st.state, LineState::Connected);
    EXPECT_EQ(st.baud, 38400);
    EXPECT_EQ(st.bytes_read, 3u);
    EXPECT_EQ(st.bytes_written, 3u);
    EXPECT_GE(st.since_data, 0.0);
    EXPECT_LT(st.since_data, 1.0);
    EXPECT_FALSE(session.modemLines()) << "a pseudo-terminal has no modem lines: n/a, not an error";

    emulator.close();
    ASSERT_TRUE(waitUntil([&] { return session.status().state == LineState::Retrying; }, 3.0));
    st = session.status();
    EXPECT_EQ(st.losses, 1u);
    EXPECT_GE(st.failures, 1);
    EXPECT_NE(st.message.find("hang-up"), std::string::npos) << st.message;
    EXPECT_EQ(st.since_data, -1.0);
    emulator.open();
    ASSERT_TRUE(waitUntil([&] { return session.status().state == LineState::Connected; }, 3.0));
    EXPECT_EQ(session.status().connections, 2u);
    EXPECT_EQ(session.status().failures, 0);
  }
  // The capture holds both sessions and the loss, and replays as it was recorded.
  const CaptureSummary s = scanCapture(path_);
  EXPECT_EQ(s.sessions, 2);
  EXPECT_EQ(s.count.at(CaptureKind::Closed), 2u);
  EXPECT_EQ(s.count.at(CaptureKind::Configured), 2u);
  EXPECT_EQ(s.bytes_read, 3u);
  EXPECT_EQ(s.bytes_written, 6u);
  FakeDevice replayed;
  Events replay_events;
  SerialSession replay(replayConfig(path_), replayed, replay_events.reporter());
  replay.start();
  ASSERT_TRUE(waitUntil([&] { return replay_events.count(SessionEvent::Finished) == 1; }, 5.0));
  EXPECT_EQ(replayed.get(), "abc");
  EXPECT_EQ(replayed.configured, 2);
  unlink(link.c_str());
}

}  // namespace
