// Line captures without ROS: the file format both ways, every way a file can be bad (each error naming
// the file and the offset, the complete records before a cut kept), and a live pseudo-terminal line
// recorded through SerialLine. Their replay: test_replay_line.cpp, test_replay_sick.cpp.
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
  EmulatedPort device(deviceAt(link), [](const char*, std::size_t) {});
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

}  // namespace
