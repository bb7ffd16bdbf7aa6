// Over ROS (hil_replay.test): hil.launch as robot 27 records every driver's line (capture_dir). Once every
// driver publishes, the test unplugs every emulated line and plugs it in again (so each capture holds a
// second session, which this test sees whole, and the SICK start-up finds the sensor at 38400 after an
// unanswered 9600 request), drives the vehicle while recording every driver topic, and unplugs the lines
// again. replay.launch then plays the five captures through the same drivers as robot 28, twice as fast,
// each driver waiting until this test subscribes to all its topics (wait_for_subscribers):
// every topic ends with exactly the messages seen live in the second session, byte for byte once the
// header (stamp, seq: replay time) and the frame prefix are set aside, after the first session's. The
// replay drivers report "replay finished" on /diagnostics.
// Loading a driver on a file that is not a capture, or on a capture cut short, fails with a FATAL naming
// the file and the offset.
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <functional>
#include <memory>
#include <sstream>

#include <diagnostic_msgs/DiagnosticStatus.h>
#include <geometry_msgs/TwistWithCovarianceStamped.h>
#include <nodelet/NodeletLoad.h>
#include <ros/serialization.h>
#include <rosgraph_msgs/Log.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/JointState.h>
#include <sensor_msgs/LaserScan.h>
#include <sensor_msgs/NavSatFix.h>
#include <sensor_msgs/Range.h>
#include <std_srvs/SetBool.h>

#include <gtest/gtest.h>

#include "../process_helpers.h"
#include "diagnostic_board.h"
#include "romeo/DcxState.h"
#include "romeo/DriveCommand.h"
#include "test_helpers.h"

using romeo_test::waitFor;
using Level = diagnostic_msgs::DiagnosticStatus;

namespace
{

const char* const kDevices[] = { "dcx", "gps", "gyro", "laser", "sonar" };

/// A topic's messages with the replay-time fields cleared, serialized.
class Stream
{
public:
  virtual ~Stream() = default;
  std::vector<std::vector<std::uint8_t>> msgs;
  std::string topic;
};

template <typename M>
class TypedStream : public Stream
{
public:
  TypedStream(ros::NodeHandle& nh, const std::string& t)
  {
    topic = t;
    sub_ = nh.subscribe<M>(t, 10000, [this](const typename M::ConstPtr& m) {
      M c = *m;
      c.header.seq = 0;
      c.header.stamp = ros::Time();
      const std::size_t slash = c.header.frame_id.find('/');
      if (slash != std::string::npos)
        c.header.frame_id = c.header.frame_id.substr(slash);  // romeo27/gps_link -> /gps_link
      std::vector<std::uint8_t> b(ros::serialization::serializationLength(c));
      ros::serialization::OStream out(b.data(), b.size());
      ros::serialization::serialize(out, c);
      msgs.push_back(std::move(b));
    });
  }

private:
  ros::Subscriber sub_;
};

/// Every topic the five drivers publish, under one namespace.
struct Topics
{
  explicit Topics(const std::string& ns) : nh(ns)
  {
    add<romeo::DcxState>("dcx");
    add<sensor_msgs::JointState>("joint_states");
    add<sensor_msgs::NavSatFix>("gps/fix");
    add<geometry_msgs::TwistWithCovarianceStamped>("gps/vel");
    add<sensor_msgs::Imu>("gyro");
    add<sensor_msgs::LaserScan>("scan");
    for (int i = 0; i < 8; ++i)
      add<sensor_msgs::Range>("sonar/" + std::to_string(i));
  }
  template <typename M>
  void add(const std::string& t)
  {
    streams.push_back(std::make_unique<TypedStream<M>>(nh, t));
  }
  std::size_t total() const
  {
    std::size_t n = 0;
    for (const auto& s : streams)
      n += s->msgs.size();
    return n;
  }
  const Stream& operator[](const std::string& t) const
  {
    for (const auto& s : streams)
      if (s->topic == t)
        return *s;
    throw std::out_of_range(t);
  }
  ros::NodeHandle nh;
  std::vector<std::unique_ptr<Stream>> streams;
};

/// Spins until the total message count has not changed for quiet_s.
bool quiet(const Topics& t, double quiet_s, double timeout_s)
{
  std::size_t last = t.total();
  double since = ros::WallTime::now().toSec();
  return waitFor(
      [&] {
        const double now = ros::WallTime::now().toSec();
        if (t.total() != last)
        {
          last = t.total();
          since = now;
        }
        return now - since > quiet_s;
      },
      timeout_s);
}

bool plug(const std::string& device, bool connected)
{
  std_srvs::SetBool srv;
  srv.request.data = connected;
  return ros::service::call("/romeo27/" + device + "_emulator/connected", srv) && srv.response.success;
}

std::string logDir()
{
  const char* d = std::getenv("ROS_LOG_DIR");
  return d ? d : "/tmp";
}

class HilReplay : public ::testing::Test
{
protected:
  /// A FATAL from `node` on /rosout containing text.
  bool fatal(const std::string& node, const std::string& text)
  {
    for (const auto& m : log_.msgs())
      if (m->level == rosgraph_msgs::Log::FATAL && m->msg.find(node + ": cannot start") != std::string::npos &&
          m->msg.find(text) != std::string::npos)
        return true;
    return false;
  }
  /// Loads a GPS driver replaying `file` into the replay's manager; true if the manager accepted it.
  bool loadReplay(const std::string& name, const std::string& file)
  {
    ros::param::set("/romeo28/" + name + "/replay", file);
    nodelet::NodeletLoad srv;
    srv.request.name = "/romeo28/" + name;
    srv.request.type = "romeo/NmeaGpsDriver";
    // The manager answers a refused load with a failed call.
    return ros::service::call("/romeo28/manager/load_nodelet", srv) && srv.response.success;
  }

  ros::NodeHandle nh_;
  romeo_test::Recorder<rosgraph_msgs::Log> log_{ nh_, "/rosout" };
  romeo_test::DiagnosticBoard board_{ nh_ };
};

TEST_F(HilReplay, CapturedLinesReplayToTheSameMessages)
{
  Topics live("romeo27");
  // Wait for every line, then drive a turn so that every topic changes over time.
  ASSERT_TRUE(waitFor(
      [&] {
        for (const auto& s : live.streams)
          if (s->msgs.size() < 3)
            return false;
        return true;
      },
      60.0))
      << "not every driver came up";
  // Unplugged and back: what follows is a session this test sees from its first byte.
  for (const std::string d : kDevices)
    ASSERT_TRUE(plug(d, false)) << d;
  ASSERT_TRUE(quiet(live, 1.5, 20.0));
  for (const auto& s : live.streams)
    s->msgs.clear();
  for (const std::string d : kDevices)
    ASSERT_TRUE(plug(d, true)) << d;
  ros::Publisher cmd = live.nh.advertise<romeo::DriveCommand>("cmd", 10);
  ros::WallTimer drive = live.nh.createWallTimer(ros::WallDuration(0.1), [&](const ros::WallTimerEvent&) {
    romeo::DriveCommand m;
    m.speed = 1.0;
    m.curvature = 0.2;
    cmd.publish(m);
  });
  // Until every topic has enough of the second session to compare: each driver reconnects on its own
  // back-off after the replug, so the GPS (5 Hz) may start a second or two after the laser.
  ASSERT_TRUE(waitFor(
      [&] {
        for (const auto& st : live.streams)
          if (st->msgs.size() < 20)
            return false;
        return live["scan"].msgs.size() >= 25;
      },
      60.0));
  drive.stop();
  // Every line unplugged: the captures end with the loss, the live topics fall silent.
  for (const std::string d : kDevices)
    ASSERT_TRUE(plug(d, false)) << d;
  ASSERT_TRUE(quiet(live, 1.5, 20.0));

  std::map<std::string, std::string> files;
  for (const std::string d : kDevices)
  {
    ASSERT_TRUE(ros::param::get("/romeo27/" + d + "_driver/capture_file", files[d])) << d;
    struct stat st{};
    ASSERT_EQ(stat(files[d].c_str(), &st), 0) << files[d];
    EXPECT_GT(st.st_size, 1000) << files[d];
    EXPECT_EQ(files[d].find("/tmp/romeo27_" + d + "-"), 0u) << files[d];
  }
  // The recording drivers say what they record.
  EXPECT_EQ(board_.value("romeo27/gps_driver: connection", "capture"), files["gps"]);

  Topics replayed("romeo28");
  const romeo_test::Child child = romeo_test::spawnInGroup(
      { "roslaunch", "romeo", "replay.launch", "robot_id:=28", "rate:=2", "wait_for_subscribers:=true", "odometry:=false", "dcx:=" + files["dcx"],
        "gps:=" + files["gps"], "gyro:=" + files["gyro"], "laser:=" + files["laser"], "sonar:=" + files["sonar"] },
      logDir() + "/hil_replay_launch.out");
  const bool finished = waitFor(
      [&] {
        for (const std::string d : kDevices)
          if (!board_.is("romeo28/" + d + "_driver: connection", Level::OK, "replay finished"))
            return false;
        return true;
      },
      90.0);
  EXPECT_TRUE(finished) << board_.dump("romeo28") << romeo_test::slurp(child.output_path);
  ASSERT_TRUE(quiet(replayed, 1.0, 10.0));
  for (const std::string d : kDevices)
  {
    const std::string c = "romeo28/" + d + "_driver: connection";
    EXPECT_EQ(board_.get(c).hardware_id, files[d]);
    EXPECT_EQ(board_.value(c, "modem lines"), "n/a") << "a replay has no modem lines";
    EXPECT_EQ(board_.value(c, "replay write mismatches"), "0") << d << ": the start-up differs from the recorded one";
    EXPECT_EQ(board_.value(c, "line"), "replay '" + files[d] + "'");
  }

  // The same messages: the replay's last ones are the second session's, all of them, in order; before
  // them come the first session's (which this test saw only in part live, so the first session is
  // required over all topics together, not per topic). Without wait_for_subscribers the replay starts
  // as its driver loads and a subscriber connecting a moment later misses its first messages: with the
  // back-off of 0.5 s between the sessions, on a loaded machine, some of the second session's too.
  std::size_t live_total = 0, replayed_total = 0;
  for (const auto& s : live.streams)
  {
    const auto& l = s->msgs;
    const auto& r = replayed[s->topic].msgs;
    const std::size_t n = l.size();
    live_total += n;
    replayed_total += r.size();
    EXPECT_GE(n, 20u) << s->topic;
    ASSERT_GE(r.size(), n) << s->topic << ": live " << l.size() << " in the second session, replayed " << r.size()
                           << " in both";
    std::size_t differ = 0, first = n;
    for (std::size_t i = 0; i < n; ++i)
      if (l[l.size() - n + i] != r[r.size() - n + i])
      {
        ++differ;
        first = std::min(first, i);
      }
    std::string key = "compared_" + s->topic;
    std::replace(key.begin(), key.end(), '/', '_');
    RecordProperty(key, static_cast<int>(n));
    EXPECT_EQ(differ, 0u) << s->topic << ": " << differ << " of the last " << n << " messages differ, the first at "
                          << first;
  }
  // The drivers came up before the unplug (at least 3 messages on every topic, many more on the gyro's
  // 50 Hz): the replay holds that first session too.
  EXPECT_GT(replayed_total, live_total + 5u) << "the replay holds no first session";

  // A file that is not a capture (a receiver's NMEA log) and a capture cut short: refused, by name and offset.
  const std::string foreign = std::string(ROMEO_TEST_DATA) + "/nmea/garmin17n.log";
  EXPECT_FALSE(loadReplay("foreign_gps", foreign));
  EXPECT_TRUE(waitFor([&] { return fatal("/romeo28/foreign_gps", "capture '" + foreign +
                                                                     "' at offset 0: not a romeo line capture"); },
                      5.0));
  const std::string cut = "/tmp/romeo28_cut_" + std::to_string(getpid()) + ".rlc";
  {
    std::ifstream in(files["gps"], std::ios::binary);
    std::stringstream all;
    all << in.rdbuf();
    const std::string b = all.str();
    std::ofstream(cut, std::ios::binary | std::ios::trunc) << b.substr(0, b.size() - 5);
  }
  EXPECT_FALSE(loadReplay("cut_gps", cut));
  EXPECT_TRUE(waitFor([&] { return fatal("/romeo28/cut_gps", "capture '" + cut + "' at offset "); }, 5.0));
  EXPECT_TRUE(waitFor([&] { return fatal("/romeo28/cut_gps", "truncated: record "); }, 1.0));
  unlink(cut.c_str());

  kill(-child.pid, SIGINT);
  if (!romeo_test::groupGone(child.pid, 30.0))
    kill(-child.pid, SIGKILL);
  for (const auto& f : files)
    unlink(f.second.c_str());
}

}  // namespace

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_hil_replay");
  return RUN_ALL_TESTS();
}
