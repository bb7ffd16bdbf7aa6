// Over ROS: robot 4 at (0, 15) facing +Y (north), 2.88 m from the library facade (y = 20.0) of the
// default world: the laser's centre beam and the front sonar read the true distance within the noise.
#include <cmath>

#include <gtest/gtest.h>
#include <sensor_msgs/LaserScan.h>
#include <sensor_msgs/Range.h>

#include "test_helpers.h"

using romeo_test::Recorder;
using romeo_test::waitFor;

namespace
{
constexpr double kFacadeY = 20.0, kStartY = 15.0;
constexpr double kLaserX = 2.12, kSonar0X = 2.06;  // urdf/romeo.urdf mounts

TEST(WallRanges, LaserCentreBeamAndFrontSonarSeeTheFacade)
{
  ros::NodeHandle nh("romeo4");
  Recorder<sensor_msgs::LaserScan> scans(nh, "scan");
  Recorder<sensor_msgs::Range> front(nh, "sonar/0");
  Recorder<sensor_msgs::Range> left(nh, "sonar/2");
  ASSERT_TRUE(waitFor([&] { return scans.msgs().size() >= 20 && front.msgs().size() >= 20 && !left.empty(); }, 30.0));

  const sensor_msgs::LaserScan& s = scans.last();
  EXPECT_EQ(s.header.frame_id, "romeo4/laser_link");
  ASSERT_EQ(s.ranges.size(), 361u);
  EXPECT_NEAR(s.angle_min, -M_PI / 2, 1e-6);
  EXPECT_NEAR(s.angle_increment, 0.5 * M_PI / 180.0, 1e-7);
  EXPECT_TRUE(s.intensities.empty());
  const double laser_truth = kFacadeY - (kStartY + kLaserX);
  double sum = 0.0;
  for (const auto& m : scans.msgs())
  {
    EXPECT_NEAR(m->ranges[180], laser_truth, 0.05);  // 5 sigma of the 1 cm noise
    sum += m->ranges[180];
  }
  EXPECT_NEAR(sum / scans.msgs().size(), laser_truth, 0.01);
  // No NaN anywhere: returns, +Inf (nothing within 30 m) or -Inf.
  for (float r : s.ranges)
    EXPECT_FALSE(std::isnan(r));

  const sensor_msgs::Range& r = front.last();
  EXPECT_EQ(r.header.frame_id, "romeo4/sonar_0_link");
  EXPECT_EQ(r.radiation_type, sensor_msgs::Range::ULTRASOUND);
  EXPECT_NEAR(r.field_of_view, 25.0 * M_PI / 180.0, 1e-6);
  const double sonar_truth = kFacadeY - (kStartY + kSonar0X);
  const double sigma = 0.01 + 0.01 * sonar_truth;
  for (const auto& m : front.msgs())
    EXPECT_NEAR(m->range, sonar_truth, 5.0 * sigma);
  // The left sonar looks into the open plaza: no echo within 6 m, and not the ground.
  EXPECT_TRUE(std::isinf(left.last().range) && left.last().range > 0);
}
}  // namespace

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_wall_ranges");
  return RUN_ALL_TESTS();
}
