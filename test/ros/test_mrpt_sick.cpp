// Over ROS, hil.launch with laser_driver:=false (mrpt_sick.test): a SICK driver not written here,
// MRPT 2.5.8's mrpt::hwdrivers::CSickLaserSerial (Debian's libmrpt-hwdrivers-dev), opens the emulated
// LMS line instead of our SickLmsDriver, runs its own start-up (baud search from 38400 down to the
// power-up 9600, switch to 38400, installation mode, configuration block with its units, monitoring
// mode, 180 deg x 0.5 deg, continuous output) and reads 361-value scans of the library facade.
//
// Where the expected ranges come from: robot 41 stands still at (0, 15) facing +Y (orientation_deg 0);
// the laser is mounted 2.12 m ahead of base_link (urdf/romeo.urdf, read here from robot_description),
// so it sits at y = 17.12 m, 2.88 m from the facade's face at y = 20.0 m (maps/campus.yaml: a flat
// wall spanning x in [-10, 10]; nothing but ground in x in [-3.5, 3.5] before it). A beam at theta
// from the laser's forward axis meets that face at range (20.0 - y_laser) / cos(theta); for
// |theta| <= 45 deg the hit point stays within |x| <= 2.88 m, inside the clear corridor. MRPT's beam i
// of N is at -aperture/2 + i * aperture / (N - 1), counter-clockwise (rightToLeft).
// The laser model's noise is 1 cm (config/laser.yaml); the median error must stay within 3 cm.
// Every other beam is checked against the world as OctoMap's own OcTree::castRay sees it from the
// laser's pose (castRayReference, the caster's yardstick): the median error again within 3 cm, and in
// millimetres, where MRPT reads 15-bit ranges of the 32 m measuring mode it sets, the beams beyond the
// 8.18 m of the 13-bit field (the van at x ~ 12 m, the engineering building at x ~ -20 m) too.
#include <algorithm>
#include <cmath>
#include <sys/stat.h>
#include <vector>

#include <gtest/gtest.h>
#include <mrpt/hwdrivers/CSickLaserSerial.h>
#include <mrpt/obs/CObservation2DRangeScan.h>

#include "romeo/core/castray_reference.h"
#include "romeo/core/world.h"
#include "romeo/ros/urdf_mount.h"
#include "test_helpers.h"

using romeo_test::masterPublisherCount;
using romeo_test::Recorder;
using romeo_test::waitFor;

namespace
{

constexpr double kFacadeY = 20.0;            // m, maps/campus.yaml
constexpr double kMaxTheta = M_PI / 4.0;     // rad: beams that hit the facade inside the clear corridor
constexpr const char* kPort = "/tmp/romeo41_laser";
constexpr double kRangeMax = 30.0;           // m, config/laser.yaml
constexpr double kThirteenBits = 8.182;      // m, the largest range of the 8 m mode's 13-bit field in mm

bool exists(const char* path)
{
  struct stat st;
  return ::stat(path, &st) == 0;
}

double median(std::vector<double> e)
{
  if (e.empty())
    return INFINITY;
  std::nth_element(e.begin(), e.begin() + e.size() / 2, e.end());
  return e[e.size() / 2];
}

struct Errors
{
  std::size_t scans = 0;
  std::vector<double> facade;      ///< m, |error| of the beams on the facade (|theta| <= 45 deg)
  std::vector<double> world;       ///< m, |error| of every beam OctoMap sees a hit for
  std::vector<double> far;         ///< m, the subset beyond the 13-bit field's 8.182 m
  std::size_t validity_mismatch = 0;  ///< beams MRPT calls valid without a hit within 30 m, or the reverse
};

class MrptSick : public ::testing::Test
{
protected:
  void SetUp() override
  {
    ASSERT_TRUE(waitFor([&] { return !truth_.empty() && exists(kPort); }, 30.0)) << "no ground_truth or no " << kPort;
    // The third-party client has the line to itself: our driver is not running.
    EXPECT_EQ(masterPublisherCount("/romeo41/scan"), 0u);
    const Eigen::Isometry3d mount = romeo::readMount(nh_, "base_link", "laser_link");
    const nav_msgs::Odometry& t = truth_.last();
    const auto& p = t.pose.pose.position;
    const auto& q = t.pose.pose.orientation;
    Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
    base.translate(Eigen::Vector3d(p.x, p.y, p.z));
    base.rotate(Eigen::Quaterniond(q.w, q.x, q.y, q.z));
    laser_ = base * mount;
    yaw_ = romeo_test::yawOf(t);
    laser_y_ = laser_.translation().y();
    EXPECT_NEAR(yaw_, M_PI / 2.0, 1e-3);
    EXPECT_NEAR(laser_y_, 17.12, 0.01);
    std::string world;
    ASSERT_TRUE(nh_.getParam("laser_emulator/world", world));
    tree_ = romeo::loadOcTree(world);
  }

  /// OctoMap's range along beam theta (rad, counter-clockwise from the laser's forward axis).
  double worldRange(double theta) const
  {
    const Eigen::Vector3d dir = laser_.linear() * Eigen::Vector3d(std::cos(theta), std::sin(theta), 0.0);
    const romeo::ReferenceHit h =
        romeo::castRayReference(*tree_, romeo::makeReferenceRay(laser_.translation(), dir), kRangeMax);
    return h.hit ? h.range : INFINITY;
  }

  /// Starts MRPT's driver in the given units and reads `count` scans; fails on a hardware error.
  Errors readScans(bool millimetres, std::size_t count)
  {
    Errors out;
    mrpt::hwdrivers::CSickLaserSerial laser;
    laser.setSerialPort(kPort);
    laser.setBaudRate(38400);
    laser.setMillimeterMode(millimetres);
    laser.setScanFOV(180);
    laser.setScanResolution(50);
    try
    {
      laser.initialize();  // the whole start-up; throws if any step fails
    }
    catch (const std::exception& e)
    {
      ADD_FAILURE() << "CSickLaserSerial start-up failed: " << e.what();
      return out;
    }
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(30.0);
    while (out.scans < count && ros::WallTime::now() < end)
    {
      bool have = false, hw_error = false;
      mrpt::obs::CObservation2DRangeScan obs;
      laser.doProcessSimple(have, obs, hw_error);
      if (hw_error)
      {
        ADD_FAILURE() << "CSickLaserSerial reports a hardware error after " << out.scans << " scans";
        return out;
      }
      if (!have)
        continue;
      ++out.scans;
      EXPECT_EQ(obs.getScanSize(), 361u);
      EXPECT_TRUE(obs.rightToLeft);
      EXPECT_NEAR(obs.aperture, M_PI, 1e-6);
      const std::size_t n = obs.getScanSize();
      for (std::size_t i = 0; i < n; ++i)
      {
        const double theta = -0.5 * obs.aperture + i * obs.aperture / (n - 1);
        const double got = obs.getScanRange(i);
        const bool valid = obs.getScanRangeValidity(i);
        if (std::fabs(theta) <= kMaxTheta + 1e-6)  // (MRPT keeps the aperture as a float)
        {
          const double expected = (kFacadeY - laser_y_) / std::sin(yaw_ + theta);
          EXPECT_TRUE(valid) << "beam " << i;
          out.facade.push_back(std::fabs(got - expected));
        }
        const double w = worldRange(theta);
        if (std::isfinite(w) != valid)
          ++out.validity_mismatch;
        if (!std::isfinite(w) || !valid)
          continue;
        out.world.push_back(std::fabs(got - w));
        if (w > kThirteenBits + 0.05)
          out.far.push_back(std::fabs(got - w));
      }
    }
    return out;
  }

  ros::NodeHandle nh_{ "romeo41" };
  Recorder<nav_msgs::Odometry> truth_{ nh_, "ground_truth" };
  Eigen::Isometry3d laser_ = Eigen::Isometry3d::Identity();  ///< laser_link in the world
  double yaw_ = 0.0, laser_y_ = 0.0;
  std::shared_ptr<const octomap::OcTree> tree_;
};

TEST_F(MrptSick, MillimetreScansOfTheWorldThenCentimetresAfterARestart)
{
  // mm_mode = 1: MRPT sets the 32 m measuring mode and reads 15-bit ranges in mm.
  const Errors mm = readScans(true, 20);
  ASSERT_EQ(mm.scans, 20u);
  ASSERT_EQ(mm.facade.size(), 20u * 181u);
  EXPECT_LE(median(mm.facade), 0.03);
  EXPECT_LE(median(mm.world), 0.03);
  ASSERT_GE(mm.far.size(), 20u * 10u) << "the scan should reach beyond 8.18 m on both sides";
  EXPECT_LE(median(mm.far), 0.03);
  EXPECT_LE(mm.validity_mismatch, 20u * 4u) << "no-return beams only at the edges of objects";
  std::printf("[ MEASURED ] MRPT CSickLaserSerial, mm: median |error| facade %.4f m (%zu beams), world %.4f m "
              "(%zu), beyond 8.18 m %.4f m (%zu), %zu scans, %zu validity mismatches\n",
              median(mm.facade), mm.facade.size(), median(mm.world), mm.world.size(), median(mm.far),
              mm.far.size(), mm.scans, mm.validity_mismatch);
  // A second client on the sensor left at 38400 (MRPT's destructor stopped the stream; the rate
  // stays): found at once at 38400, then centimetres in the 8 m / 80 m mode.
  const Errors cm = readScans(false, 10);
  ASSERT_EQ(cm.scans, 10u);
  EXPECT_LE(median(cm.facade), 0.03);
  EXPECT_LE(median(cm.world), 0.03);
  EXPECT_LE(median(cm.far), 0.03);
  std::printf("[ MEASURED ] MRPT CSickLaserSerial, cm: median |error| facade %.4f m (%zu beams), world %.4f m "
              "(%zu), beyond 8.18 m %.4f m (%zu), %zu scans, %zu validity mismatches\n",
              median(cm.facade), cm.facade.size(), median(cm.world), cm.world.size(), median(cm.far),
              cm.far.size(), cm.scans, cm.validity_mismatch);
  // The vehicle stood still throughout.
  waitFor([] { return false; }, 0.2);
  EXPECT_NEAR(romeo_test::yawOf(truth_.last()), yaw_, 1e-3);
}

}  // namespace

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_mrpt_sick");
  return RUN_ALL_TESTS();
}
