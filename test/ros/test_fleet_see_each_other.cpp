// Over ROS: a 3-vehicle fleet in one manager (fleet_see_each_other.test) or split over two managers in one
// lockstep (fleet_see_each_other_split.test: 12 in the other manager); robots 11 and 12 face each other,
// and each one's laser sees the other's body (the URDF box) at the right distance. A guidance node's
// parameters set beside the fleet in a vehicle's namespace stay there.
#include <cmath>

#include <gtest/gtest.h>
#include <sensor_msgs/LaserScan.h>

#include "test_helpers.h"

using romeo_test::Recorder;
using romeo_test::waitFor;

namespace
{
// urdf/romeo.urdf: the laser at x = 2.12 m, the body box reaches x = 2.195 m (laser housing).
constexpr double kLaserX = 2.12, kBodyFront = 2.195;

double centreBeamMean(const Recorder<sensor_msgs::LaserScan>& r)
{
  double sum = 0.0;
  for (const auto& m : r.msgs())
    sum += m->ranges[m->ranges.size() / 2];
  return sum / r.msgs().size();
}

TEST(Fleet, FacingVehiclesSeeEachOther)
{
  ros::NodeHandle nh;
  Recorder<sensor_msgs::LaserScan> a(nh, "/romeo11/scan"), b(nh, "/romeo12/scan"), c(nh, "/romeo13/scan");
  Recorder<nav_msgs::Odometry> truth_a(nh, "/romeo11/ground_truth"), truth_b(nh, "/romeo12/ground_truth");
  ASSERT_TRUE(waitFor([&] { return a.msgs().size() >= 10 && b.msgs().size() >= 10 && !c.empty(); }, 60.0));
  ASSERT_FALSE(truth_a.empty());
  ASSERT_FALSE(truth_b.empty());
  // Robot 11 at y = -5 facing north, robot 12 at y = 10 facing south: laser to the other's front face.
  const double gap = (10.0 - kBodyFront) - (-5.0 + kLaserX);
  EXPECT_NEAR(centreBeamMean(a), gap, 0.01);
  EXPECT_NEAR(centreBeamMean(b), gap, 0.01);
  for (const auto& m : a.msgs())
    EXPECT_NEAR(m->ranges[180], gap, 0.05);
  // Without the other vehicle the beam would run on to the library facade (y = 20): 22.88 m.
  EXPECT_LT(centreBeamMean(a), 20.0 - (-5.0 + kLaserX) - 1.0);
  EXPECT_EQ(a.last().header.frame_id, "romeo11/laser_link");
  EXPECT_EQ(truth_b.last().child_frame_id, "romeo12/base_link");
}
TEST(Fleet, ParametersBesideTheFleetStay)
{
  ros::NodeHandle nh;
  Recorder<sensor_msgs::LaserScan> a(nh, "/romeo11/scan"), b(nh, "/romeo12/scan");
  // A scan: the vehicle's nodelets run, so its manager wrote its parameters before it loaded them.
  ASSERT_TRUE(waitFor([&] { return !a.empty() && !b.empty(); }, 60.0));
  for (const std::string ns : { "/romeo11", "/romeo12" })
  {
    bool stop = true;
    EXPECT_TRUE(ros::param::get(ns + "/guidance/safety_stop", stop)) << ns << ": the guidance's parameter is gone";
    EXPECT_FALSE(stop) << ns;
  }
  // ... and the fleet's own are there (facing.yaml): the write happened.
  double y = 0.0, orientation = 0.0;
  EXPECT_TRUE(ros::param::get("/romeo11/motion/y", y));
  EXPECT_EQ(y, -5.0);
  EXPECT_TRUE(ros::param::get("/romeo12/motion/orientation_deg", orientation));
  EXPECT_EQ(orientation, 180.0);
  std::string prefix;
  EXPECT_TRUE(ros::param::get("/romeo12/frame_prefix", prefix));
  EXPECT_EQ(prefix, "romeo12");
}
}  // namespace

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_fleet_see_each_other");
  return RUN_ALL_TESTS();
}
