// Over ROS (run_control*.test): the clock's pause, step and resume services hold and move every stream of
// the simulation, in one manager and in a split fleet. Every topic on the master (but /rosout) is counted:
// while held no count changes and /clock stays; `step N` brings exactly N more ground_truth messages per
// vehicle, stamped one step apart up to the time it answers; resume runs on, at the real-time factor
// from the release (a held clock does not catch up the wall time it was held for).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/LaserScan.h>
#include <sensor_msgs/NavSatFix.h>
#include <std_srvs/Trigger.h>
#include <topic_tools/shape_shifter.h>

#include "romeo/StepSimulation.h"
#include "test_helpers.h"

using romeo_test::Recorder;
using romeo_test::spinFor;
using romeo_test::waitFor;

namespace
{
constexpr double kStep = 0.01;   // s, the clock's step
constexpr double kStart = 1.0;   // s, its start_time

/// The clock's time of tick k, computed as the clock computes it (so that it equals the stamps exactly).
ros::Time tickTime(std::int64_t k)
{
  return ros::Time(kStart) + ros::Duration(kStep * k);
}

std::int64_t tickOf(const ros::Time& t)
{
  return std::llround((t.toSec() - kStart) / kStep);
}

/// Counts the messages of every topic on the master but those on wall time by design: the log, the
/// components' health (/diagnostics, on the steady clock: docs/diagnostics.md) and the nodelet bonds'
/// heartbeats.
bool onWallTime(const std::string& topic)
{
  const std::string bond = "/bond";
  return topic == "/rosout" || topic == "/rosout_agg" || topic == "/diagnostics" ||
         (topic.size() > bond.size() && topic.compare(topic.size() - bond.size(), bond.size(), bond) == 0);
}

class AllTopics
{
public:
  explicit AllTopics(ros::NodeHandle& nh)
  {
    ros::master::V_TopicInfo topics;
    ros::master::getTopics(topics);
    for (const auto& t : topics)
    {
      if (onWallTime(t.name))
        continue;
      const std::string name = t.name;
      counts_[name] = 0;
      subs_.push_back(nh.subscribe<topic_tools::ShapeShifter>(name, 1000, [this, name](const topic_tools::ShapeShifter::ConstPtr&) {
        ++counts_[name];
        last_ = ros::WallTime::now();
      }));
    }
  }
  const std::map<std::string, std::size_t>& counts() const { return counts_; }
  /// The topics whose subscriber is linked to fewer publishers than the master lists ("" when none): a
  /// latched message (/tf_static) comes when its link does, and a late link would look like a publish.
  std::string unlinked() const
  {
    const auto publishers = romeo_test::masterNodeCounts(0);
    std::string s;
    for (const auto& sub : subs_)
    {
      const auto it = publishers.find(sub.getTopic());
      if (it != publishers.end() && sub.getNumPublishers() < it->second)
        s += " " + sub.getTopic();
    }
    return s;
  }
  /// Wall s since the last message on any topic.
  double quietFor() const { return (ros::WallTime::now() - last_).toSec(); }
  std::size_t size() const { return subs_.size(); }

private:
  std::vector<ros::Subscriber> subs_;
  std::map<std::string, std::size_t> counts_;
  ros::WallTime last_ = ros::WallTime::now();
};

std::string changed(const std::map<std::string, std::size_t>& before, const std::map<std::string, std::size_t>& after)
{
  std::string s;
  for (const auto& kv : after)
    if (before.at(kv.first) != kv.second)
      s += " " + kv.first + " (" + std::to_string(kv.second - before.at(kv.first)) + " more)";
  return s;
}

template <typename Msg>
bool hasStamp(const Recorder<Msg>& r, const ros::Time& t)
{
  for (const auto& m : r.msgs())
    if (m->header.stamp == t)
      return true;
  return false;
}

class RunControlTest : public testing::Test
{
protected:
  void SetUp() override
  {
    ros::NodeHandle pnh("~");
    pnh.getParam("clock", clock_);
    pnh.getParam("vehicles", vehicles_);
    pnh.getParam("real_time_factor", factor_);
    pnh.getParam("clock_exact", clock_exact_);
    ASSERT_FALSE(vehicles_.empty());
    for (const std::string& v : vehicles_)
    {
      ros::NodeHandle vnh(v);
      truth_.emplace_back(new Recorder<nav_msgs::Odometry>(vnh, "ground_truth"));
    }
    clock_rec_.reset(new Recorder<rosgraph_msgs::Clock>(nh_, "/clock"));
    scan_.reset(new Recorder<sensor_msgs::LaserScan>(nh_, vehicles_.front() + "/scan"));
    fix_.reset(new Recorder<sensor_msgs::NavSatFix>(nh_, vehicles_.front() + "/gps/fix"));
    gyro_.reset(new Recorder<sensor_msgs::Imu>(nh_, vehicles_.front() + "/gyro"));
  }

  /// Held at `at`: every vehicle's last ground_truth is stamped `at`, and once what was on its way has
  /// arrived, nothing on any topic moves over a second of wall time.
  void expectHeld(AllTopics& all, const ros::Time& at)
  {
    for (std::size_t i = 0; i < truth_.size(); ++i)
    {
      EXPECT_TRUE(waitFor([&] { return hasStamp(*truth_[i], at); }, 10.0)) << vehicles_[i] << ": no ground_truth at " << at;
      EXPECT_EQ(truth_[i]->last().header.stamp, at) << vehicles_[i];
    }
    const auto early = all.counts();
    if (!waitFor([&] { return all.quietFor() > 0.5; }, 10.0))
      FAIL() << "streams still publishing 10 s after the hold at " << at << ":" << changed(early, all.counts());
    auto before = all.counts();
    const std::size_t clocks = clock_rec_->msgs().size();
    spinFor(1.0);
    // /clock is latched and its publisher queues 10 messages per link: this node, which reads every topic,
    // can get the held time's /clock after the quiet half second (seen 3 times in 90 runs on a loaded
    // machine, never another time). What must not happen while held is time moving: /clock is checked on
    // its values, every other topic on its count.
    for (std::size_t i = clocks; i < clock_rec_->msgs().size(); ++i)
      EXPECT_EQ(clock_rec_->msgs()[i]->clock, at) << "/clock moved while held";
    auto after = all.counts();
    before.erase("/clock");
    after.erase("/clock");
    EXPECT_EQ(changed(before, after), "") << "published while held at " << at;
    for (std::size_t i = 0; i < truth_.size(); ++i)
      EXPECT_EQ(truth_[i]->last().header.stamp, at) << vehicles_[i];
    if (clock_exact_)
      EXPECT_EQ(clock_rec_->last().clock, at) << "/clock";
    EXPECT_LE(scan_->last().header.stamp, at) << vehicles_.front() << "/scan";
  }

  ros::NodeHandle nh_;
  std::string clock_ = "/sim_clock";
  std::vector<std::string> vehicles_;
  double factor_ = 0.0;
  bool clock_exact_ = true;
  std::vector<std::unique_ptr<Recorder<nav_msgs::Odometry>>> truth_;
  std::unique_ptr<Recorder<rosgraph_msgs::Clock>> clock_rec_;
  std::unique_ptr<Recorder<sensor_msgs::LaserScan>> scan_;
  std::unique_ptr<Recorder<sensor_msgs::NavSatFix>> fix_;
  std::unique_ptr<Recorder<sensor_msgs::Imu>> gyro_;
};

TEST_F(RunControlTest, PauseHoldsEveryStreamStepAdvancesExactlyResumeRunsOn)
{
  ASSERT_TRUE(ros::service::waitForService(clock_ + "/pause", 60000));
  ASSERT_TRUE(ros::service::waitForService(clock_ + "/step", 10000));
  ASSERT_TRUE(waitFor([&] {
    for (const auto& t : truth_)
      if (t->empty() || t->last().header.stamp.toSec() < 3.0)
        return false;
    return true;
  }, 60.0));
  // Flat out, a hold comes a fraction of a wall second after time starts: a link that takes longer (the
  // subscriber asks the publisher for it over XML-RPC) would leave this node without the topic's messages
  // or bring a latched one while held. The checks start once every link is up and has brought messages.
  ASSERT_TRUE(waitFor([&] { return !scan_->empty() && !fix_->empty() && !gyro_->empty(); }, 60.0))
      << "scan " << scan_->msgs().size() << ", gps/fix " << fix_->msgs().size() << ", gyro " << gyro_->msgs().size();
  AllTopics all(nh_);
  ASSERT_GT(all.size(), 10u);
  ASSERT_TRUE(waitFor([&] { return all.unlinked().empty(); }, 30.0)) << "not linked to every publisher of:" << all.unlinked();
  const double linked = truth_[0]->last().header.stamp.toSec();
  ASSERT_TRUE(waitFor([&] { return truth_[0]->last().header.stamp.toSec() > std::max(4.0, linked + 1.0); }, 30.0));

  // Pause: answers where it holds; step 0 answers the same time exactly.
  std_srvs::Trigger pause;
  ASSERT_TRUE(ros::service::call(clock_ + "/pause", pause));
  ASSERT_TRUE(pause.response.success) << pause.response.message;
  romeo::StepSimulation zero;
  ASSERT_TRUE(ros::service::call(clock_ + "/step", zero));
  ASSERT_TRUE(zero.response.success) << zero.response.message;
  const ros::Time held = zero.response.held_at;
  EXPECT_EQ(zero.response.started_at, held);
  EXPECT_NE(pause.response.message.find("held at " + std::to_string(held.toSec()).substr(0, 6)), std::string::npos)
      << pause.response.message << " vs " << held;
  expectHeld(all, held);

  // Step N: exactly N more ground_truth messages per vehicle, one step apart, the last at the answer's time.
  // N ends the steps on a time the laser (10 Hz), the GPS (5 Hz) and the gyro (50 Hz) sample at (multiples
  // of their periods): their messages of that time are out when the step answers, not at the next release.
  const std::int64_t kSteps = 37 + (20 - (tickOf(held) + 37) % 20) % 20;
  std::vector<std::size_t> before;
  for (const auto& t : truth_)
    before.push_back(t->msgs().size());
  romeo::StepSimulation step;
  step.request.steps = kSteps;
  ASSERT_TRUE(ros::service::call(clock_ + "/step", step));
  ASSERT_TRUE(step.response.success) << step.response.message;
  EXPECT_EQ(step.response.started_at, held);
  EXPECT_EQ(step.response.held_at, tickTime(tickOf(held) + kSteps));
  EXPECT_EQ(step.response.message.rfind("held at " + std::to_string(step.response.held_at.toSec()).substr(0, 6), 0), 0u)
      << step.response.message;
  expectHeld(all, step.response.held_at);
  EXPECT_TRUE(hasStamp(*scan_, step.response.held_at)) << "no scan of " << step.response.held_at;
  // A fix valid at t goes out at t + latency_s (0.1 s, config/gps.yaml): the last one out is that of 0.2 s before.
  EXPECT_EQ(fix_->last().header.stamp, step.response.held_at - ros::Duration(0.2)) << "gps/fix";
  EXPECT_TRUE(hasStamp(*gyro_, step.response.held_at)) << "no gyro of " << step.response.held_at;
  for (std::size_t v = 0; v < truth_.size(); ++v)
  {
    const auto& m = truth_[v]->msgs();
    ASSERT_EQ(m.size() - before[v], static_cast<std::size_t>(kSteps)) << vehicles_[v];
    for (std::int64_t i = 0; i < kSteps; ++i)
    {
      const auto& msg = *m[before[v] + i];
      EXPECT_EQ(msg.header.stamp, tickTime(tickOf(held) + 1 + i)) << vehicles_[v] << " message " << i;
      EXPECT_EQ(msg.header.seq, m[before[v] - 1]->header.seq + 1 + i) << vehicles_[v] << " message " << i;
    }
  }

  // Resume: time runs on, paced from the release at the real-time factor.
  const ros::Time from = step.response.held_at;
  std_srvs::Trigger resume;
  const ros::WallTime w0 = ros::WallTime::now();
  ASSERT_TRUE(ros::service::call(clock_ + "/resume", resume));
  ASSERT_TRUE(resume.response.success) << resume.response.message;
  EXPECT_EQ(resume.response.message.rfind("resumed from " + std::to_string(from.toSec()).substr(0, 6), 0), 0u)
      << resume.response.message;
  ASSERT_TRUE(waitFor([&] { return truth_[0]->last().header.stamp > from + ros::Duration(1.0); }, 30.0));
  const double wall = (ros::WallTime::now() - w0).toSec();
  const double sim = (truth_[0]->last().header.stamp - from).toSec();
  RecordProperty("resume_sim_s", std::to_string(sim));
  RecordProperty("resume_wall_s", std::to_string(wall));
  if (factor_ > 0.0)
    EXPECT_LE(sim, factor_ * wall + 0.1) << "ran faster than real_time_factor after the hold (caught up its wall time?)";
  for (std::size_t v = 1; v < truth_.size(); ++v)
    EXPECT_TRUE(waitFor([&] { return truth_[v]->last().header.stamp > from + ros::Duration(1.0); }, 30.0)) << vehicles_[v];
  // A resume of a running clock is harmless.
  ASSERT_TRUE(ros::service::call(clock_ + "/resume", resume));
  EXPECT_TRUE(resume.response.success);
  EXPECT_EQ(resume.response.message, "already running");
}
}  // namespace

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_run_control");
  return RUN_ALL_TESTS();
}
