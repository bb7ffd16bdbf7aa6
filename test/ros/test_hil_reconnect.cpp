// Over ROS, hil.launch (hil_reconnect.test): each emulator's line is unplugged and plugged in again
// through its ~connected service, as a cable would be. The driver's topic stops, the driver logs an
// ERROR naming the port (the hang-up, then the failed reopening with its back-off), the manager and the
// other devices carry on, and once the line is back the driver reconnects, configures the device again
// (the SICK start-up finds the sensor still at 38400) and publishes again.
#include <rosgraph_msgs/Log.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/LaserScan.h>
#include <std_srvs/SetBool.h>

#include <gtest/gtest.h>

#include "romeo/DcxState.h"
#include "test_helpers.h"

using romeo_test::Recorder;
using romeo_test::waitFor;

namespace
{

class HilReconnect : public ::testing::Test
{
protected:
  /// Any ERROR from `node` on /rosout whose text has every one of `parts`.
  bool logged(const std::string& node, std::initializer_list<std::string> parts)
  {
    for (const auto& m : log_.msgs())
    {
      if (m->level != rosgraph_msgs::Log::ERROR || m->msg.find("[" + node + "]") == std::string::npos)
        continue;
      bool all = true;
      for (const std::string& p : parts)
        all = all && m->msg.find(p) != std::string::npos;
      if (all)
        return true;
    }
    return false;
  }
  bool plug(const std::string& emulator, bool connected)
  {
    std_srvs::SetBool srv;
    srv.request.data = connected;
    return ros::service::call("/romeo24/" + emulator + "/connected", srv) && srv.response.success;
  }

  /// Unplugs and plugs back one device; `received` counts its topic's messages.
  template <typename Msg>
  void unplugAndPlug(const std::string& device, Recorder<Msg>& topic)
  {
    const std::string emulator = device + "_emulator", driver = "/romeo24/" + device + "_driver";
    const std::string port = "port '/tmp/romeo24_" + device + "'";
    ASSERT_TRUE(waitFor([&] { return topic.msgs().size() > 5; }, 40.0)) << device << " never came up";
    ASSERT_TRUE(plug(emulator, false));
    // It stops: nothing for a whole second.
    ASSERT_TRUE(waitFor(
        [&] {
          topic.clear();
          romeo_test::spinFor(1.0);
          return topic.empty();
        },
        10.0))
        << device << " kept publishing with its line unplugged";
    EXPECT_TRUE(waitFor([&] { return logged(driver, { port, "hang-up", "retrying in" }); }, 5.0))
        << "no ERROR naming the lost port";
    EXPECT_TRUE(waitFor([&] { return logged(driver, { port, "cannot open", "retrying in" }); }, 5.0))
        << "no ERROR on the failed reopening";
    // The rest of the vehicle carries on meanwhile.
    dcx_.clear();
    EXPECT_TRUE(waitFor([&] { return dcx_.msgs().size() > 10; }, 5.0));

    ASSERT_TRUE(plug(emulator, true));
    // Back-off is capped at retry_max (5 s); the SICK start-up adds a second at most.
    EXPECT_TRUE(waitFor([&] { return topic.msgs().size() > 5; }, 15.0)) << device << " did not resume";
  }

  ros::NodeHandle nh_{ "romeo24" };
  Recorder<rosgraph_msgs::Log> log_{ nh_, "/rosout" };
  Recorder<romeo::DcxState> dcx_{ nh_, "dcx" };
  Recorder<sensor_msgs::Imu> gyro_{ nh_, "gyro" };
  Recorder<sensor_msgs::LaserScan> scan_{ nh_, "scan" };
};

TEST_F(HilReconnect, GyroLineUnpluggedAndBack)
{
  unplugAndPlug("gyro", gyro_);
}

TEST_F(HilReconnect, LaserLineUnpluggedAndBack)
{
  unplugAndPlug("laser", scan_);
}

}  // namespace

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_hil_reconnect");
  return RUN_ALL_TESTS();
}
