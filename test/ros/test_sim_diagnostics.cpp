// Over ROS, sim.launch (sim_diagnostics.test): each simulator reports its publishing rate against the
// configured one, with the simulated sensor's frame as hardware_id, once per diagnostic_period; the laser,
// cast only for a subscriber, is OK "nothing cast" without one and at its rate with one; the motion
// simulator's real-time factor is about 1 on its ROS timer and its watchdog holds, releases on commands
// and holds again after cmd_timeout; the odometry reports its rate and heading source; a nodelet with
// diagnostic_period 0 (the sonar here) publishes no status at all.
#include <algorithm>

#include <diagnostic_msgs/DiagnosticStatus.h>
#include <sensor_msgs/LaserScan.h>

#include <gtest/gtest.h>

#include "diagnostic_board.h"
#include "romeo/DriveCommand.h"
#include "test_helpers.h"

using romeo_test::waitFor;
using Level = diagnostic_msgs::DiagnosticStatus;

namespace
{

const std::string kNs = "romeo26";

class SimDiagnostics : public ::testing::Test
{
protected:
  ros::NodeHandle nh_{ kNs };
  romeo_test::DiagnosticBoard board_{ nh_ };
};

TEST_F(SimDiagnostics, RatesWatchdogAndRealTimeFactor)
{
  const std::string gps = kNs + "/gps_simulator: gps/fix rate", gyro = kNs + "/gyro_simulator: gyro rate";
  const std::string scan = kNs + "/laser: scan rate", motion = kNs + "/motion: simulation";
  const std::string odom = kNs + "/odometry: odom rate", heading = kNs + "/odometry: odometry";
  // A status with its fields, not diagnostic_updater's first "Node starting up" (OK, and nothing else).
  auto reported = [&](const std::string& name) {
    return board_.is(name, Level::OK) && !board_.get(name).hardware_id.empty() && !board_.get(name).values.empty();
  };
  ASSERT_TRUE(waitFor(
      [&] {
        return reported(gps) && reported(gyro) && reported(odom) && reported(heading) && board_.has(scan) &&
               board_.has(motion);
      },
      40.0))
      << board_.dump(kNs);
  EXPECT_EQ(board_.get(gps).hardware_id, kNs + "/gps_link (simulated)");
  EXPECT_EQ(board_.value(gps, "Target frequency (Hz)"), "5.000000");
  EXPECT_EQ(board_.get(gyro).hardware_id, kNs + "/gyro_link (simulated)");
  EXPECT_EQ(board_.value(gyro, "Target frequency (Hz)"), "50.000000");
  EXPECT_EQ(board_.value(odom, "Target frequency (Hz)"), "20.000000");
  EXPECT_EQ(board_.get(heading).message, "heading from the gyro");
  EXPECT_EQ(board_.get(motion).hardware_id, kNs + "/base_link (simulated)");
  // Measured rates: within the ±10 % the status allows.
  const double fix_hz = std::stod(board_.value(gps, "Actual frequency (Hz)"));
  EXPECT_NEAR(fix_hz, 5.0, 0.5);

  // Nobody subscribes to scan: nothing is cast, and that is not a fault.
  EXPECT_TRUE(waitFor([&] { return board_.is(scan, Level::OK, "no subscriber: nothing cast"); }, 5.0))
      << board_.dump(kNs);
  {
    romeo_test::Recorder<sensor_msgs::LaserScan> scans(nh_, "scan");
    EXPECT_TRUE(waitFor([&] { return board_.is(scan, Level::OK, "Desired frequency met"); }, 15.0))
        << board_.dump(kNs);
    EXPECT_FALSE(scans.empty());
  }

  // Once per diagnostic_period (1 s), on wall time.
  const std::vector<double> t = board_.arrivals(gps);
  ASSERT_GE(t.size(), 5u);
  for (std::size_t i = t.size() - 4; i < t.size(); ++i)
    EXPECT_NEAR(t[i] - t[i - 1], 1.0, 0.35);

  // The real-time factor on the ROS timer, and the watchdog both ways.
  ASSERT_TRUE(waitFor([&] { return board_.value(motion, "real-time factor").find("n/a") == std::string::npos &&
                                   !board_.value(motion, "real-time factor").empty(); }, 5.0));
  const double rtf = std::stod(board_.value(motion, "real-time factor"));
  EXPECT_GT(rtf, 0.8);
  EXPECT_LT(rtf, 1.2);
  EXPECT_TRUE(board_.is(motion, Level::OK, "watchdog holding")) << board_.dump(kNs);
  EXPECT_EQ(board_.value(motion, "clock"), "ROS timer");
  EXPECT_EQ(board_.value(motion, "expected step rate (Hz)"), "100.0");
  ros::Publisher cmd = nh_.advertise<romeo::DriveCommand>("cmd", 10);
  ros::WallTimer drive = nh_.createWallTimer(ros::WallDuration(0.1), [&](const ros::WallTimerEvent&) {
    romeo::DriveCommand m;
    m.speed = 1.0;
    cmd.publish(m);
  });
  auto speed = [&] {
    const std::string v = board_.value(motion, "speed (m/s)");
    return v.empty() ? -1.0 : std::stod(v);
  };
  EXPECT_TRUE(waitFor([&] { return board_.is(motion, Level::OK, "watchdog released") && speed() > 0.1; }, 10.0))
      << board_.dump(kNs);
  drive.stop();
  EXPECT_TRUE(waitFor([&] { return board_.is(motion, Level::OK, "watchdog holding"); }, 10.0)) << board_.dump(kNs);

  // diagnostic_period 0: the sonar simulator runs (its topics publish) but reports nothing.
  EXPECT_TRUE(board_.names(kNs + "/sonar:").empty()) << board_.dump(kNs + "/sonar");
}

}  // namespace

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_sim_diagnostics");
  return RUN_ALL_TESTS();
}
