// Sensor mounts from the shipped URDF (no master needed).
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "../core/collision_fixture.h"

#include "romeo/ros/common/joint_tf.h"
#include "romeo/ros/common/urdf_mount.h"

namespace
{

std::string shippedUrdf()
{
  std::ifstream in(ROMEO_URDF);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(UrdfMount, SensorsSitWhereTheUrdfPutsThem)
{
  const std::string xml = shippedUrdf();
  const Eigen::Isometry3d laser = romeo::mountFromUrdf(xml, "base_link", "laser_link");
  EXPECT_NEAR(laser.translation().x(), 2.12, 1e-12);
  EXPECT_NEAR(laser.translation().z(), 0.55, 1e-12);
  EXPECT_TRUE(laser.linear().isIdentity(1e-12));
  const Eigen::Isometry3d sonar2 = romeo::mountFromUrdf(xml, "base_link", "sonar_2_link");
  EXPECT_NEAR(sonar2.translation().y(), 0.66, 1e-12);
  const Eigen::Vector3d axis = sonar2.linear() * Eigen::Vector3d::UnitX();
  EXPECT_NEAR(axis.y(), 1.0, 1e-12);  // the left sonar looks left
  // A chain of two joints: steering link then wheel.
  const Eigen::Isometry3d wheel = romeo::mountFromUrdf(xml, "base_link", "front_left_wheel");
  EXPECT_NEAR(wheel.translation().x(), 1.65, 1e-12);
  EXPECT_NEAR(wheel.translation().y(), 0.60, 1e-12);
}

TEST(UrdfMount, BodyBoxIsTheCollisionBoxes)
{
  // What MotionSimulator registers (readBodyBox): the box around the <collision> boxes only, which the
  // collision check sweeps and other vehicles' lasers and sonars hit.
  const romeo::BodyBox b = romeo::bodyBoxFromUrdf(shippedUrdf(), "base_link");
  // Chassis x -0.35..2.05, y +-0.65, z 0.25..0.85; roof z up to 1.95; the laser housing (at x 2.12,
  // 0.15 m deep) sticks out to 2.195. Wheels, sonars and the antenna are visual only.
  EXPECT_NEAR(b.min.x(), 0.85 - 1.2, 1e-9);
  EXPECT_NEAR(b.max.x(), 2.12 + 0.075, 1e-9);
  EXPECT_NEAR(b.min.y(), -0.65, 1e-9);
  EXPECT_NEAR(b.max.y(), 0.65, 1e-9);
  EXPECT_NEAR(b.min.z(), 0.55 - 0.3, 1e-9);
  EXPECT_NEAR(b.max.z(), 1.9 + 0.05, 1e-9);
  // The core collision tests use this box.
  EXPECT_TRUE(b.min.isApprox(romeo_test::kBoxMin, 1e-12));
  EXPECT_TRUE(b.max.isApprox(romeo_test::kBoxMax, 1e-12));
}

TEST(UrdfMount, NoCollisionBoxIsAnErrorNamingTheParameter)
{
  const std::string xml = "<robot name='r'><link name='base_link'><visual><geometry><box size='1 1 1'/></geometry>"
                          "</visual></link></robot>";
  try
  {
    romeo::bodyBoxFromUrdf(xml, "base_link");
    FAIL() << "no <collision>: no body";
  }
  catch (const std::runtime_error& e)
  {
    EXPECT_NE(std::string(e.what()).find("robot_description has no <collision>"), std::string::npos) << e.what();
  }
}

TEST(JointTf, JointsComposeToTheSameFramesAsTheMounts)
{
  const std::vector<romeo::UrdfJoint> joints = romeo::urdfJoints(shippedUrdf());
  EXPECT_EQ(joints.size(), 18u);  // chassis, 4 wheels, 2 steering links, gps, gyro, laser, 8 sonars
  int moving = 0;
  for (const romeo::UrdfJoint& j : joints)
  {
    moving += j.moving;
    if (!j.moving && j.parent == "base_link")
      EXPECT_TRUE(j.transform(0.0).isApprox(romeo::mountFromUrdf(shippedUrdf(), "base_link", j.child), 1e-12)) << j.name;
    if (j.name == "front_left_steering_joint")
    {
      // Steering 0.3 rad turns the wheel frame about z: its x axis points 0.3 rad to the left.
      const Eigen::Vector3d x = j.transform(0.3).linear() * Eigen::Vector3d::UnitX();
      EXPECT_NEAR(std::atan2(x.y(), x.x()), 0.3, 1e-12);
      EXPECT_NEAR(j.transform(0.3).translation().x(), 1.65, 1e-12);
    }
  }
  EXPECT_EQ(moving, 6);  // two steering joints, four wheels
}

TEST(UrdfMount, MissingLinksAndBadXmlAreNamed)
{
  try
  {
    romeo::mountFromUrdf(shippedUrdf(), "base_link", "lidar_link");
    FAIL();
  }
  catch (const std::runtime_error& e)
  {
    EXPECT_NE(std::string(e.what()).find("lidar_link"), std::string::npos);
  }
  EXPECT_THROW(romeo::mountFromUrdf("<robot", "base_link", "laser_link"), std::runtime_error);
  EXPECT_THROW(romeo::mountFromUrdf(shippedUrdf(), "gps_link", "laser_link"), std::runtime_error);
  try
  {
    romeo::mountsFromUrdf(shippedUrdf(), "base_link", {"sonar_0_link", "sonar_8_link"});
    FAIL();
  }
  catch (const std::runtime_error& e)
  {
    EXPECT_NE(std::string(e.what()).find("sonar_8_link"), std::string::npos) << e.what();
  }
}

// The ring's mounts from one parse are each link's own, in the order asked (the sonars' rays depend on it).
TEST(UrdfMount, SeveralMountsAreEachLinksMountInOrder)
{
  const std::string xml = shippedUrdf();
  const std::vector<std::string> links = {"sonar_3_link", "sonar_0_link", "laser_link", "sonar_7_link"};
  const std::vector<Eigen::Isometry3d> mounts = romeo::mountsFromUrdf(xml, "base_link", links);
  ASSERT_EQ(mounts.size(), links.size());
  for (std::size_t i = 0; i < links.size(); ++i)
    EXPECT_TRUE(mounts[i].isApprox(romeo::mountFromUrdf(xml, "base_link", links[i]), 0.0)) << links[i];
  EXPECT_FALSE(mounts[0].isApprox(mounts[1], 1e-6));  // distinct sonars: the comparison above can fail
  EXPECT_TRUE(romeo::mountsFromUrdf(xml, "base_link", {}).empty());
}

}  // namespace
