// Two runs of the same scenario (a 2-vehicle fleet with scripted commands, simulated time, same seed) give
// bit-identical message streams on every topic: each stream (topic and publisher; /tf per child frame)
// is compared message by message, byte for byte, up to a cut-off time. And what a subscriber receives
// does not depend on who else listens or since when: a run recorded late and on a subset of the topics
// receives the same bytes as the run recorded in full from the start. The first run also listens to
// /diagnostics (wall-time health reports, filled only while someone listens): the streams must not care.
// And the same fleet split over two managers (fleet_two_hosts.launch on this machine, one vehicle each,
// in one lockstep) publishes the same bytes as in one manager: each vehicle's laser and sonars see the
// other, which lives in the other manager. Scripted actors walk beside them (every manager holds them; one
// is triggered by robot 31, in view of robot 32): /actors/states and /actors/markers are streams too, and
// the vehicles' sensors see the actors. With ROMEO_SPLIT_MANAGERS=K (K > 2; scripts/scale_benchmark
// --identity K), only the check for K managers runs: four vehicles, in one manager and split over K.
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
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
#include "romeo/ActorStates.h"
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

// The per-robot topics of the scenario: every topic each vehicle publishes (the test checks that the
// master lists no other, so a new topic cannot be left out).
const std::vector<std::string>& perRobotTopics()
{
  static const std::vector<std::string> topics = { "ground_truth", "ground_truth_batch", "dcx", "odom", "joint_states", "scan",
                                                   "gps/fix",      "gps/vel",  "gyro",     "cmd",          "sonar/0",
                                                   "sonar/1",      "sonar/2",  "sonar/3",  "sonar/4",      "sonar/5",
                                                   "sonar/6",      "sonar/7",  "collision", "clearance",
                                                   "collision_markers" };
  return topics;
}
/// ROMEO_SPLIT_MANAGERS, or 0.
int splitManagers()
{
  const char* k = std::getenv("ROMEO_SPLIT_MANAGERS");
  return k ? std::atoi(k) : 0;
}
/// The scenario's vehicles: two, or four for the K-manager check.
std::vector<std::string> robots()
{
  if (splitManagers() > 2)
    return { "/romeo31/", "/romeo32/", "/romeo33/", "/romeo34/" };
  return { "/romeo31/", "/romeo32/" };
}

// The actors' topics (test/data/actors/determinism.yaml), published by one manager of a split fleet.
const std::vector<std::string>& actorTopics()
{
  static const std::vector<std::string> topics = { "/actors/states", "/actors/markers" };
  return topics;
}

std::vector<std::string> everyTopic()
{
  std::vector<std::string> topics;
  for (const std::string& r : robots())
    for (const std::string& t : perRobotTopics())
      topics.push_back(r + t);
  topics.insert(topics.end(), actorTopics().begin(), actorTopics().end());
  return topics;
}

// A MarkerArray has no header of its own: the time is its first marker's (after the array's length).
double stampOf(const std::string& topic, const std::vector<std::uint8_t>& b)
{
  if (topic != "/actors/markers")
    return headerStamp(b);
  return b.size() < 16 ? 0.0 : headerStamp(std::vector<std::uint8_t>(b.begin() + 4, b.end()));
}

// What a recording subscribes to, and when.
struct Plan
{
  std::vector<std::string> topics;  // besides /tf, /tf_static and /clock
  bool tf = true;
  double subscribe_at = 0.0;        // s of simulated time; 0: before time starts (and wait for every connection)
  bool diagnostics = false;         // also subscribe to /diagnostics
  bool split = false;               // the fleet over two managers (fleet_two_hosts.launch), 31 and 32 apart,
                                    // or over splitManagers() managers (a launch file of fleet.launch each)
};

/// *statuses counts the diagnostic statuses that arrived (Plan::diagnostics).
Streams record(const Plan& plan, std::size_t* statuses = nullptr)
{
  Streams streams;
  const int k = splitManagers();
  const std::string fleet = std::string(ROMEO_TEST_DATA) + (k > 2 ? "/fleet/determinism4.yaml" : "/fleet/determinism.yaml");
  const std::vector<std::string> common = { "use_sim_time:=true", "real_time_factor:=2", "autostart:=false",
                                            "world_markers:=false", "seed:=7", "clock_period:=0.01",
                                            "actors:=" + std::string(ROMEO_TEST_DATA) + "/actors/determinism.yaml" };
  std::vector<std::string> cmd = { "roslaunch", "romeo", plan.split ? "fleet_two_hosts.launch" : "fleet.launch",
                                   "fleet:=" + fleet };
  cmd.insert(cmd.end(), common.begin(), common.end());
  std::string clock_manager = plan.split ? "/fleet_manager_a" : "/fleet_manager";
  if (plan.split && k > 2)
  {
    // K managers, one vehicle each, the first loading the fleet's parameters and running the clock.
    const std::string path = "/tmp/romeo_determinism_split_" + std::to_string(getpid()) + ".launch";
    std::string managers, xml = "<launch>\n";
    for (int i = 0; i < k; ++i)
      managers += (i ? ", /fleet_manager_" : "/fleet_manager_") + std::to_string(i);
    for (int i = 0; i < k; ++i)
    {
      xml += "  <include file=\"$(find romeo)/launch/fleet.launch\">\n";
      auto arg = [&xml](const std::string& n, const std::string& v) { xml += "    <arg name=\"" + n + "\" value=\"" + v + "\"/>\n"; };
      arg("fleet", fleet);
      arg("manager", "fleet_manager_" + std::to_string(i));
      arg("ids", "[" + std::to_string(31 + i) + "]");
      arg("managers", "[" + managers + "]");
      arg("params", i == 0 ? "true" : "false");
      for (const std::string& c : common)
        arg(c.substr(0, c.find(":=")), c.substr(c.find(":=") + 2));
      xml += "  </include>\n";
    }
    std::ofstream(path) << xml << "</launch>\n";
    cmd = { "roslaunch", path };
    clock_manager = "/fleet_manager_0";
  }
  else if (plan.split)
    cmd.insert(cmd.end(), { "ids_a:=[31]", "ids_b:=[32]" });
  const romeo_test::Child launch = romeo_test::spawnInGroup(cmd, "/tmp/romeo_determinism.out");
  ros::NodeHandle nh;
  const std::vector<std::string> all = everyTopic();
  std::vector<ros::Subscriber> subs;
  double clock = 0.0;
  ros::Subscriber clock_sub;
  auto start = [&] {
    for (const std::string& topic : plan.topics)
      subs.push_back(nh.subscribe<topic_tools::ShapeShifter>(
          topic, 100000, [&streams, topic](const ros::MessageEvent<topic_tools::ShapeShifter const>& e) {
            std::vector<std::uint8_t> b(e.getMessage()->size());
            ros::serialization::OStream out(b.data(), b.size());
            e.getMessage()->write(out);
            streams[topic + "|" + e.getPublisherName()].push_back(Stamped{ stampOf(topic, b), b });
          }));
    if (plan.tf)
      for (const char* topic : { "/tf", "/tf_static" })
        subs.push_back(nh.subscribe<tf2_msgs::TFMessage>(
            topic, 100000, [&streams, topic](const ros::MessageEvent<tf2_msgs::TFMessage const>& e) {
              // Transforms of different nodelets share one /tf publication: compare per child frame.
              for (const auto& tf : e.getMessage()->transforms)
                streams[std::string(topic) + "|" + e.getPublisherName() + "|" + tf.child_frame_id].push_back(
                    Stamped{ tf.header.stamp.toSec(), serialize(tf) });
            }));
    if (plan.diagnostics)
      subs.push_back(nh.subscribe<diagnostic_msgs::DiagnosticArray>(
          "/diagnostics", 1000, [statuses](const diagnostic_msgs::DiagnosticArray::ConstPtr& m) {
            if (statuses)
              *statuses += m->status.size();
          }));
  };
  // /clock first, always: the late recording needs the time to know when to subscribe.
  clock_sub = nh.subscribe<rosgraph_msgs::Clock>("/clock", 100000, [&](const rosgraph_msgs::Clock::ConstPtr& c) {
    clock = c->clock.toSec();
    streams["/clock"].push_back(Stamped{ clock, serialize(*c) });
  });
  // Everything is advertised (and time held) before anything is subscribed.
  std::vector<std::string> extra;
  const bool advertised = waitFor(
      [&] {
        ros::master::V_TopicInfo listed;
        if (!ros::master::getTopics(listed))
          return false;
        std::size_t found = 0;
        extra.clear();
        for (const auto& t : listed)
        {
          const bool known = std::count(all.begin(), all.end(), t.name) > 0;
          found += known;
          if (!known && t.name != "/clock" && t.name != "/tf" && t.name != "/tf_static" && t.name != "/diagnostics" &&
              t.name.rfind("/rosout", 0) != 0 && t.name.rfind("/fleet_clock/", 0) != 0)
            extra.push_back(t.name);
        }
        return found == all.size();
      },
      90.0);
  for (const std::string& t : extra)
    ADD_FAILURE() << "topic " << t << " is published but not recorded: add it to perRobotTopics()";
  if (advertised)
  {
    if (plan.subscribe_at <= 0.0)
    {
      start();
      const bool connected = waitFor(
          [&] {
            for (const ros::Subscriber& s : subs)
              if (s.getNumPublishers() == 0)
                return false;
            return clock_sub.getNumPublishers() > 0;
          },
          30.0);
      EXPECT_TRUE(connected);
      if (plan.tf)
      {
        // robot_state_publisher stamps its static transforms with the time it starts: it must be up
        // while time is still held.
        const bool statics = waitFor(
            [&] {
              int n = 0;
              for (const auto& kv : streams)
                n += kv.first.rfind("/tf_static|", 0) == 0 && kv.first.find("/chassis_link") != std::string::npos;
              return n == static_cast<int>(robots().size());
            },
            30.0);
        EXPECT_TRUE(statics);
      }
    }
    else
      EXPECT_TRUE(waitFor([&] { return clock_sub.getNumPublishers() > 0; }, 30.0));
    std_srvs::Empty go;
    EXPECT_TRUE(ros::service::waitForService(clock_manager + "/sim_clock/start", 10000));
    EXPECT_TRUE(ros::service::call(clock_manager + "/sim_clock/start", go));
    if (plan.subscribe_at > 0.0)
    {
      // As `rosbag record` started after the launch: the simulation has been running unobserved.
      EXPECT_TRUE(waitFor([&] { return clock >= plan.subscribe_at; }, 60.0)) << "simulated time reached " << clock;
      start();
    }
    EXPECT_TRUE(waitFor([&] { return clock >= kRunUntil; }, 120.0)) << "simulated time reached " << clock;
  }
  EXPECT_TRUE(advertised) << romeo_test::slurp(launch.output_path);
  subs.clear();
  clock_sub.shutdown();
  kill(-launch.pid, SIGINT);
  romeo_test::waitExit(launch, 20.0);
  if (!romeo_test::groupGone(launch.pid, 10.0))
    kill(-launch.pid, SIGKILL);
  return streams;
}

std::vector<const Stamped*> upTo(const std::vector<Stamped>& s, double t)
{
  std::vector<const Stamped*> out;
  for (const Stamped& m : s)
    if (m.t <= t)
      out.push_back(&m);
  return out;
}

// /clock goes through SimClock's 10-message queue at 200 messages/s: a busy recorder loses a few in
// transit, which says nothing about the simulation. Its messages are compared by stamp instead: every
// one received in both runs is the same bytes, on the same grid, and at most 2 % are missing.
void expectSameClock(const std::vector<Stamped>& a, const std::vector<Stamped>& b)
{
  std::map<double, const Stamped*> by_stamp;
  for (const Stamped& m : b)
    if (m.t <= kCompareUntil)
      by_stamp[m.t] = &m;
  std::size_t matched = 0, n = 0;
  for (const Stamped& m : a)
  {
    if (m.t > kCompareUntil)
      continue;
    ++n;
    auto it = by_stamp.find(m.t);
    if (it == by_stamp.end())
      continue;
    ++matched;
    EXPECT_EQ(m.bytes, it->second->bytes) << "/clock at " << m.t << " s";
  }
  EXPECT_GE(matched, 0.98 * std::max(n, by_stamp.size())) << "/clock: " << n << " and " << by_stamp.size() << " messages";
}

// The run every comparison starts from: every topic, subscribed before time starts, and /diagnostics.
std::size_t g_full_run_statuses = 0;
const Streams& fullRun()
{
  static const Streams streams = record(Plan{ everyTopic(), true, 0.0, true }, &g_full_run_statuses);
  return streams;
}

/// The streams keyed by topic (and child frame) alone: which manager publishes a vehicle's topics differs
/// between a fleet in one manager and a split one.
Streams withoutPublishers(const Streams& s)
{
  Streams out;
  for (const auto& kv : s)
  {
    const std::size_t a = kv.first.find('|');
    if (a == std::string::npos)
    {
      out[kv.first] = kv.second;
      continue;
    }
    const std::size_t b = kv.first.find('|', a + 1);
    out[kv.first.substr(0, a) + (b == std::string::npos ? "" : kv.first.substr(b))] = kv.second;
  }
  return out;
}

/// Every stream of a is in b, the same bytes message by message up to kCompareUntil; *compared: the
/// messages compared, *streams: the streams.
void expectSameStreams(const Streams& a, const Streams& b, std::size_t* compared, std::size_t* streams)
{
  *compared = *streams = 0;
  for (const auto& kv : a)
  {
    const std::vector<const Stamped*> sa = upTo(kv.second, kCompareUntil);
    auto other = b.find(kv.first);
    ASSERT_NE(other, b.end()) << "stream " << kv.first << " missing from the second run";
    if (kv.first == "/clock")
    {
      expectSameClock(kv.second, other->second);
      continue;
    }
    const std::vector<const Stamped*> sb = upTo(other->second, kCompareUntil);
    std::size_t d = 0;  // first message whose stamp differs, for the report
    while (d < sa.size() && d < sb.size() && sa[d]->t == sb[d]->t)
      ++d;
    ASSERT_EQ(sa.size(), sb.size()) << kv.first << ": stamps differ from message " << d << " ("
                                     << (d < sa.size() ? sa[d]->t : -1.0) << " s vs " << (d < sb.size() ? sb[d]->t : -1.0)
                                     << " s)";
    for (std::size_t i = 0; i < sa.size(); ++i)
      ASSERT_EQ(sa[i]->bytes, sb[i]->bytes) << kv.first << " message " << i << " at " << sa[i]->t << " s";
    *compared += sa.size();
    ++*streams;
  }
  EXPECT_EQ(a.size(), b.size());
}

TEST(Determinism, TwoRunsPublishBitIdenticalStreams)
{
  const Streams& a = fullRun();
  const Streams b = record(Plan{ everyTopic(), true, 0.0 });
  ASSERT_FALSE(a.empty());
  EXPECT_GT(g_full_run_statuses, 50u) << "the first run's diagnostics were not running";
  std::size_t streams = 0, compared = 0;
  expectSameStreams(a, b, &compared, &streams);
  // Every topic of every vehicle is a stream (one publisher each), besides /clock and the transforms.
  for (const std::string& topic : everyTopic())
    EXPECT_TRUE(std::any_of(a.begin(), a.end(), [&](const auto& kv) { return kv.first.rfind(topic + "|", 0) == 0; }))
        << topic << " recorded nothing";
  EXPECT_GT(compared, 5000u);  // it really recorded the runs (about 950 messages per simulated second)
  // The scenario includes a collision (31 and 32 at 4.889 s): both report it, in the streams compared.
  for (const std::string& r : splitManagers() > 2 ? std::vector<std::string>() : robots())
  {
    auto it = std::find_if(a.begin(), a.end(), [&](const auto& kv) { return kv.first.rfind(r + "collision|", 0) == 0; });
    ASSERT_NE(it, a.end()) << r << "collision";
    EXPECT_FALSE(it->second.empty()) << r << " reported no collision";
  }
  // The actors moved, and robot 31 triggered the stepper within the streams compared.
  if (splitManagers() <= 2)
  {
    auto it = std::find_if(a.begin(), a.end(), [](const auto& kv) { return kv.first.rfind("/actors/states|", 0) == 0; });
    ASSERT_NE(it, a.end());
    const std::vector<const Stamped*> states = upTo(it->second, kCompareUntil);
    ASSERT_FALSE(states.empty());
    romeo::ActorStates last;
    std::vector<std::uint8_t> bytes = states.back()->bytes;
    ros::serialization::IStream in(bytes.data(), bytes.size());
    ros::serialization::deserialize(in, last);
    ASSERT_EQ(last.actors.size(), 3u);
    EXPECT_EQ(last.actors[2].name, "stepper");
    EXPECT_GT(last.actors[2].triggered, 1.0) << "robot 31 never came within 12 m of the stepper";
    // Triggered at about 4.3 s, its 3 m at 1 m/s are walked by the end of the comparison: at its end.
    EXPECT_EQ(last.actors[2].phase, romeo::ActorState::DONE);
    EXPECT_EQ(last.actors[2].pose.position.x, 9.5);
    std::printf("  the stepper was triggered at %.2f s\n", last.actors[2].triggered);
  }
  std::printf("  compared %zu streams, %zu messages byte for byte\n", streams, compared);
  RecordProperty("streams", static_cast<int>(streams));
  RecordProperty("messages_compared", static_cast<int>(compared));
}

// The same scenario, recorded as a user who starts `rosbag record` a moment after the launch would: nobody
// listens to the lasers and sonars for the first 3 s of simulated time (their casts are skipped), then a
// subset of the topics is subscribed (one vehicle's laser and two of its sonars, the other's one sonar and
// no laser at all). Every message it receives is the same bytes as in the run observed from the start:
// skipped work leaves no trace (noise per (seed, robot, sensor, epoch, beam), header.seq counted).
TEST(Determinism, ALateSubscriberToSomeTopicsReceivesTheSameBytes)
{
  const std::vector<std::string> subset = { "/romeo31/scan",   "/romeo31/sonar/2", "/romeo31/sonar/5",
                                            "/romeo31/gps/fix", "/romeo31/gyro",    "/romeo31/odom",
                                            "/romeo32/sonar/6", "/romeo32/dcx",     "/romeo32/ground_truth",
                                            "/romeo32/joint_states" };
  const Streams late = record(Plan{ subset, true, 4.0 });
  const Streams& full = fullRun();
  ASSERT_FALSE(full.empty());
  std::size_t compared = 0, streams = 0;
  for (const auto& kv : late)
  {
    const std::vector<const Stamped*> sl = upTo(kv.second, kCompareUntil);
    if (sl.empty())
      continue;
    auto other = full.find(kv.first);
    ASSERT_NE(other, full.end()) << "stream " << kv.first << " missing from the full run";
    if (kv.first == "/clock")
    {
      expectSameClock(kv.second, other->second);
      continue;
    }
    const std::vector<const Stamped*> sf = upTo(other->second, kCompareUntil);
    // The late stream is a stretch of the full one: it starts at some message and follows it message by
    // message (a latched /tf_static message arrives as it was published).
    std::size_t j = 0;
    while (j < sf.size() && sf[j]->t != sl[0]->t)
      ++j;
    ASSERT_LT(j, sf.size()) << kv.first << ": no message at " << sl[0]->t << " s in the full run";
    ASSERT_LE(j + sl.size(), sf.size()) << kv.first;
    for (std::size_t i = 0; i < sl.size(); ++i)
      if (sl[i]->bytes != sf[j + i]->bytes)
      {
        // One report per stream: the first message that differs, and where (seq is bytes 0-3).
        std::size_t at = 0;
        while (at < sl[i]->bytes.size() && at < sf[j + i]->bytes.size() && sl[i]->bytes[at] == sf[j + i]->bytes[at])
          ++at;
        ADD_FAILURE() << kv.first << " message " << i << " at " << sl[i]->t << " s (" << j + i
                      << " in the full run) differs from byte " << at << " of " << sl[i]->bytes.size();
        break;
      }
    compared += sl.size();
    ++streams;
  }
  // It subscribed late (nothing before 4 s but the latched transforms) and received every topic it asked for.
  for (const std::string& topic : subset)
  {
    auto it = std::find_if(late.begin(), late.end(), [&](const auto& kv) { return kv.first.rfind(topic + "|", 0) == 0; });
    ASSERT_NE(it, late.end()) << topic << " received nothing";
    EXPECT_GT(it->second.size(), 10u) << topic;
    EXPECT_GE(it->second.front().t, 4.0) << topic;
  }
  EXPECT_EQ(std::count_if(late.begin(), late.end(), [](const auto& kv) { return kv.first.find("/romeo32/scan") != std::string::npos; }), 0);
  EXPECT_GT(compared, 2000u);
  std::printf("  late subscriber: compared %zu streams, %zu messages byte for byte\n", streams, compared);
  RecordProperty("late_streams", static_cast<int>(streams));
  RecordProperty("late_messages_compared", static_cast<int>(compared));
}
// The fleet over two managers, one vehicle each, in one lockstep: the same bytes on every topic as in one
// manager. The vehicles see each other in the scenario, so the scans and sonar ranges compared include the
// other manager's vehicle (and test_fleet_see_each_other's split run checks such a hit by distance).
TEST(Determinism, AFleetSplitOverTwoManagersPublishesTheSameStreams)
{
  Plan plan{ everyTopic(), true, 0.0 };
  plan.split = true;
  const Streams split = withoutPublishers(record(plan));
  const Streams one = withoutPublishers(fullRun());
  ASSERT_FALSE(one.empty());
  std::size_t streams = 0, compared = 0;
  expectSameStreams(one, split, &compared, &streams);
  EXPECT_GT(compared, 5000u);
  std::printf("  split over two managers: compared %zu streams, %zu messages byte for byte\n", streams, compared);
  RecordProperty("split_streams", static_cast<int>(streams));
  RecordProperty("split_messages_compared", static_cast<int>(compared));
}
// ROMEO_SPLIT_MANAGERS=K (K > 2) only: four vehicles in one manager and over K managers, the same bytes.
TEST(Determinism, AFleetSplitOverKManagersPublishesTheSameStreams)
{
  const int k = splitManagers();
  ASSERT_GT(k, 2);
  Plan plan{ everyTopic(), true, 0.0 };
  plan.split = true;
  const Streams split = withoutPublishers(record(plan));
  const Streams one = withoutPublishers(record(Plan{ everyTopic(), true, 0.0 }));
  ASSERT_FALSE(one.empty());
  std::size_t streams = 0, compared = 0;
  expectSameStreams(one, split, &compared, &streams);
  EXPECT_GT(compared, 10000u);
  std::printf("  split over %d managers: compared %zu streams, %zu messages byte for byte\n", k, streams, compared);
}
}  // namespace

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  // The K-manager check is the benchmark's (scripts/scale_benchmark --identity K), the others the suite's.
  ::testing::GTEST_FLAG(filter) = splitManagers() > 2 ? "*SplitOverKManagers*" : "-*SplitOverKManagers*";
  ros::init(argc, argv, "test_determinism");
  return RUN_ALL_TESTS();
}
