// Line captures and their replay, without ROS: the file format both ways, every way a file can be bad
// (each error naming the file and the offset, the complete records before a cut kept), a live
// pseudo-terminal line recorded through SerialLine, a ReplayLine's pacing, its start-up
// synchronisation and its end, and whole SICK LMS start-ups (a baud search with a timeout among them) with
// scans recorded on an emulated line and replayed through a SerialSession, as fast as possible and 4x,
// giving the same setups and telegrams.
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
using romeo_test::steadyNow;
using romeo_test::tmpPath;
using romeo_test::waitUntil;

namespace
{

std::string slurp(const std::string& path)
{
  std::ifstream f(path, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

void spit(const std::string& path, const std::string& bytes)
{
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}

std::string errorOf(const std::string& path)
{
  try
  {
    scanCapture(path);
  }
  catch (const CaptureError& e)
  {
    return e.what();
  }
  return "(no error)";
}

constexpr std::int64_t kT0 = 1700000000LL * 1000000000LL;  // ns since the epoch
constexpr std::int64_t kMs = 1000000;

class CaptureFile : public ::testing::Test
{
protected:
  CaptureFile() : path_(tmpPath(::testing::UnitTest::GetInstance()->current_test_info()->name()) + ".rlc")
  {
    unlink(path_.c_str());
  }
  ~CaptureFile() override { unlink(path_.c_str()); }

  /// O at 38400, R "ab", W "RRR", B 9600, S, R with every byte value, C.
  void writeSample()
  {
    CaptureWriter w(path_, "test port=/dev/ttyX");
    w.record(kT0, CaptureKind::Opened, captureBaudPayload(38400).append("/dev/ttyX").data(), 13);
    w.record(kT0 + 1 * kMs, CaptureKind::Read, "ab", 2);
    w.record(kT0 + 2 * kMs, CaptureKind::Written, "RRR", 3);
    w.record(kT0 + 3 * kMs, CaptureKind::Baud, captureBaudPayload(9600).data(), 4);
    w.record(kT0 + 4 * kMs, CaptureKind::Configured, nullptr, 0);
    std::string all;
    for (int i = 0; i < 256; ++i)
      all.push_back(static_cast<char>(i));
    w.record(kT0 + 5 * kMs, CaptureKind::Read, all.data(), all.size());
    w.record(kT0 + 6 * kMs, CaptureKind::Closed, "hang-up", 7);
    EXPECT_EQ(w.records(), 7u);
    EXPECT_TRUE(w.error().empty());
  }

  std::string path_;
};

TEST_F(CaptureFile, RecordsComeBackAsWritten)
{
  writeSample();
  const std::string bytes = slurp(path_);
  // The header, byte for byte as docs/protocols.md gives it.
  ASSERT_GE(bytes.size(), 31u);
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x89RLC\r\n\x1a\n", 8));
  EXPECT_EQ(bytes[8], 1);  // version 1, little-endian
  EXPECT_EQ(bytes[9], 0);
  EXPECT_EQ(bytes[10], 19);  // source text length
  EXPECT_EQ(bytes.substr(12, 19), "test port=/dev/ttyX");
  // The first record: time, kind, length, payload.
  const std::string r = bytes.substr(31, 13);
  std::int64_t t = 0;
  for (int i = 7; i >= 0; --i)
    t = (t << 8) | static_cast<std::uint8_t>(r[i]);
  EXPECT_EQ(t, kT0);
  EXPECT_EQ(r[8], 'O');
  EXPECT_EQ(static_cast<std::uint8_t>(r[9]), 13);

  CaptureReader reader(path_);
  EXPECT_EQ(reader.header().version, 1);
  EXPECT_EQ(reader.header().source, "test port=/dev/ttyX");
  std::vector<CaptureRecord> got;
  while (auto rec = reader.next())
    got.push_back(*rec);
  ASSERT_EQ(got.size(), 7u);
  EXPECT_EQ(got[0].kind, CaptureKind::Opened);
  EXPECT_EQ(captureBaudOf(got[0]), 38400);
  EXPECT_EQ(got[0].data.substr(4), "/dev/ttyX");
  EXPECT_EQ(got[1].data, "ab");
  EXPECT_EQ(got[1].time_ns, kT0 + kMs);
  EXPECT_EQ(got[2].kind, CaptureKind::Written);
  EXPECT_EQ(captureBaudOf(got[3]), 9600);
  EXPECT_EQ(got[4].kind, CaptureKind::Configured);
  EXPECT_TRUE(got[4].data.empty());
  ASSERT_EQ(got[5].data.size(), 256u);
  EXPECT_EQ(static_cast<std::uint8_t>(got[5].data[0]), 0);
  EXPECT_EQ(static_cast<std::uint8_t>(got[5].data[255]), 255);
  EXPECT_EQ(got[6].data, "hang-up");
  EXPECT_EQ(got[1].offset, 31u + 13u + 13u);

  const CaptureSummary s = scanCapture(path_);
  EXPECT_EQ(s.records, 7u);
  EXPECT_EQ(s.sessions, 1);
  EXPECT_EQ(s.bytes_read, 258u);
  EXPECT_EQ(s.bytes_written, 3u);
  EXPECT_EQ(s.last_ns - s.first_ns, 6 * kMs);
  EXPECT_EQ(s.size, bytes.size());
}

TEST_F(CaptureFile, AnExistingFileIsNeverReplaced)
{
  spit(path_, "precious");
  try
  {
    CaptureWriter w(path_, "");
    FAIL() << "replaced an existing file";
  }
  catch (const CaptureError& e)
  {
    EXPECT_NE(std::string(e.what()).find("capture '" + path_ + "': cannot create (File exists)"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(slurp(path_), "precious");
  // A time in the name makes a new file per start.
  EXPECT_EQ(expandCapturePath("/data/gps-%Y.rlc", 0).substr(0, 15), "/data/gps-1970.");
  EXPECT_EQ(expandCapturePath("/data/plain.rlc", 0), "/data/plain.rlc");
}

TEST_F(CaptureFile, MissingEmptyAndForeignFilesAreRefusedByName)
{
  EXPECT_EQ(errorOf("/nonexistent/x.rlc"), "capture '/nonexistent/x.rlc': cannot open (No such file or directory)");
  spit(path_, "");
  EXPECT_EQ(errorOf(path_), "capture '" + path_ + "' at offset 0: not a romeo line capture (empty file)");
  spit(path_, "$GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,*47\r\n");
  EXPECT_EQ(errorOf(path_), "capture '" + path_ +
                                "' at offset 0: not a romeo line capture (no \\x89RLC\\r\\n\\x1a\\n magic)");
  EXPECT_NE(errorOf("/tmp").find("not a regular file"), std::string::npos);
}

TEST_F(CaptureFile, AnotherVersionIsRefused)
{
  writeSample();
  std::string b = slurp(path_);
  b[8] = 2;
  spit(path_, b);
  EXPECT_EQ(errorOf(path_),
            "capture '" + path_ + "' at offset 8: version 2 is not supported (this build reads version 1)");
  spit(path_, b.substr(0, 10));
  EXPECT_NE(errorOf(path_).find("at offset 10: truncated in the header"), std::string::npos) << errorOf(path_);
}

TEST_F(CaptureFile, ACutFileNamesTheOffsetAndKeepsWhatIsComplete)
{
  writeSample();
  const std::string b = slurp(path_);
  // Cut inside the sixth record's 256-byte payload; it starts after the header (31) and five records.
  const std::size_t sixth = 31 + (13 + 13) + (13 + 2) + (13 + 3) + (13 + 4) + 13;
  spit(path_, b.substr(0, sixth + 13 + 100));
  EXPECT_EQ(errorOf(path_), "capture '" + path_ + "' at offset " + std::to_string(sixth) +
                                ": truncated: record 6 needs 13 + 256 bytes, 113 are left (the 5 records before it "
                                "are complete; `truncate -s " + std::to_string(sixth) + " '" + path_ +
                                "'` keeps them)");
  // Nothing before the cut is lost: a reader gets the five records, then the error.
  CaptureReader reader(path_);
  int n = 0;
  EXPECT_THROW(
      {
        while (reader.next())
          ++n;
      },
      CaptureError);
  EXPECT_EQ(n, 5);
  // Cut inside a record's header.
  spit(path_, b.substr(0, sixth + 5));
  EXPECT_NE(errorOf(path_).find("offset " + std::to_string(sixth) + ": truncated: record 6 needs 13 header bytes, "
                                                                    "5 are left"),
            std::string::npos)
      << errorOf(path_);
  // As the message says, truncating there gives a valid capture.
  ASSERT_EQ(truncate(path_.c_str(), static_cast<off_t>(sixth)), 0);
  EXPECT_EQ(scanCapture(path_).records, 5u);
}

TEST_F(CaptureFile, CorruptRecordsAreRefused)
{
  writeSample();
  const std::string good = slurp(path_);
  const std::size_t second = 31 + 13 + 13;
  std::string b = good;
  b[second + 8] = 'X';
  spit(path_, b);
  EXPECT_EQ(errorOf(path_), "capture '" + path_ + "' at offset " + std::to_string(second) +
                                ": record 2 has unknown kind 0x58 (corrupt, or not a capture)");
  b = good;
  b[second + 12] = '\x7f';  // length 0x7f000002
  spit(path_, b);
  EXPECT_NE(errorOf(path_).find("record 2 claims 2130706434 payload bytes (more than 16 MiB: corrupt)"),
            std::string::npos);
  // A 'B' record without its baud.
  unlink(path_.c_str());
  {
    CaptureWriter w(path_, "");
    w.record(kT0, CaptureKind::Baud, "\x80\x25", 2);
  }
  EXPECT_NE(errorOf(path_).find("record 1 ('B') has 2 payload bytes; it needs 4 (the baud)"), std::string::npos);
}

// --- a live line recorded through SerialLine ---

TEST_F(CaptureFile, ALivePortRecordsEverythingInOrder)
{
  const std::string link = tmpPath("capture_link");
  EmulatedPortConfig pc;
  pc.port = link;
  pc.baud = 38400;
  std::string heard;
  std::mutex mutex;
  EmulatedPort device(pc, [&](const char* d, std::size_t n) {
    std::lock_guard<std::mutex> lock(mutex);
    heard.append(d, n);
  });
  device.open();
  {
    CaptureWriter capture(path_, "live");
    SerialPort host;
    host.setCapture(&capture);
    host.open(link, 38400);
    EXPECT_EQ(describeModemLines(host.modemLines()), "n/a") << "a pseudo-terminal has no modem lines";
    host.write("RRR", 1.0);
    ASSERT_TRUE(waitUntil([&] { return device.listening(); }, 1.0));
    device.send("hello");
    std::string got;
    char buf[64];
    const double end = steadyNow() + 2.0;
    while (got.size() < 5 && steadyNow() < end)
      got.append(buf, host.read(buf, sizeof(buf), 0.02));
    EXPECT_EQ(got, "hello");
    // Two reads that time out: only the first after data is recorded (where a parser's idle() matters).
    EXPECT_EQ(host.read(buf, sizeof(buf), 0.02), 0u);
    EXPECT_EQ(host.read(buf, sizeof(buf), 0.02), 0u);
    host.setBaud(9600);
    host.configured();
    host.close("test over");
    host.setCapture(nullptr);
    EXPECT_EQ(host.bytesRead(), 5u);
    EXPECT_EQ(host.bytesWritten(), 3u);
  }
  CaptureReader reader(path_);
  std::string kinds, read;
  while (auto r = reader.next())
  {
    kinds.push_back(static_cast<char>(r->kind));
    if (r->kind == CaptureKind::Read)
      read += r->data;
    if (r->kind == CaptureKind::Opened)
    {
      EXPECT_EQ(captureBaudOf(*r), 38400);
      EXPECT_EQ(r->data.substr(4), link);
    }
    if (r->kind == CaptureKind::Closed)
    {
      EXPECT_EQ(r->data, "test over");
    }
  }
  EXPECT_EQ(read, "hello");
  // O W R... I B S C, the reads possibly in several chunks (a timeout between them is an I too).
  ASSERT_GE(kinds.size(), 7u);
  EXPECT_EQ(kinds.substr(0, 3), "OWR");
  EXPECT_EQ(kinds.substr(kinds.size() - 4), "IBSC");
  EXPECT_EQ(kinds.find_first_not_of("RI", 2), kinds.size() - 3);
}

// --- replay ---

class Replay : public CaptureFile
{
protected:
  void write(const std::vector<std::tuple<std::int64_t, CaptureKind, std::string>>& records)
  {
    CaptureWriter w(path_, "test");
    for (const auto& r : records)
      w.record(kT0 + std::get<0>(r), std::get<1>(r), std::get<2>(r).data(), std::get<2>(r).size());
  }
  static std::string opened(int baud) { return captureBaudPayload(baud) + "/dev/ttyX"; }
  /// Reads once with a generous buffer.
  static std::string readOnce(SerialLine& line, double timeout = 0.05)
  {
    char buf[4096];
    const std::size_t n = line.read(buf, sizeof(buf), timeout);
    return std::string(buf, n);
  }
};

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

// --- sessions ---

SerialSessionConfig replayConfig(const std::string& file)
{
  SerialSessionConfig c;
  c.port = "/dev/ttyUSB0";  // not opened
  c.replay = file;
  c.replay_rate = 0.0;
  c.backoff.retry_initial = 0.05;
  c.backoff.retry_max = 0.1;
  c.validate();
  return c;
}

TEST_F(Replay, ASessionReplaysEverySessionThenFinishes)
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

TEST_F(Replay, WaitingForSubscribersHoldsTheReplayUntilTheGateOpens)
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

TEST_F(Replay, ABadReplayFileStopsTheSessionBeforeItStarts)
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

TEST_F(Replay, LiveStatusCountsAndModemLinesNotAvailableOnAPty)
{
  const std::string link = tmpPath("status_link");
  EmulatedPortConfig pc;
  pc.port = link;
  pc.baud = 38400;
  std::string heard;
  std::mutex mutex;
  EmulatedPort emulator(pc, [&](const char* d, std::size_t n) {
    std::lock_guard<std::mutex> lock(mutex);
    heard.append(d, n);
  });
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

TEST_F(Replay, ASickStartUpAndItsScansReplayAsRecorded)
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
