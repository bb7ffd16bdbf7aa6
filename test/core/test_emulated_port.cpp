// The serial line both ways without hardware: a driver-side SerialPort and SerialSession against an
// emulator-side EmulatedPort on a pseudo-terminal. Unplugging, plugging in again, a missing port, a
// wrong baud rate and a silent line, each as the driver sees it.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <mutex>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "session_doubles.h"

#include "romeo/core/serial/emulated_port.h"
#include "romeo/core/serial/serial_port.h"
#include "romeo/core/serial/serial_session.h"
#include "wait_helpers.h"

using namespace romeo;
using romeo_test::tmpPath;
using romeo_test::waitUntil;

namespace
{

/// What the emulator received from the host.
struct Received
{
  std::mutex mutex;
  std::string bytes;
  EmulatedPort::Receiver receiver()
  {
    return [this](const char* d, std::size_t n) {
      std::lock_guard<std::mutex> lock(mutex);
      bytes.append(d, n);
    };
  }
  std::string get()
  {
    std::lock_guard<std::mutex> lock(mutex);
    return bytes;
  }
};

/// Reads from the host side until `expected` bytes came or timeout_s passed.
std::string readSome(SerialPort& port, std::size_t expected, double timeout_s)
{
  std::string got;
  char buf[256];
  const double end = romeo_test::steadyNow() + timeout_s;
  while (got.size() < expected && romeo_test::steadyNow() < end)
    got.append(buf, port.read(buf, sizeof(buf), 0.02));
  return got;
}

std::string errorOf(const std::string& path, int baud)
{
  try
  {
    SerialPort p;
    p.open(path, baud);
  }
  catch (const SerialError& e)
  {
    return e.what();
  }
  return "(opened)";
}

TEST(SerialPort, MissingPortIsAClearError)
{
  EXPECT_EQ(errorOf("/nonexistent/ttyUSB9", 9600),
            "port '/nonexistent/ttyUSB9': cannot open (No such file or directory)");
}

TEST(SerialPort, RegularFileIsNotAPort)
{
  const std::string path = tmpPath("regular_file");
  const int fd = ::open(path.c_str(), O_CREAT | O_WRONLY, 0644);
  ::close(fd);
  EXPECT_NE(errorOf(path, 9600).find("not a serial port"), std::string::npos);
  unlink(path.c_str());
}

TEST(SerialPort, UnsupportedBaud)
{
  EXPECT_NE(errorOf("/dev/null", 12345).find("unsupported baud rate 12345"), std::string::npos);
  EXPECT_TRUE(supportedBaud(38400));
  EXPECT_FALSE(supportedBaud(38401));
}

class EmulatedPortTest : public ::testing::Test
{
protected:
  EmulatedPortTest() : link_(tmpPath("link")) {}
  ~EmulatedPortTest() override { unlink(link_.c_str()); }

  EmulatedPortConfig config(int baud) const
  {
    EmulatedPortConfig c;
    c.port = link_;
    c.baud = baud;
    c.validate();
    return c;
  }
  std::string link_;
  Received received_;
};

TEST_F(EmulatedPortTest, BytesBothWaysThroughTheSymlink)
{
  EmulatedPort device(config(38400), received_.receiver());
  device.open();
  char target[64] = {};
  ASSERT_GT(readlink(link_.c_str(), target, sizeof(target) - 1), 0);
  EXPECT_EQ(device.slavePath(), target);
  EXPECT_FALSE(device.listening());

  SerialPort host;
  host.open(link_, 38400);
  EXPECT_TRUE(waitUntil([&] { return device.listening(); }, 1.0));
  device.send("$GPGGA,hello*00\r\n");
  EXPECT_EQ(readSome(host, 17, 2.0), "$GPGGA,hello*00\r\n");
  host.write("RRR", 1.0);
  EXPECT_TRUE(waitUntil([&] { return received_.get() == "RRR"; }, 2.0));
  EXPECT_EQ(device.stats().bytes_sent, 17u);
  EXPECT_EQ(device.stats().bytes_received, 3u);
}

TEST_F(EmulatedPortTest, NobodyListeningLosesTheBytes)
{
  EmulatedPort device(config(115200), received_.receiver());
  device.open();
  device.send(std::string(100, 'x'));
  ASSERT_TRUE(waitUntil([&] { return device.stats().bytes_unheard == 100; }, 2.0));
  // A host that opens the port later does not get stale data.
  SerialPort host;
  host.open(link_, 115200);
  device.send("fresh");
  EXPECT_EQ(readSome(host, 5, 2.0), "fresh");
}

TEST_F(EmulatedPortTest, WrongBaudGarblesBothWays)
{
  EmulatedPort device(config(38400), received_.receiver());
  device.open();
  SerialPort host;
  host.open(link_, 9600);
  device.send("scan data");
  ASSERT_TRUE(waitUntil([&] { return device.stats().bytes_garbled == 9; }, 2.0));
  host.write("ZZZ", 1.0);
  EXPECT_TRUE(waitUntil([&] { return device.stats().bytes_garbled == 12; }, 2.0));
  EXPECT_EQ(received_.get(), "");
  // The host switches to the device's speed: the line works.
  host.setBaud(38400);
  device.send("ok");
  EXPECT_EQ(readSome(host, 2, 2.0), "ok");
}

TEST_F(EmulatedPortTest, UnplugAndPlugInAgain)
{
  EmulatedPort device(config(38400), received_.receiver());
  device.open();
  const std::string first = device.slavePath();
  SerialPort host;
  host.open(link_, 38400);
  device.close();
  EXPECT_FALSE(device.isOpen());
  struct stat st{};
  EXPECT_NE(lstat(link_.c_str(), &st), 0) << "the symlink must go with the line";
  char buf[16];
  EXPECT_THROW(
      {
        for (int i = 0; i < 100; ++i)
          host.read(buf, sizeof(buf), 0.02);
      },
      SerialError);
  host.close();
  EXPECT_NE(errorOf(link_, 38400).find("cannot open"), std::string::npos);

  device.open();
  EXPECT_FALSE(device.slavePath().empty());
  host.open(link_, 38400);
  device.send("back");
  EXPECT_EQ(readSome(host, 4, 2.0), "back");
  (void)first;
}

TEST_F(EmulatedPortTest, DestroyedWhileWritingAndReading)
{
  // The writer's sink and the reader call back into the port: destroying it mid-message must stop
  // them first (a nodelet unloaded while its emulator talks). Many rounds, to meet the race.
  for (int round = 0; round < 40; ++round)
  {
    SerialPort host;
    {
      EmulatedPort device(config(115200), received_.receiver());
      device.open();
      host.open(link_, 115200);
      ASSERT_TRUE(waitUntil([&] { return device.listening(); }, 1.0));
      device.send(std::string(2000, 'x'));
      host.write("RRR", 1.0);
      ASSERT_TRUE(waitUntil([&] { return device.stats().bytes_sent > 0; }, 1.0));
    }
    host.close();
  }
}

TEST_F(EmulatedPortTest, NeverReplacesARealFile)
{
  const int fd = ::open(link_.c_str(), O_CREAT | O_WRONLY, 0644);
  ::close(fd);
  EmulatedPort device(config(9600), received_.receiver());
  EXPECT_THROW(device.open(), SerialError);
}

SerialSessionConfig sessionConfig(const std::string& port, int baud)
{
  SerialSessionConfig c;
  c.port = port;
  c.baud = baud;
  c.backoff.retry_initial = 0.1;
  c.backoff.retry_max = 0.4;
  c.data_timeout = 0.0;
  c.validate();
  return c;
}

TEST_F(EmulatedPortTest, SessionReconnectsAfterAnUnplug)
{
  EmulatedPort device(config(38400), received_.receiver());
  device.open();
  FakeDevice driver;
  Events events;
  SerialSession session(sessionConfig(link_, 38400), driver, events.reporter());
  session.start();
  ASSERT_TRUE(waitUntil([&] { return session.connected(); }, 3.0));
  EXPECT_TRUE(waitUntil([&] { return received_.get() == "RRR"; }, 2.0)) << "configure() talks to the device";
  ASSERT_TRUE(waitUntil([&] { return device.listening(); }, 2.0));
  device.send("one");
  EXPECT_TRUE(waitUntil([&] { return driver.get() == "one"; }, 2.0));
  EXPECT_TRUE(session.write("AAA"));
  EXPECT_TRUE(waitUntil([&] { return received_.get() == "RRRAAA"; }, 2.0));

  device.close();
  ASSERT_TRUE(waitUntil([&] { return events.count(SessionEvent::Lost) == 1; }, 3.0));
  EXPECT_NE(events.first(SessionEvent::Lost).find("hang-up"), std::string::npos) << events.first(SessionEvent::Lost);
  EXPECT_NE(events.first(SessionEvent::Lost).find("retrying in 0.1 s"), std::string::npos);
  ASSERT_TRUE(waitUntil([&] { return events.count(SessionEvent::OpenFailed) >= 2; }, 3.0));
  EXPECT_FALSE(session.connected());
  EXPECT_FALSE(session.write("lost"));

  device.open();
  ASSERT_TRUE(waitUntil([&] { return session.connections() == 2 && device.listening(); }, 3.0));
  EXPECT_EQ(driver.configured, 2) << "a reconnected device is configured again";
  device.send("two");
  EXPECT_TRUE(waitUntil([&] { return driver.get() == "onetwo"; }, 2.0));
  const double t0 = romeo_test::steadyNow();
  session.stop();
  EXPECT_LT(romeo_test::steadyNow() - t0, 0.5);
}

TEST(SerialSession, MissingPortRetriesWithBackoff)
{
  FakeDevice driver;
  Events events;
  SerialSession session(sessionConfig("/nonexistent/ttyROMEO", 9600), driver, events.reporter());
  session.start();
  ASSERT_TRUE(waitUntil([&] { return events.count(SessionEvent::OpenFailed) >= 3; }, 3.0));
  EXPECT_EQ(events.first(SessionEvent::OpenFailed),
            "port '/nonexistent/ttyROMEO': cannot open (No such file or directory); retrying in 0.1 s");
  EXPECT_EQ(driver.configured, 0);
  EXPECT_FALSE(session.connected());
}

TEST(SerialSession, AMissingPortIsOnlyWaitingDuringTheGrace)
{
  FakeDevice driver;
  Events events;
  SerialSessionConfig c = sessionConfig("/nonexistent/ttyROMEO", 9600);
  c.open_grace = 0.5;
  SerialSession session(c, driver, events.reporter());
  session.start();
  ASSERT_TRUE(waitUntil([&] { return events.count(SessionEvent::OpenFailed) >= 1; }, 3.0));
  EXPECT_GE(events.count(SessionEvent::Waiting), 2);
}

TEST_F(EmulatedPortTest, SessionRetriesADeviceThatDoesNotComeUp)
{
  EmulatedPort device(config(9600), received_.receiver());
  device.open();
  FakeDevice driver;
  driver.fail_configure = true;
  Events events;
  SerialSession session(sessionConfig(link_, 9600), driver, events.reporter());
  session.start();
  ASSERT_TRUE(waitUntil([&] { return events.count(SessionEvent::ConfigureFailed) >= 2; }, 3.0));
  EXPECT_NE(events.first(SessionEvent::ConfigureFailed).find("device did not come up: no answer"), std::string::npos);
  EXPECT_FALSE(session.connected());
}

TEST_F(EmulatedPortTest, SilentLineIsReopened)
{
  EmulatedPort device(config(9600), received_.receiver());
  device.open();
  FakeDevice driver;
  Events events;
  SerialSessionConfig c = sessionConfig(link_, 9600);
  c.data_timeout = 0.2;
  SerialSession session(c, driver, events.reporter());
  session.start();
  ASSERT_TRUE(waitUntil([&] { return events.count(SessionEvent::Silent) >= 1; }, 3.0));
  EXPECT_NE(events.first(SessionEvent::Silent).find("no data for 0.2 s"), std::string::npos);
  EXPECT_TRUE(waitUntil([&] { return session.connections() >= 2; }, 3.0));
}

}  // namespace
