// Over ROS (sensor_restart.test): the GPS and gyro simulators fed a scripted ground_truth. A non-finite
// message is skipped; when time goes back (a restarted simulation) both models restart from their
// configuration, so the second run, driven exactly like the first, replays the first run's output (same
// seed, same output), outages counted from the new start included; nothing non-finite is published.
#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "sensor_test_helpers.h"
#include "test_helpers.h"

using romeo_test::allFinite;
using romeo_test::Recorder;
using romeo_test::waitFor;
using sensor_msgs::NavSatStatus;

namespace
{

constexpr int kSteps = 250;  // 2.5 s of 0.01 s physics steps per run
constexpr int kNanStep = 50;

// The truth of step k of a run starting at start_s: eastward at 1 m/s, turning at 0.1 rad/s.
nav_msgs::Odometry::Ptr truthAt(int start_s, int k)
{
  nav_msgs::Odometry::Ptr m(new nav_msgs::Odometry);
  m->header.stamp = ros::Time(start_s + k / 100, (k % 100) * 10000000);
  m->header.frame_id = "map";
  m->child_frame_id = "romeo12/base_link";
  m->pose.pose.position.x = k == kNanStep ? std::numeric_limits<double>::quiet_NaN() : 0.01 * k;
  m->pose.pose.orientation.w = 1.0;
  m->twist.twist.linear.x = 1.0;
  m->twist.twist.angular.z = 0.1;
  return m;
}

// Messages of one topic whose stamps fall in [from, from + span) s.
template <typename Msg>
std::vector<typename Msg::ConstPtr> inRun(const Recorder<Msg>& r, double from, double span)
{
  std::vector<typename Msg::ConstPtr> out;
  for (const auto& m : r.msgs())
    if (m->header.stamp.toSec() >= from - 1e-6 && m->header.stamp.toSec() < from + span - 1e-6)
      out.push_back(m);
  return out;
}

TEST(SensorRestart, NanIsSkippedAndTimeGoingBackRestartsTheModels)
{
  ros::NodeHandle nh("romeo12");
  Recorder<sensor_msgs::NavSatFix> fix(nh, "gps/fix");
  Recorder<sensor_msgs::Imu> gyro(nh, "gyro");
  ros::Publisher truth = nh.advertise<nav_msgs::Odometry>("ground_truth", 100);
  // Connected both ways before the first message. The nodelets share the manager's one ground_truth
  // connection, and each subscribes right after it advertises its output.
  ASSERT_TRUE(waitFor(
      [&] { return truth.getNumSubscribers() >= 1 && fix.publishers() >= 1 && gyro.publishers() >= 1; }, 20.0));

  // Run 1 from t = 1000 s, then run 2 from t = 500 s: time goes back by 500 s.
  int run = 0, k = 0;
  ros::WallTimer pub = nh.createWallTimer(ros::WallDuration(0.005), [&](const ros::WallTimerEvent&) {
    if (run >= 2)
      return;
    truth.publish(truthAt(run == 0 ? 1000 : 500, k));
    if (++k == kSteps)
    {
      k = 0;
      ++run;
    }
  });
  const double span = (kSteps - 1) * 0.01 - 0.1;  // what a run releases, given the 0.1 s latency
  ASSERT_TRUE(waitFor([&] { return run >= 2 && inRun(fix, 500.0, span).size() >= 11; }, 20.0));
  ASSERT_TRUE(waitFor([&] { return inRun(gyro, 500.0, 2.49).size() >= 125; }, 5.0));

  const auto fix1 = inRun(fix, 1000.0, span), fix2 = inRun(fix, 500.0, span);
  const auto gyro1 = inRun(gyro, 1000.0, 2.49), gyro2 = inRun(gyro, 500.0, 2.49);
  ASSERT_EQ(fix1.size(), 12u);  // epochs 0, 0.2, ..., 2.2 s of each run
  ASSERT_EQ(fix2.size(), fix1.size());
  ASSERT_EQ(gyro1.size(), 125u);  // epochs 0, 0.02, ..., 2.48 s
  ASSERT_EQ(gyro2.size(), gyro1.size());
  EXPECT_EQ(fix.msgs().size(), fix1.size() + fix2.size());  // nothing else, nothing twice

  for (std::size_t i = 0; i < fix1.size(); ++i)
  {
    ASSERT_TRUE(allFinite(*fix1[i]) && allFinite(*fix2[i])) << i;
    EXPECT_NEAR((fix2[i]->header.stamp - fix1[i]->header.stamp).toSec(), -500.0, 1e-6);
    // The outage [0.5, 1.0) s counts from each run's start: epochs 0.6 and 0.8 s.
    const bool out = i == 3 || i == 4;
    EXPECT_EQ(fix1[i]->status.status, out ? NavSatStatus::STATUS_NO_FIX : NavSatStatus::STATUS_GBAS_FIX) << i;
    EXPECT_EQ(fix2[i]->status.status, fix1[i]->status.status) << i;
    // Same seed, same truth relative to the start: the same fix (the noise is metres, the match 1e-9 deg).
    EXPECT_NEAR(fix2[i]->latitude, fix1[i]->latitude, 1e-9) << i;
    EXPECT_NEAR(fix2[i]->longitude, fix1[i]->longitude, 1e-9) << i;
    EXPECT_NEAR(fix2[i]->altitude, fix1[i]->altitude, 1e-6) << i;
  }
  for (std::size_t i = 0; i < gyro1.size(); ++i)
  {
    ASSERT_TRUE(allFinite(*gyro1[i]) && allFinite(*gyro2[i])) << i;
    EXPECT_NEAR(gyro2[i]->angular_velocity.z, gyro1[i]->angular_velocity.z, 1e-12) << i;
    EXPECT_NEAR(gyro1[i]->angular_velocity.z, 0.1, 2e-3) << i;
  }
  // And the noise is really there: consecutive samples differ.
  EXPECT_NE(gyro1[1]->angular_velocity.z, gyro1[2]->angular_velocity.z);
}

}  // namespace

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_sensor_restart");
  return RUN_ALL_TESTS();
}
