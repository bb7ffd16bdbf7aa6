// Shared by the capture and replay tests (test_line_capture, test_replay_line, test_replay_sick): files
// read and written whole, a capture's error, and the fixtures that write captures record by record.
#ifndef ROMEO_TEST_CORE_CAPTURE_FIXTURE_H
#define ROMEO_TEST_CORE_CAPTURE_FIXTURE_H

#include <unistd.h>

#include <fstream>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>

#include "romeo/core/serial/emulated_port.h"
#include "romeo/core/serial/line_capture.h"
#include "romeo/core/serial/serial_line.h"
#include "romeo/core/serial/serial_session.h"
#include "wait_helpers.h"

namespace romeo
{
namespace capture_test
{

/// The device end of a pseudo-terminal line at `link`, 38400 baud (what the host writes to it is dropped).
inline EmulatedPortConfig deviceAt(const std::string& link)
{
  EmulatedPortConfig pc;
  pc.port = link;
  pc.baud = 38400;
  return pc;
}

inline std::string slurp(const std::string& path)
{
  std::ifstream f(path, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

inline void spit(const std::string& path, const std::string& bytes)
{
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}

inline std::string errorOf(const std::string& path)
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
  CaptureFile() : path_(romeo_test::tmpPath(::testing::UnitTest::GetInstance()->current_test_info()->name()) + ".rlc")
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


inline SerialSessionConfig replayConfig(const std::string& file)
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


}  // namespace capture_test
}  // namespace romeo

#endif  // ROMEO_TEST_CORE_CAPTURE_FIXTURE_H
