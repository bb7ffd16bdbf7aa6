// A capture replayed, without ROS: a ReplayLine's chunks, pacing, start-up synchronisation and end.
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

TEST_F(Replay, ChunksComeBackAsReadThenTheLossThenTheEnd)
{
  write({ { 0, CaptureKind::Opened, opened(38400) },
          { 1 * kMs, CaptureKind::Read, "$GPGGA,1" },
          { 2 * kMs, CaptureKind::Read, "23*00\r\n" },
          { 3 * kMs, CaptureKind::Closed, "hang-up" },
          { 900 * kMs, CaptureKind::Opened, opened(38400) },
          { 901 * kMs, CaptureKind::Read, "again" } });
  ReplayLine line(path_, 0.0);
  EXPECT_EQ(line.describe(), "replay '" + path_ + "'");
  EXPECT_EQ(line.stats().records_total, 6u);
  line.open("/ignored", 9600);
  EXPECT_EQ(line.baud(), 38400) << "the recorded line speed";
  EXPECT_EQ(describeModemLines(line.modemLines()), "n/a");
  EXPECT_EQ(readOnce(line), "$GPGGA,1");
  EXPECT_EQ(readOnce(line), "23*00\r\n");
  try
  {
    readOnce(line);
    FAIL() << "the recorded hang-up was not replayed";
  }
  catch (const LineEnded&)
  {
    FAIL() << "ended at a hang-up";
  }
  catch (const SerialError& e)
  {
    EXPECT_NE(std::string(e.what()).find("the line was lost here when recorded (hang-up"), std::string::npos)
        << e.what();
  }
  line.close();
  // Reopening plays the next session, at once (the gap between sessions is the driver's back-off).
  const double t0 = steadyNow();
  line.open("/ignored", 9600);
  EXPECT_EQ(readOnce(line), "again");
  EXPECT_LT(steadyNow() - t0, 0.2);
  EXPECT_THROW(readOnce(line), LineEnded);
  EXPECT_TRUE(line.stats().finished);
  EXPECT_EQ(line.stats().bytes_delivered, 20u);
  line.close();
  EXPECT_THROW(line.open("/ignored", 9600), LineEnded);
}

TEST_F(Replay, ASmallBufferGetsARecordInPieces)
{
  write({ { 0, CaptureKind::Opened, opened(9600) }, { kMs, CaptureKind::Read, "0123456789" } });
  ReplayLine line(path_, 0.0);
  line.open("", 0);
  char buf[4];
  EXPECT_EQ(line.read(buf, 4, 0.05), 4u);
  EXPECT_EQ(std::string(buf, 4), "0123");
  EXPECT_EQ(line.read(buf, 4, 0.05), 4u);
  EXPECT_EQ(line.read(buf, 4, 0.05), 2u);
  EXPECT_EQ(std::string(buf, 2), "89");
}

TEST_F(Replay, PacedAtTheCapturedTimingTimesTheRate)
{
  // Streaming: "a", then the live read timed out once (I), then "b".
  write({ { 0, CaptureKind::Opened, opened(9600) },
          { 0, CaptureKind::Configured, "" },
          { 0, CaptureKind::Read, "a" },
          { 60 * kMs, CaptureKind::Idle, "" },
          { 300 * kMs, CaptureKind::Read, "b" } });
  for (const double rate : { 1.0, 3.0, 0.0 })
  {
    ReplayLine line(path_, rate);
    line.open("", 0);
    line.configured();
    EXPECT_EQ(readOnce(line), "a");
    const double t0 = steadyNow();
    std::string got;
    int timeouts = 0;
    while (got.empty() && steadyNow() - t0 < 2.0)
    {
      got = readOnce(line, 0.02);
      timeouts += got.empty();
    }
    const double spacing = steadyNow() - t0;
    EXPECT_EQ(got, "b");
    if (rate > 0.0)
    {
      EXPECT_GT(spacing, 0.3 / rate - 0.02) << "rate " << rate;
      EXPECT_LT(spacing, 0.3 / rate + 0.25) << "rate " << rate;
    }
    else
    {
      EXPECT_LT(spacing, 0.05);
    }
    // Exactly where the live read timed out, whatever this read's own timeout and the pace: a parser's
    // idle() runs as often, and at the same place, as it did live.
    EXPECT_EQ(timeouts, 1) << "rate " << rate;
  }
}

TEST_F(Replay, InTheStartUpAReadGivesUpAtItsTimeout)
{
  // The driver's exchange runs on its own timeouts: a reply due later than the read's timeout is not
  // waited for beyond it.
  write({ { 0, CaptureKind::Opened, opened(9600) }, { 200 * kMs, CaptureKind::Read, "late" } });
  ReplayLine line(path_, 1.0);
  line.open("", 0);
  const double t0 = steadyNow();
  EXPECT_EQ(readOnce(line, 0.02), "");
  EXPECT_LT(steadyNow() - t0, 0.1);
  std::string got;
  EXPECT_TRUE(waitUntil([&] { return (got = readOnce(line, 0.02)) == "late"; }, 2.0));
  // A stop ends a long wait at once.
  unlink(path_.c_str());
  write({ { 0, CaptureKind::Opened, opened(9600) }, { 0, CaptureKind::Configured, "" },
          { 10000 * kMs, CaptureKind::Read, "much later" } });
  ReplayLine slow(path_, 1.0);
  slow.open("", 0);
  slow.configured();
  std::thread stopper([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    slow.interrupt();
  });
  const double t1 = steadyNow();
  EXPECT_EQ(readOnce(slow, 0.02), "");
  EXPECT_LT(steadyNow() - t1, 1.0);
  stopper.join();
}

TEST_F(Replay, TheStartUpWaitsForTheDriversRequestsThenStreams)
{
  write({ { 0, CaptureKind::Opened, opened(9600) },
          { 1 * kMs, CaptureKind::Written, "REQ1" },
          { 2 * kMs, CaptureKind::Read, "REP1" },
          { 3 * kMs, CaptureKind::Baud, captureBaudPayload(38400) },
          { 4 * kMs, CaptureKind::Written, "REQ2" },
          { 5 * kMs, CaptureKind::Read, "REP2" },
          { 6 * kMs, CaptureKind::Configured, "" },
          { 7 * kMs, CaptureKind::Read, "DATA" },
          { 8 * kMs, CaptureKind::Written, "SETPOINT" },
          { 9 * kMs, CaptureKind::Read, "DATA2" } });
  ReplayLine line(path_, 0.0);
  line.open("", 0);
  // Nothing comes before the driver has asked, however long it reads.
  EXPECT_EQ(readOnce(line), "");
  EXPECT_EQ(readOnce(line), "");
  line.write("REQ1", 1.0);
  EXPECT_EQ(readOnce(line), "REP1");
  EXPECT_EQ(readOnce(line), "") << "held until the driver changes the line speed";
  line.setBaud(38400);
  EXPECT_EQ(line.baud(), 38400);
  EXPECT_EQ(readOnce(line), "") << "held until the second request";
  line.write("REQ-other", 1.0);  // a driver configured otherwise than when recorded
  EXPECT_EQ(readOnce(line), "REP2");
  line.configured();
  // Streaming: the recorded set-point does not hold the data back.
  EXPECT_EQ(readOnce(line), "DATA");
  EXPECT_EQ(readOnce(line), "DATA2");
  line.write("SETPOINT-NOW", 1.0);
  const ReplayStats s = line.stats();
  EXPECT_EQ(s.writes_discarded, 3u);
  EXPECT_EQ(s.write_mismatches, 1u);
  EXPECT_EQ(s.baud_mismatches, 0u);
}

TEST_F(Replay, AFileThatIsNotACaptureIsRefusedBeforeAnythingPlays)
{
  spit(path_, "not a capture at all");
  try
  {
    ReplayLine line(path_, 1.0);
    FAIL();
  }
  catch (const CaptureError& e)
  {
    EXPECT_NE(std::string(e.what()).find("capture '" + path_ + "' at offset 0: not a romeo line capture"),
              std::string::npos);
  }
  // Valid, but nothing was ever opened: nothing to replay, said so.
  unlink(path_.c_str());
  write({});
  try
  {
    ReplayLine line(path_, 1.0);
    FAIL();
  }
  catch (const CaptureError& e)
  {
    EXPECT_NE(std::string(e.what()).find("holds no opened line"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ReplayLine(path_, -1.0), std::invalid_argument);
}

}  // namespace
