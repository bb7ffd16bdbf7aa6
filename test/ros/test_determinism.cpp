// Two runs of the same scenario (a 2-vehicle fleet with scripted commands, simulated time, same seed) give
// bit-identical message streams on every topic: each stream (topic and publisher; /tf per child frame)
// is compared message by message, byte for byte, up to a cut-off time. The first run also listens to
// /diagnostics (wall-time health reports, filled only while someone listens): the streams must not care.
#include <map>
#include <string>
#include <vector>

#include <diagnostic_msgs/DiagnosticArray.h>
#include <gtest/gtest.h>
#include <ros/serialization.h>
#include <rosgraph_msgs/Clock.h>
#include <std_srvs/Empty.h>
#include <tf2_msgs/TFMessage.h>
#include <topic_tools/shape_shifter.h>

#include "../process_helpers.h"
#include "test_helpers.h"

using romeo_test::waitFor;

namespace
{
constexpr double kRunUntil = 11.0;  // s of simulated time recorded (time starts at 1 s)
constexpr double kCompareUntil = 9.0;  // s: streams are compared up to here (run ends are ragged)

struct Stamped
{
  double t;
  std::vector<std::uint8_t> bytes;
};
using Streams = std::map<std::string, std::vector<Stamped>>;

// Header-first messages: seq (4 bytes), then stamp secs and nsecs.
double headerStamp(const std::vector<std::uint8_t>& b)
{
  if (b.size() < 12)
    return 0.0;
  std::uint32_t s, ns;
  std::memcpy(&s, &b[4], 4);
  std::memcpy(&ns, &b[8], 4);
  return s + 1e-9 * ns;
}

template <typename M>
std::vector<std::uint8_t> serialize(const M& m)
{
  std::vector<std::uint8_t> b(ros::serialization::serializationLength(m));
  ros::serialization::OStream out(b.data(), b.size());
  ros::serialization::serialize(out, m);
  return b;
}

/// diagnostics: also subscribe to /diagnostics; *statuses counts what arrived.
Streams record(bool diagnostics, std::size_t* statuses = nullptr)
{
  Streams streams;
  const std::string fleet = std::string(ROMEO_TEST_DATA) + "/fleet/determinism.yaml";
  const romeo_test::Child launch = romeo_test::spawnInGroup(
      { "roslaunch", "romeo", "fleet.launch", "fleet:=" + fleet, "use_sim_time:=true", "real_time_factor:=2",
        "autostart:=false", "world_markers:=false", "seed:=7", "clock_period:=0.01" },
      "/tmp/romeo_determinism.out");
  ros::NodeHandle nh;
  const std::vector<std::string> per_robot = { "ground_truth", "dcx", "odom", "joint_states", "scan", "gps/fix",
                                               "gps/vel",      "gyro", "cmd",  "sonar/0",      "sonar/3", "sonar/7" };
  std::vector<std::string> topics;
  for (const char* r : { "/romeo31/", "/romeo32/" })
    for (const std::string& t : per_robot)
      topics.push_back(r + t);
  std::vector<ros::Subscriber> subs;
  double clock = 0.0;
  auto start = [&] {
    for (const std::string& topic : topics)
      subs.push_back(nh.subscribe<topic_tools::ShapeShifter>(
          topic, 100000, [&streams, topic](const ros::MessageEvent<topic_tools::ShapeShifter const>& e) {
            std::vector<std::uint8_t> b(e.getMessage()->size());
            ros::serialization::OStream out(b.data(), b.size());
            e.getMessage()->write(out);
            streams[topic + "|" + e.getPublisherName()].push_back(Stamped{ headerStamp(b), b });
          }));
    for (const char* topic : { "/tf", "/tf_static" })
      subs.push_back(nh.subscribe<tf2_msgs::TFMessage>(
          topic, 100000, [&streams, topic](const ros::MessageEvent<tf2_msgs::TFMessage const>& e) {
            // Transforms of different nodelets share one /tf publication: compare per child frame.
            for (const auto& tf : e.getMessage()->transforms)
              streams[std::string(topic) + "|" + e.getPublisherName() + "|" + tf.child_frame_id].push_back(
                  Stamped{ tf.header.stamp.toSec(), serialize(tf) });
          }));
    if (diagnostics)
      subs.push_back(nh.subscribe<diagnostic_msgs::DiagnosticArray>(
          "/diagnostics", 1000, [statuses](const diagnostic_msgs::DiagnosticArray::ConstPtr& m) {
            if (statuses)
              *statuses += m->status.size();
          }));
    subs.push_back(nh.subscribe<rosgraph_msgs::Clock>("/clock", 100000, [&](const rosgraph_msgs::Clock::ConstPtr& c) {
      clock = c->clock.toSec();
      streams["/clock"].push_back(Stamped{ clock, serialize(*c) });
    }));
  };
  // Everything is advertised (and time held) before we subscribe; then wait until every stream is connected.
  const bool advertised = waitFor(
      [&] {
        ros::master::V_TopicInfo all;
        if (!ros::master::getTopics(all))
          return false;
        std::size_t found = 0;
        for (const auto& t : all)
          found += std::count(topics.begin(), topics.end(), t.name);
        return found == topics.size();
      },
      90.0);
  if (advertised)
  {
    start();
    const bool connected = waitFor(
        [&] {
          for (const ros::Subscriber& s : subs)
            if (s.getNumPublishers() == 0)
              return false;
          return true;
        },
        30.0);
    EXPECT_TRUE(connected);
    // robot_state_publisher stamps its static transforms with the time it starts: it must be up while
    // time is still held.
    const bool statics = waitFor(
        [&] {
          int n = 0;
          for (const auto& kv : streams)
            n += kv.first.rfind("/tf_static|", 0) == 0 && kv.first.find("/chassis_link") != std::string::npos;
          return n == 2;
        },
        30.0);
    EXPECT_TRUE(statics);
    std_srvs::Empty go;
    EXPECT_TRUE(ros::service::waitForService("/fleet_manager/sim_clock/start", 10000));
    EXPECT_TRUE(ros::service::call("/fleet_manager/sim_clock/start", go));
    EXPECT_TRUE(waitFor([&] { return clock >= kRunUntil; }, 120.0)) << "simulated time reached " << clock;
  }
  EXPECT_TRUE(advertised) << romeo_test::slurp(launch.output_path);
  subs.clear();
  kill(-launch.pid, SIGINT);
  romeo_test::waitExit(launch, 20.0);
  if (!romeo_test::groupGone(launch.pid, 10.0))
    kill(-launch.pid, SIGKILL);
  return streams;
}

TEST(Determinism, TwoRunsPublishBitIdenticalStreams)
{
  std::size_t statuses = 0;
  const Streams a = record(true, &statuses);
  const Streams b = record(false);
  ASSERT_FALSE(a.empty());
  EXPECT_GT(statuses, 50u) << "the first run's diagnostics were not running";
  std::size_t compared = 0, streams = 0;
  for (const auto& kv : a)
  {
    std::vector<const Stamped*> sa, sb;
    for (const Stamped& s : kv.second)
      if (s.t <= kCompareUntil)
        sa.push_back(&s);
    auto other = b.find(kv.first);
    ASSERT_NE(other, b.end()) << "stream " << kv.first << " missing from the second run";
    for (const Stamped& s : other->second)
      if (s.t <= kCompareUntil)
        sb.push_back(&s);
    ASSERT_EQ(sa.size(), sb.size()) << kv.first;
    for (std::size_t i = 0; i < sa.size(); ++i)
      ASSERT_EQ(sa[i]->bytes, sb[i]->bytes) << kv.first << " message " << i << " at " << sa[i]->t << " s";
    compared += sa.size();
    ++streams;
  }
  EXPECT_EQ(a.size(), b.size());
  EXPECT_GT(compared, 5000u);  // it really recorded the runs (about 950 messages per simulated second)
  RecordProperty("streams", static_cast<int>(streams));
  RecordProperty("messages_compared", static_cast<int>(compared));
}
}  // namespace

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_determinism");
  return RUN_ALL_TESTS();
}
