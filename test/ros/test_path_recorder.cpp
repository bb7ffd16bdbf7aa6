// Over ROS: while robot 6 drives an arc, path/ground_truth, path/odom and path/gps follow it in their
// frames, thinned and ending at the vehicle; bad parameters are named and refused by the manager.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>
#include <nav_msgs/Path.h>
#include <nodelet/NodeletLoad.h>

#include "romeo/DriveCommand.h"
#include "romeo/core/config_check.h"
#include "romeo/ros/path_recorder.h"
#include "test_helpers.h"

using romeo_test::Recorder;
using romeo_test::waitFor;

namespace romeo
{
namespace
{

double planar(const geometry_msgs::Point& a, const geometry_msgs::Point& b)
{
  return std::hypot(a.x - b.x, a.y - b.y);
}

// Every stored pose but the moving tip is at least `spacing` from the one before.
void expectThinned(const nav_msgs::Path& path, double spacing)
{
  for (std::size_t i = 1; i + 1 < path.poses.size(); ++i)
    EXPECT_GE(planar(path.poses[i].pose.position, path.poses[i - 1].pose.position), spacing - 1e-6) << i;
}

TEST(PathRecorder, TracksFollowTheVehicleInTheirFrames)
{
  ros::NodeHandle nh("/romeo6");
  Recorder<nav_msgs::Odometry> truth(nh, "ground_truth"), odom(nh, "odom");
  Recorder<nav_msgs::Path> truth_path(nh, "path/ground_truth"), odom_path(nh, "path/odom"), gps_path(nh, "path/gps");
  ros::Publisher cmd = nh.advertise<romeo::DriveCommand>("cmd", 10);
  ASSERT_TRUE(waitFor([&] { return !truth.empty() && cmd.getNumSubscribers() > 0; }, 30.0));
  ros::WallTimer drive = nh.createWallTimer(ros::WallDuration(0.05), [&](const ros::WallTimerEvent&) {
    romeo::DriveCommand c;
    c.speed = 2.0;
    c.curvature = 0.1;
    cmd.publish(c);
  });
  ASSERT_TRUE(waitFor([&] { return truth.last().twist.twist.linear.x > 1.9; }, 15.0));
  // Three seconds on: enough for several path messages at 2 Hz, each from a vehicle 6 m further on.
  const double t_end = truth.last().header.stamp.toSec() + 3.0;
  ASSERT_TRUE(waitFor([&] { return truth.last().header.stamp.toSec() > t_end; }, 10.0));
  truth_path.clear();
  odom_path.clear();
  gps_path.clear();
  ASSERT_TRUE(waitFor([&] { return !truth_path.empty() && !odom_path.empty() && !gps_path.empty(); }, 5.0));
  drive.stop();

  const nav_msgs::Path& t = truth_path.last();
  EXPECT_EQ(t.header.frame_id, "map");
  EXPECT_EQ(odom_path.last().header.frame_id, "romeo6/odom");
  EXPECT_EQ(gps_path.last().header.frame_id, "map");
  ASSERT_GE(t.poses.size(), 20u);  // over 10 m at one pose per 0.25 m
  EXPECT_LE(t.poses.size(), 1000u);
  expectThinned(t, 0.25);
  expectThinned(gps_path.last(), 1.0);
  // It starts where the vehicle started and ends where it is (the newest pose is the tip).
  EXPECT_NEAR(t.poses.front().pose.position.x, 0.0, 1e-6);
  EXPECT_NEAR(t.poses.front().pose.position.y, 0.0, 1e-6);
  const auto end = std::find_if(truth.msgs().begin(), truth.msgs().end(),
                                [&](const nav_msgs::Odometry::ConstPtr& m) { return m->header.stamp == t.header.stamp; });
  ASSERT_NE(end, truth.msgs().end()) << "the path is stamped with its newest pose";
  EXPECT_NEAR(planar(t.poses.back().pose.position, (*end)->pose.pose.position), 0.0, 1e-9);
  // The odometry track starts at the first odometry the recorder saw: that message exactly, near its
  // frame's origin (the start pose). The recorder may come up after the odometry's first messages, which
  // carry the measured speed's noise of a standing car, so "exactly the origin" would test start-up order.
  const auto& first = odom_path.last().poses.front();
  const auto seen = std::find_if(odom.msgs().begin(), odom.msgs().end(),
                                 [&](const nav_msgs::Odometry::ConstPtr& m) { return m->header.stamp == first.header.stamp; });
  if (seen != odom.msgs().end())
    EXPECT_NEAR(planar(first.pose.position, (*seen)->pose.pose.position), 0.0, 1e-9);
  EXPECT_LT(first.header.stamp.toSec(), t_end - 3.0) << "the track begins before the car reached its speed";
  EXPECT_NEAR(planar(first.pose.position, geometry_msgs::Point()), 0.0, 0.02);
  // GPS fixes (dgps: 0.58 m per axis; the antenna 0.8 m ahead of base_link) lie on the ground near the track.
  for (const auto& p : gps_path.last().poses)
  {
    EXPECT_EQ(p.pose.position.z, 0.0);
    double nearest = std::numeric_limits<double>::infinity();
    for (const auto& q : t.poses)
      nearest = std::min(nearest, planar(p.pose.position, q.pose.position));
    EXPECT_LT(nearest, 0.8 + 5 * 0.58);
  }
}

TEST(PathRecorder, ShippedYamlIsTheCoreDefault)
{
  const PathRecorderConfig c = readPathRecorderConfig(ros::NodeHandle("/shipped_paths"));
  const PathRecorderConfig d;
  EXPECT_EQ(c.path.max_poses, d.path.max_poses);
  EXPECT_EQ(c.path.min_spacing, d.path.min_spacing);
  EXPECT_EQ(c.path.publish_rate, d.path.publish_rate);
  EXPECT_EQ(c.gps_min_spacing, d.gps_min_spacing);
}

int cases = 0;

void expectRejected(const std::string& name, const XmlRpc::XmlRpcValue& value)
{
  const std::string ns = "/case_" + std::to_string(++cases);
  ros::param::set(ns + "/" + name, value);
  try
  {
    readPathRecorderConfig(ros::NodeHandle(ns));
    ADD_FAILURE() << name << " accepted";
  }
  catch (const ConfigError& e)
  {
    EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
  }
}

TEST(PathRecorder, BadParametersAreNamedAndRefusedByTheManager)
{
  expectRejected("max_poses", XmlRpc::XmlRpcValue(1));
  expectRejected("max_poses", XmlRpc::XmlRpcValue("many"));
  expectRejected("min_spacing", XmlRpc::XmlRpcValue(-0.5));
  expectRejected("gps_min_spacing", XmlRpc::XmlRpcValue(-1.0));
  expectRejected("publish_rate", XmlRpc::XmlRpcValue(0.0));
  expectRejected("datum_lat", XmlRpc::XmlRpcValue(95.0));
  expectRejected("world_frame", XmlRpc::XmlRpcValue(""));

  ASSERT_TRUE(ros::service::waitForService("/romeo6/manager/load_nodelet", ros::Duration(20.0)));
  nodelet::NodeletLoad load;
  load.request.name = "/romeo6/bad_paths";
  load.request.type = "romeo/PathRecorder";
  ros::param::set("/romeo6/bad_paths/max_poses", 0);
  // A refused load is a failed call (the manager's service callback returns false).
  EXPECT_FALSE(ros::service::call("/romeo6/manager/load_nodelet", load) && load.response.success);
  load.request.name = "/romeo6/more_paths";
  EXPECT_TRUE(ros::service::call("/romeo6/manager/load_nodelet", load) && load.response.success)
      << "the manager still loads a good recorder";
}

}  // namespace
}  // namespace romeo

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_path_recorder");
  ros::NodeHandle keep_alive;
  return RUN_ALL_TESTS();
}
