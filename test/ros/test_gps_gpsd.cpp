// gpsd reads our emulated GPS line (gps_gpsd.test: hil.launch with gps_driver:=false). The test starts
// gpsd itself, read-only on its own port (never the system's 2947), reads its JSON TPV reports over
// a socket and stops it at the end; every wait is bounded. Each 3-D fix must lie within 3 m of the
// true antenna position through WGS-84, with the ellipsoidal altitude gpsd derives from GGA's MSL
// altitude and geoid separation.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <ros/ros.h>

#include "../process_helpers.h"
#include "gps_client_helpers.h"

using romeo_test::ClientFix;

namespace
{

/// A TCP port nobody listens on now (the kernel's pick), never gpsd's default 2947.
int freePort()
{
  for (int attempt = 0; attempt < 5; ++attempt)
  {
    const int s = socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    a.sin_port = 0;
    socklen_t len = sizeof(a);
    const bool ok = bind(s, reinterpret_cast<sockaddr*>(&a), sizeof(a)) == 0 &&
                    getsockname(s, reinterpret_cast<sockaddr*>(&a), &len) == 0;
    close(s);
    if (ok && ntohs(a.sin_port) != 2947)
      return ntohs(a.sin_port);
  }
  return -1;
}

/// The value after "key": in one JSON object line (numbers only); false if absent.
bool jsonNumber(const std::string& line, const std::string& key, double& out)
{
  const auto at = line.find("\"" + key + "\":");
  if (at == std::string::npos)
    return false;
  const char* start = line.c_str() + at + key.size() + 3;
  char* end = nullptr;
  out = std::strtod(start, &end);
  return end != start;
}

/// The string after "key":" in one JSON object line.
std::string jsonString(const std::string& line, const std::string& key)
{
  const auto at = line.find("\"" + key + "\":\"");
  if (at == std::string::npos)
    return std::string();
  const auto from = at + key.size() + 4;
  return line.substr(from, line.find('"', from) - from);
}

/// Unix seconds of an ISO 8601 UTC time "2026-12-17T05:01:10.400Z"; NaN if malformed.
double isoToUnix(const std::string& iso)
{
  std::tm tm{};
  double sec = 0.0;
  if (std::sscanf(iso.c_str(), "%d-%d-%dT%d:%d:%lfZ", &tm.tm_year, &tm.tm_mon, &tm.tm_mday, &tm.tm_hour, &tm.tm_min,
                  &sec) != 6)
    return std::nan("");
  tm.tm_year -= 1900;
  tm.tm_mon -= 1;
  tm.tm_sec = 0;
  return static_cast<double>(timegm(&tm)) + sec;
}

/// gpsd in the foreground, started and stopped by this test.
class Gpsd
{
public:
  Gpsd(const std::string& device, int baud, int port, const std::string& log) : log_(log)
  {
    prctl(PR_SET_CHILD_SUBREAPER, 1);
    child_.output_path = log;
    child_.pid = fork();
    if (child_.pid == 0)
    {
      setpgid(0, 0);
      prctl(PR_SET_PDEATHSIG, SIGTERM);  // never outlives the test, whatever ends it
      const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      dup2(fd, 1);
      dup2(fd, 2);
      // -N foreground, -n read without waiting for a client, -b read-only (never writes to the line),
      // -s the line's speed, -S our own port; no control socket.
      const std::string b = std::to_string(baud), p = std::to_string(port);
      execlp("gpsd", "gpsd", "-N", "-n", "-b", "-s", b.c_str(), "-S", p.c_str(), "-D", "1", device.c_str(),
             static_cast<char*>(nullptr));
      _exit(127);
    }
    setpgid(child_.pid, child_.pid);
  }
  ~Gpsd() { stop(); }

  /// SIGTERM, then SIGKILL after 5 s; true if gpsd had to be killed or was already gone.
  void stop()
  {
    if (child_.pid <= 0)
      return;
    kill(-child_.pid, SIGTERM);
    if (romeo_test::waitExit(child_, 5.0) == -1)
    {
      kill(-child_.pid, SIGKILL);
      romeo_test::waitExit(child_, 5.0);
    }
    child_.pid = -1;
  }
  bool running() const { return child_.pid > 0 && waitpid(child_.pid, nullptr, WNOHANG) == 0; }
  std::string log() const
  {
    std::ifstream in(log_);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }

private:
  std::string log_;
  romeo_test::Child child_;
};

/// Connects to gpsd on localhost:port, retrying until timeout_s; -1 if it never listens.
int connectTo(int port, double timeout_s)
{
  int fd = -1;
  romeo_test::waitFor(
      [&] {
        fd = socket(AF_INET, SOCK_STREAM, 0);
        sockaddr_in a{};
        a.sin_family = AF_INET;
        a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        a.sin_port = htons(static_cast<uint16_t>(port));
        if (connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof(a)) == 0)
          return true;
        close(fd);
        fd = -1;
        return false;
      },
      timeout_s);
  return fd;
}

TEST(GpsdClient, ReportsFixesWithin3mOfTheTruth)
{
  romeo_test::ClientSetup setup;
  ASSERT_TRUE(romeo_test::readClientSetup(setup));
  const std::string& device = setup.device;
  const int baud = setup.baud, wanted = setup.wanted;
  romeo_test::DrivenVehicle vehicle(setup.ns);
  ASSERT_TRUE(romeo_test::waitForPath(device, 30.0)) << device << " never appeared";
  ASSERT_TRUE(romeo_test::waitFor([&] { return vehicle.truth().size() > 10; }, 30.0)) << "no ground_truth";

  const int port = freePort();
  ASSERT_GT(port, 0);
  const std::string log = std::string(std::getenv("ROS_LOG_DIR") ? std::getenv("ROS_LOG_DIR") : "/tmp") +
                          "/gpsd_" + std::to_string(port) + ".log";
  Gpsd gpsd(device, baud, port, log);
  const int fd = connectTo(port, 10.0);
  ASSERT_GE(fd, 0) << "gpsd never listened on " << port << ":\n" << gpsd.log();
  const std::string watch = "?WATCH={\"enable\":true,\"json\":true};\n";
  ASSERT_EQ(write(fd, watch.data(), watch.size()), static_cast<ssize_t>(watch.size()));

  std::vector<ClientFix> fixes;
  std::string pending;
  int tpv = 0, tpv_3d = 0;
  romeo_test::waitFor(
      [&] {
        pollfd p{ fd, POLLIN, 0 };
        if (poll(&p, 1, 10) <= 0)
          return false;
        char buf[4096];
        const ssize_t n = read(fd, buf, sizeof(buf));
        if (n <= 0)
          return true;  // gpsd went away: stop waiting, the checks below say so
        pending.append(buf, static_cast<std::size_t>(n));
        std::size_t eol;
        while ((eol = pending.find('\n')) != std::string::npos)
        {
          const std::string line = pending.substr(0, eol);
          pending.erase(0, eol + 1);
          if (line.find("\"class\":\"TPV\"") == std::string::npos)
            continue;
          ++tpv;
          double mode = 0, status = 0;
          ClientFix f;
          f.stamp = isoToUnix(jsonString(line, "time"));
          if (jsonNumber(line, "mode", mode) && mode >= 3 && jsonNumber(line, "lat", f.lat_deg) &&
              jsonNumber(line, "lon", f.lon_deg) && jsonNumber(line, "altHAE", f.alt_hae) &&
              jsonNumber(line, "altMSL", f.alt_msl) && std::isfinite(f.stamp))
          {
            ++tpv_3d;
            EXPECT_TRUE(jsonNumber(line, "status", status) && status == 2) << "DGPS (GGA quality 2): " << line;
            f.received = ros::Time::now().toSec();
          fixes.push_back(f);
          }
        }
        return static_cast<int>(fixes.size()) >= wanted;
      },
      40.0);
  close(fd);
  const bool was_running = gpsd.running();
  gpsd.stop();
  EXPECT_TRUE(was_running) << "gpsd ended early:\n" << gpsd.log();
  ASSERT_GE(static_cast<int>(fixes.size()), wanted) << tpv << " TPV reports, " << tpv_3d << " with a 3-D fix:\n"
                                                    << gpsd.log();
  romeo_test::expectFixesFollowTheVehicle(vehicle, fixes, wanted, "gpsd");
}

}  // namespace

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_gps_gpsd");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
