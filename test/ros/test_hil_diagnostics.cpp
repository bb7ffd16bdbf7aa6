// Over ROS, hil.launch (hil_diagnostics.test): every driver's line, every emulator's line and the motion
// simulator report on /diagnostics under ROS names ("romeo25/gyro_driver: connection", hardware_id the
// port); a pseudo-terminal's modem lines are "n/a"; the DCX driver's watchdog holds until commands come
// (the simulator's never does here: the DCX emulator feeds it the driver's stop set-points); unplugging the gyro line turns its driver's connection ERROR (naming the port) and its
// rate status away from OK while the other lines stay OK and the emulator says "unplugged"; plugging it
// back in makes them OK again, with one reconnect and one loss counted.
#include <diagnostic_msgs/DiagnosticStatus.h>
#include <std_srvs/SetBool.h>

#include <gtest/gtest.h>

#include "diagnostic_board.h"
#include "romeo/DriveCommand.h"
#include "test_helpers.h"

using romeo_test::waitFor;
using Level = diagnostic_msgs::DiagnosticStatus;

namespace
{

const std::string kNs = "romeo25";
const char* const kDevices[] = { "dcx", "gps", "gyro", "laser" };
const std::map<std::string, std::string> kTopic = { { "dcx", "dcx" }, { "gps", "gps/fix" }, { "gyro", "gyro" },
                                                    { "laser", "scan" } };

std::string driver(const std::string& d, const std::string& task)
{
  return kNs + "/" + d + "_driver: " + task;
}

class HilDiagnostics : public ::testing::Test
{
protected:
  bool plug(const std::string& device, bool connected)
  {
    std_srvs::SetBool srv;
    srv.request.data = connected;
    return ros::service::call("/" + kNs + "/" + device + "_emulator/connected", srv) && srv.response.success;
  }

  ros::NodeHandle nh_{ kNs };
  romeo_test::DiagnosticBoard board_{ nh_ };
};

TEST_F(HilDiagnostics, LinesReportAndAnUnpluggedLineGoesToErrorAndBack)
{
  // Every line up: connection, data and rate OK, on each side of each line.
  const bool up = waitFor(
      [&] {
        for (const std::string d : kDevices)
          if (!board_.is(driver(d, "connection"), Level::OK) || !board_.is(driver(d, "data"), Level::OK) ||
              !board_.is(driver(d, kTopic.at(d) + " rate"), Level::OK) ||
              !board_.is(kNs + "/" + d + "_emulator: line", Level::OK))
            return false;
        return board_.has(kNs + "/motion: simulation") && board_.has(driver("dcx", "controller"));
      },
      60.0);
  ASSERT_TRUE(up) << board_.dump(kNs);
  for (const std::string d : kDevices)
  {
    const std::string port = "/tmp/" + kNs + "_" + d;
    const auto c = board_.get(driver(d, "connection"));
    EXPECT_EQ(c.hardware_id, port) << "the hardware id is the port";
    EXPECT_EQ(board_.get(kNs + "/" + d + "_emulator: line").hardware_id, port);
    EXPECT_EQ(board_.value(driver(d, "connection"), "modem lines"), "n/a") << "a pseudo-terminal has none";
    EXPECT_EQ(board_.value(driver(d, "connection"), "reconnects"), "0");
    EXPECT_EQ(board_.value(driver(d, "connection"), "capture"), "off");
    EXPECT_EQ(board_.value(driver(d, "connection"), "line"), "port '" + port + "'");
    EXPECT_NE(board_.value(driver(d, "connection"), "bytes read"), "0");
    EXPECT_EQ(board_.value(kNs + "/" + d + "_emulator: line", "host listening"), "True");
  }
  EXPECT_EQ(board_.value(driver("gyro", "gyro rate"), "Target frequency (Hz)"), "50.000000");
  EXPECT_EQ(board_.value(driver("dcx", "dcx rate"), "Target frequency (Hz)"), "20.000000");
  // The laser's rate is what the line carries at 38400 baud (a 361-value telegram is 0.19 s).
  EXPECT_NEAR(std::stod(board_.value(driver("laser", "scan rate"), "Target frequency (Hz)")), 5.25, 0.01);
  EXPECT_EQ(board_.value(driver("laser", "data"), "checksum errors"), "0") << "the baud search is not counted";

  // Parked: the driver's guard holds, and sends stop set-points, which keep the simulator's released.
  EXPECT_TRUE(waitFor([&] { return board_.value(kNs + "/motion: simulation", "real-time factor").find("n/a") ==
                                   std::string::npos; }, 5.0));
  const double rtf = std::stod(board_.value(kNs + "/motion: simulation", "real-time factor"));
  EXPECT_GT(rtf, 0.8);
  EXPECT_LT(rtf, 1.2);
  EXPECT_EQ(board_.value(kNs + "/motion: simulation", "clock"), "ROS timer");
  EXPECT_EQ(board_.value(kNs + "/motion: simulation", "watchdog").find("released"), 0u);
  EXPECT_TRUE(board_.is(driver("dcx", "controller"), Level::OK, "stopped: no command")) << board_.dump(kNs);
  EXPECT_EQ(board_.value(driver("dcx", "controller"), "command watchdog").find("holding"), 0u);
  ros::Publisher cmd = nh_.advertise<romeo::DriveCommand>("cmd", 10);
  ros::WallTimer drive = nh_.createWallTimer(ros::WallDuration(0.1), [&](const ros::WallTimerEvent&) {
    romeo::DriveCommand m;
    m.speed = 0.5;
    cmd.publish(m);
  });
  EXPECT_TRUE(waitFor(
      [&] {
        return board_.value(driver("dcx", "controller"), "command watchdog").find("released") == 0 &&
               board_.is(driver("dcx", "controller"), Level::OK, "driving on commands") &&
               std::stod(board_.value(kNs + "/motion: simulation", "speed (m/s)")) > 0.1;
      },
      10.0))
      << board_.dump(kNs);
  drive.stop();

  // Unplugged: the gyro driver's line is an ERROR naming the port, its rate is no longer OK, the
  // emulator says so; the other lines stay OK.
  ASSERT_TRUE(plug("gyro", false));
  EXPECT_TRUE(waitFor([&] { return board_.is(driver("gyro", "connection"), Level::ERROR, "port '/tmp/romeo25_gyro'"); },
                      10.0))
      << board_.dump(kNs);
  EXPECT_NE(board_.value(driver("gyro", "connection"), "state").find("retrying"), std::string::npos);
  EXPECT_TRUE(waitFor([&] { return board_.get(driver("gyro", "gyro rate")).level != Level::OK; }, 10.0));
  EXPECT_TRUE(waitFor([&] { return board_.is(kNs + "/gyro_emulator: line", Level::WARN, "unplugged"); }, 5.0))
      << board_.dump(kNs);
  EXPECT_TRUE(board_.is(driver("laser", "connection"), Level::OK));
  EXPECT_TRUE(board_.is(driver("dcx", "connection"), Level::OK));

  // Plugged in again: OK, one reconnect, one loss; the rate recovers once its window holds only samples.
  ASSERT_TRUE(plug("gyro", true));
  EXPECT_TRUE(waitFor([&] { return board_.is(driver("gyro", "connection"), Level::OK, "connected at 38400 baud"); },
                      15.0))
      << board_.dump(kNs);
  EXPECT_EQ(board_.value(driver("gyro", "connection"), "reconnects"), "1");
  EXPECT_EQ(board_.value(driver("gyro", "connection"), "losses"), "1");
  EXPECT_TRUE(waitFor([&] { return board_.is(driver("gyro", "gyro rate"), Level::OK); }, 15.0)) << board_.dump(kNs);
  EXPECT_TRUE(waitFor([&] { return board_.is(kNs + "/gyro_emulator: line", Level::OK); }, 5.0));
}

}  // namespace

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_hil_diagnostics");
  return RUN_ALL_TESTS();
}
