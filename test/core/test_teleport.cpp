// set_pose's core (docs/topics.md#run-time-control): a vehicle put at rest at a pose given in ROS terms,
// the wheels' record (distance, turned) untouched, a bad request refused naming its field, and a pending
// request taken once.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "romeo/core/control/teleport.h"

namespace romeo
{
namespace
{

TEST(Teleport, PutsTheVehicleAtRestAtTheRep103PoseKeepingWhatTheWheelsDid)
{
  VehicleState s;
  s.pose = HamPose{ 1.0, 2.0, 0.3 };
  s.speed = 1.5;
  s.curvature = 0.1;
  s.yaw_rate = 0.15;
  s.distance = 42.0;
  s.turned = 1.2;
  const VehicleState t = teleported(s, TeleportRequest{ 12.0, -3.0, M_PI / 2 });
  EXPECT_DOUBLE_EQ(t.pose.x, 12.0);
  EXPECT_DOUBLE_EQ(t.pose.y, -3.0);
  // REP-103 yaw pi/2 (facing +Y, north) is the seed heading 0.
  EXPECT_NEAR(t.pose.theta, 0.0, 1e-12);
  EXPECT_EQ(t.speed, 0.0);
  EXPECT_EQ(t.curvature, 0.0);
  EXPECT_EQ(t.yaw_rate, 0.0);
  EXPECT_EQ(t.distance, 42.0);
  EXPECT_EQ(t.turned, 1.2);
}

TEST(Teleport, RefusesANonFiniteFieldNamingIt)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(teleportProblem(TeleportRequest{ 1.0, 2.0, 0.0 }), "");
  EXPECT_EQ(teleportProblem(TeleportRequest{ nan, 2.0, 0.0 }), "x must be finite");
  EXPECT_EQ(teleportProblem(TeleportRequest{ 1.0, std::numeric_limits<double>::infinity(), 0.0 }), "y must be finite");
  EXPECT_EQ(teleportProblem(TeleportRequest{ 1.0, 2.0, nan }), "yaw must be finite");
}

TEST(Teleport, APendingRequestIsTakenOnceTheLastAskedWins)
{
  PendingTeleport p;
  EXPECT_FALSE(p.take().has_value());
  p.ask(TeleportRequest{ 1.0, 1.0, 0.0 });
  p.ask(TeleportRequest{ 2.0, 3.0, 0.5 });
  const auto r = p.take();
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r->x, 2.0);
  EXPECT_EQ(r->yaw, 0.5);
  EXPECT_FALSE(p.take().has_value());
}

}  // namespace
}  // namespace romeo
