// Over ROS, in lockstep: an odometry configured for a gyro that never publishes waits gyro_wait (1 s of
// dcx stamps) for it, then integrates from curvature; simulated time keeps going meanwhile (a consumer
// holding the clock for gyro stamps that cannot come would stop the run) and the odometry follows the
// true track. And the published covariances are the documented model with this test's (non-default)
// parameters: each odom message's pose covariance is the previous one propagated through the dcx
// sample between them (OdometryConfig's noise model, recomputed here), the unmeasured dimensions 1e6,
// the twist covariance speed_sigma², 1e-4 (lateral), yaw_rate_sigma².
#include <cmath>
#include <iostream>
#include <map>
#include <string>

#include <Eigen/Core>

#include <gtest/gtest.h>
#include <tf2/utils.h>

#include "romeo/DcxState.h"
#include "romeo/DriveCommand.h"
#include "test_helpers.h"

using romeo_test::Recorder;
using romeo_test::waitFor;

namespace
{
TEST(OdometryWithoutGyro, TimeGoesOnAndTheTrackFollowsTheCurvature)
{
  ros::NodeHandle nh("romeo15");
  Recorder<nav_msgs::Odometry> truth(nh, "ground_truth"), odom(nh, "odom");
  Recorder<romeo::DcxState> dcx(nh, "dcx");
  ros::Publisher cmd = nh.advertise<romeo::DriveCommand>("cmd", 10);
  ASSERT_TRUE(waitFor([&] { return !truth.empty() && cmd.getNumSubscribers() > 0; }, 60.0));
  // A command stamped at its simulated time, republished every 0.1 s of simulated time.
  double last_sent = -1.0;
  ASSERT_TRUE(waitFor(
      [&] {
        const double now = truth.last().header.stamp.toSec();
        if (now - last_sent >= 0.1)
        {
          romeo::DriveCommand c;
          c.speed = 2.0;
          c.curvature = 0.1;
          cmd.publish(c);
          last_sent = now;
        }
        return now > 12.0;
      },
      60.0))
      << "simulated time stopped at " << truth.last().header.stamp.toSec() << " s";
  ASSERT_FALSE(odom.empty()) << "no odometry while the gyro is missing";
  const nav_msgs::Odometry& o = odom.last();
  // At most gyro_wait (1 s) and a few periods behind the truth.
  EXPECT_GT(o.header.stamp.toSec(), truth.last().header.stamp.toSec() - 1.3);
  // The track of a 10 m circle: the odometry (heading from curvature) is where the truth was at its stamp.
  const nav_msgs::Odometry* at = nullptr;
  for (const auto& m : truth.msgs())
    if (m->header.stamp == o.header.stamp)
      at = m.get();
  ASSERT_NE(at, nullptr);
  const double start_x = truth.msgs().front()->pose.pose.position.x, start_y = truth.msgs().front()->pose.pose.position.y;
  // odom frame = the start pose (REP-103 yaw 90 deg: x forward = map +y).
  const double fwd = at->pose.pose.position.y - start_y, left = -(at->pose.pose.position.x - start_x);
  EXPECT_GT(std::hypot(fwd, left), 5.0) << "the car drove";
  EXPECT_NEAR(o.pose.pose.position.x, fwd, 0.5);
  EXPECT_NEAR(o.pose.pose.position.y, left, 0.5);

  // The covariances. The parameters odometry_without_gyro.test sets (not the defaults of
  // config/odometry.yaml, so a parameter read into the wrong field or not at all shows).
  double distance_noise = 0, heading_noise = 0, speed_sigma = 0, yaw_rate_sigma = 0;
  ASSERT_TRUE(ros::param::get("/romeo15/odometry/distance_noise", distance_noise));
  ASSERT_TRUE(ros::param::get("/romeo15/odometry/heading_noise", heading_noise));
  ASSERT_TRUE(ros::param::get("/romeo15/odometry/speed_sigma", speed_sigma));
  ASSERT_TRUE(ros::param::get("/romeo15/odometry/yaw_rate_sigma", yaw_rate_sigma));
  ASSERT_EQ(distance_noise, 0.03);
  ASSERT_EQ(heading_noise, 0.02);
  std::map<double, const romeo::DcxState*> dcx_at;
  for (const auto& d : dcx.msgs())
    dcx_at[d->header.stamp.toSec()] = d.get();
  auto pose3 = [](const nav_msgs::Odometry& m) {
    const int idx[3] = { 0, 1, 5 };
    Eigen::Matrix3d p;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        p(i, j) = m.pose.covariance[idx[i] * 6 + idx[j]];
    return p;
  };
  int checked = 0;
  const auto& om = odom.msgs();
  for (std::size_t k = 0; k + 1 < om.size(); ++k)
  {
    const nav_msgs::Odometry& a = *om[k];
    const nav_msgs::Odometry& b = *om[k + 1];
    SCOPED_TRACE("odom at " + std::to_string(b.header.stamp.toSec()));
    // Every message: the unmeasured dimensions and the twist covariance.
    for (int i : { 2, 3, 4 })
      EXPECT_EQ(b.pose.covariance[i * 7], 1e6);
    EXPECT_EQ(b.twist.covariance[0], speed_sigma * speed_sigma);
    EXPECT_EQ(b.twist.covariance[7], 1e-4);
    for (int i : { 2, 3, 4 })
      EXPECT_EQ(b.twist.covariance[i * 7], 1e6);
    EXPECT_EQ(b.twist.covariance[35], yaw_rate_sigma * yaw_rate_sigma);
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j)
        if (i != j && ((i > 1 && i != 5) || (j > 1 && j != 5)))
          EXPECT_EQ(b.pose.covariance[i * 6 + j], 0.0) << i << "," << j;
    // Consecutive samples, both dcx inputs at hand: propagate a's covariance through b's step.
    const auto da = dcx_at.find(a.header.stamp.toSec()), db = dcx_at.find(b.header.stamp.toSec());
    if (da == dcx_at.end() || db == dcx_at.end() || b.header.stamp - a.header.stamp > ros::Duration(0.051))
      continue;
    const double dt = (b.header.stamp - a.header.stamp).toSec();
    const double ds = db->second->speed * dt;
    const double dtheta = ds * 0.5 * (da->second->curvature + db->second->curvature);
    const double mid = romeo_test::yawOf(a) + 0.5 * dtheta, c = std::cos(mid), s = std::sin(mid);
    Eigen::Matrix3d f = Eigen::Matrix3d::Identity();
    f(0, 2) = -ds * s;
    f(1, 2) = ds * c;
    Eigen::Matrix<double, 3, 2> g;
    g << c, -0.5 * ds * s, s, 0.5 * ds * c, 0.0, 1.0;
    const Eigen::Vector2d q(std::pow(distance_noise * ds, 2), heading_noise * heading_noise * std::fabs(ds));
    const Eigen::Matrix3d want = f * pose3(a) * f.transpose() + g * q.asDiagonal() * g.transpose();
    const Eigen::Matrix3d got = pose3(b);
    EXPECT_LT((got - want).norm(), 1e-9 * want.norm() + 1e-15) << "published\n" << got << "\nmodel\n" << want;
    ++checked;
  }
  EXPECT_GT(checked, 100) << "consecutive odom/dcx pairs compared";
  std::cout << "[odometry] pose covariance at " << o.header.stamp.toSec() << " s: sigma x "
            << std::sqrt(o.pose.covariance[0]) << " m, y " << std::sqrt(o.pose.covariance[7]) << " m, yaw "
            << std::sqrt(o.pose.covariance[35]) << " rad; " << checked << " steps recomputed\n";
}
}  // namespace

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_odometry_without_gyro");
  return RUN_ALL_TESTS();
}
