// Over ROS, hil.launch with gyro_driver:=false (mrpt_gyro.test): a DSP-3000 driver not written here,
// MRPT 2.5.8's mrpt::hwdrivers::CGyroKVHDSP3000 (Debian's libmrpt-hwdrivers-dev), opens the emulated
// gyro line instead of our Dsp3000GyroDriver (it sends "R\n\0", or "P\n\0" and "Z\n\0" in its
// integrated mode) while the car turns: the car is commanded on cmd, which goes through our DcxDriver,
// the DCX line and its emulator to the physics. MRPT's yaw rate must match ground_truth's within
// 0.01 rad/s; in integrated mode its angle, zeroed by its own Z, must start near zero and grow at the
// true rate.
#include <cmath>
#include <functional>
#include <memory>
#include <utility>
#include <vector>
#include <sys/stat.h>

#include <gtest/gtest.h>
#include <mrpt/config/CConfigFileMemory.h>
#include <mrpt/hwdrivers/CGyroKVHDSP3000.h>
#include <mrpt/obs/CObservationIMU.h>

#include "romeo/DriveCommand.h"
#include "test_helpers.h"

using romeo_test::masterPublisherCount;
using romeo_test::Recorder;
using romeo_test::waitFor;

namespace
{

constexpr double kSpeed = 1.5, kCurvature = 0.1;  // m/s, 1/m: a steady left turn at 0.15 rad/s
constexpr const char* kPort = "/tmp/romeo42_gyro";

bool exists(const char* path)
{
  struct stat st;
  return ::stat(path, &st) == 0;
}

double unwrap(double a)
{
  return std::atan2(std::sin(a), std::cos(a));
}

class MrptGyro : public ::testing::Test
{
protected:
  void SetUp() override
  {
    cmd_ = nh_.advertise<romeo::DriveCommand>("cmd", 10);
    ASSERT_TRUE(waitFor([&] { return !truth_.empty() && exists(kPort) && cmd_.getNumSubscribers() > 0; }, 30.0));
    // The heading before the first turn of this run (the emulator's integral starts with the run).
    static const double initial_yaw = romeo_test::yawOf(*truth_.msgs().front());
    initial_yaw_ = initial_yaw;
    EXPECT_EQ(masterPublisherCount("/romeo42/gyro"), 0u) << "our gyro driver must not be running";
    timer_ = nh_.createWallTimer(ros::WallDuration(0.1), [this](const ros::WallTimerEvent&) {
      romeo::DriveCommand c;
      c.speed = kSpeed;
      c.curvature = kCurvature;
      cmd_.publish(c);
    });
    // Steady turn: the true yaw rate near v * curvature for a while.
    ASSERT_TRUE(waitFor([&] { return std::fabs(truth_.last().twist.twist.angular.z - kSpeed * kCurvature) < 0.002; },
                        30.0))
        << "the car does not turn";
  }

  /// MRPT's driver configured from an ini section as its users configure it.
  static std::unique_ptr<mrpt::hwdrivers::CGyroKVHDSP3000> openGyro(const std::string& mode)
  {
    mrpt::config::CConfigFileMemory ini;
    ini.write("GYRO", "COM_port_LIN", kPort);
    ini.write("GYRO", "operatingMode", mode);
    auto gyro = std::make_unique<mrpt::hwdrivers::CGyroKVHDSP3000>();
    gyro->loadConfig(ini, "GYRO");
    gyro->initialize();  // opens the port at 38400 and sends its mode (and Z) commands
    return gyro;
  }

  /// Runs doProcess (one line each) until n IMU observations came, spinning ROS in between; each
  /// observation with the true yaw rate when it was read.
  std::vector<std::pair<mrpt::obs::CObservationIMU::Ptr, double>> read(mrpt::hwdrivers::CGyroKVHDSP3000& gyro,
                                                                       std::size_t n)
  {
    std::vector<std::pair<mrpt::obs::CObservationIMU::Ptr, double>> out;
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(20.0);
    while (out.size() < n && ros::WallTime::now() < end)
    {
      gyro.doProcess();
      ros::getGlobalCallbackQueue()->callAvailable();
      mrpt::hwdrivers::CGenericSensor::TListObservations obs;
      gyro.getObservations(obs);
      for (auto& o : obs)
        if (auto imu = std::dynamic_pointer_cast<mrpt::obs::CObservationIMU>(o.second))
          out.emplace_back(imu, truth_.last().twist.twist.angular.z);
    }
    return out;
  }

  ros::NodeHandle nh_{ "romeo42" };
  Recorder<nav_msgs::Odometry> truth_{ nh_, "ground_truth" };
  ros::Publisher cmd_;
  ros::WallTimer timer_;
  double initial_yaw_ = 0.0;
};

TEST_F(MrptGyro, RateModeReadsTheTrueYawRate)
{
  auto gyro = openGyro("rate");
  const auto obs = read(*gyro, 200);  // 4 s at 50 lines/s
  ASSERT_EQ(obs.size(), 200u);
  double max_error = 0.0, sum_error = 0.0;
  for (const auto& o : obs)
  {
    ASSERT_TRUE(o.first->has(mrpt::obs::IMU_YAW_VEL));
    const double e = std::fabs(o.first->get(mrpt::obs::IMU_YAW_VEL) - o.second);
    EXPECT_LE(e, 0.01) << "MRPT " << o.first->get(mrpt::obs::IMU_YAW_VEL) << " rad/s, true " << o.second;
    max_error = std::max(max_error, e);
    sum_error += e;
  }
  EXPECT_NEAR(obs.back().second, kSpeed * kCurvature, 0.002) << "still turning";
  std::printf("[ MEASURED ] MRPT CGyroKVHDSP3000, rate: %zu samples, mean |error| %.5f rad/s, max %.5f rad/s "
              "(true %.4f rad/s)\n",
              obs.size(), sum_error / obs.size(), max_error, obs.back().second);
}

TEST_F(MrptGyro, IntegratedModeZeroesAndIntegratesTheTrueRate)
{
  // Without a zero the integrated angle would hold the whole turn since the emulator came up.
  const double turned_before = unwrap(romeo_test::yawOf(truth_.last()) - initial_yaw_);
  ASSERT_GT(turned_before, 0.1);
  auto gyro = openGyro("integral");  // "P\n\0" then "Z\n\0"
  const auto obs = read(*gyro, 151);  // 3 s at 50 lines/s
  ASSERT_EQ(obs.size(), 151u);
  ASSERT_TRUE(obs.front().first->has(mrpt::obs::IMU_YAW));
  const double first = obs.front().first->get(mrpt::obs::IMU_YAW);
  EXPECT_GE(first, 0.0);
  EXPECT_LT(first, 0.05) << "zeroed by MRPT's Z (it had turned " << turned_before << " rad before)";
  // The angle grows by the true rate times the lines' spacing (config/gyro.yaml rate_hz: 50).
  const double rate = (obs.back().first->get(mrpt::obs::IMU_YAW) - first) / (150 * 0.02);
  double truth = 0.0;
  for (const auto& o : obs)
    truth += o.second / obs.size();
  EXPECT_NEAR(rate, truth, 0.01);
  std::printf("[ MEASURED ] MRPT CGyroKVHDSP3000, integral: first angle %.4f rad after the zero, rate from the "
              "angle %.5f rad/s, true mean %.5f rad/s\n",
              first, rate, truth);
}

}  // namespace

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_mrpt_gyro");
  return RUN_ALL_TESTS();
}
