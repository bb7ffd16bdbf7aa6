// Over ROS, hw.launch with every port missing (hw_missing_port.test): each driver logs a clear ERROR
// naming its port and the back-off, keeps retrying, and stays loaded; the manager survives. Then the
// test plugs in a DSP-3000 gyro of its own (an EmulatedPort at the gyro's port path): the driver
// opens it, puts it in rate mode (RRR) and publishes its readings on gyro.
#include <unistd.h>

#include <mutex>
#include <string>

#include <nodelet/NodeletList.h>
#include <rosgraph_msgs/Log.h>
#include <sensor_msgs/Imu.h>

#include <gtest/gtest.h>

#include "romeo/core/devices/dsp3000/dsp3000.h"
#include "romeo/core/serial/emulated_port.h"
#include "test_helpers.h"

using romeo_test::Recorder;
using romeo_test::waitFor;

namespace
{

bool loggedError(const Recorder<rosgraph_msgs::Log>& log, const std::string& text)
{
  for (const auto& m : log.msgs())
    if (m->level == rosgraph_msgs::Log::ERROR && m->msg.find(text) != std::string::npos)
      return true;
  return false;
}

TEST(HwMissingPort, ClearErrorsRetriesAndALateDevice)
{
  ros::NodeHandle nh("romeo25");
  Recorder<rosgraph_msgs::Log> log(nh, "/rosout");
  Recorder<sensor_msgs::Imu> gyro(nh, "gyro");
  for (const char* d : { "dcx", "gps", "gyro", "laser", "sonar" })
    ASSERT_NE(access((std::string("/tmp/romeo25_missing_") + d).c_str(), F_OK), 0) << "a stale " << d << " port";

  for (const char* d : { "dcx", "gps", "gyro", "laser", "sonar" })
  {
    const std::string e = std::string("[/romeo25/") + d + "_driver] port '/tmp/romeo25_missing_" + d +
                          "': cannot open (No such file or directory); retrying in ";
    EXPECT_TRUE(waitFor([&] { return loggedError(log, e); }, 30.0)) << "no clear error from the " << d << " driver";
  }
  // The manager is alive and every driver is still loaded (retrying, not refused).
  nodelet::NodeletList list;
  ASSERT_TRUE(ros::service::waitForService("/romeo25/manager/list", ros::Duration(10.0)));
  ASSERT_TRUE(ros::service::call("/romeo25/manager/list", list));
  for (const char* n : { "dcx_driver", "gps_driver", "gyro_driver", "laser_driver", "sonar_driver", "odometry" })
    EXPECT_NE(std::find(list.response.nodelets.begin(), list.response.nodelets.end(), std::string("/romeo25/") + n),
              list.response.nodelets.end())
        << n << " is not loaded";
  EXPECT_TRUE(gyro.empty());

  // Plug a gyro in: the port appears, the driver's next retry (back-off at most 5 s) opens it.
  std::mutex mutex;
  std::string commands;
  romeo::EmulatedPortConfig config;
  config.port = "/tmp/romeo25_missing_gyro";
  config.baud = 38400;
  romeo::EmulatedPort device(config, [&](const char* d, std::size_t n) {
    std::lock_guard<std::mutex> lock(mutex);
    commands.append(d, n);
  });
  device.open();
  // 1 deg/s, 50 lines a second, while the test waits.
  ros::WallTimer lines = nh.createWallTimer(ros::WallDuration(0.02), [&](const ros::WallTimerEvent&) {
    device.send(romeo::dsp3000::encodeLine(1.0, true));
  });
  EXPECT_TRUE(waitFor([&] { return gyro.msgs().size() > 10; }, 15.0)) << "the plugged-in gyro is not published";
  {
    std::lock_guard<std::mutex> lock(mutex);
    EXPECT_NE(commands.find("RRR"), std::string::npos) << "the driver did not set rate mode";
  }
  ASSERT_FALSE(gyro.empty());
  EXPECT_NEAR(gyro.last().angular_velocity.z, M_PI / 180.0, 1e-6);
  EXPECT_EQ(gyro.last().header.frame_id, "romeo25/gyro_link");
  lines.stop();
}

}  // namespace

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_hw_missing_port");
  return RUN_ALL_TESTS();
}
