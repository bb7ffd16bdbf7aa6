// A manager's vehicles through romeo/FleetStep and back: every double exactly, and a message whose arrays
// do not match its vehicles refused by the manager's name.
#include <cmath>

#include <gtest/gtest.h>

#include "romeo/ros/sim/fleet_step.h"

namespace romeo
{
namespace
{

TEST(FleetStep, StatesComeBackExactly)
{
  std::vector<OwnedState> in(2);
  in[0].owner = 31;
  in[0].min = Eigen::Vector3d(-0.4, -0.7, 0.0);
  in[0].max = Eigen::Vector3d(2.2, 0.7, 2.0);
  in[0].state.t = 3.27;
  in[0].state.world_from_base = Eigen::Translation3d(1.0 / 3.0, -7.125, 0.0) *
                                Eigen::AngleAxisd(0.123456789, Eigen::Vector3d::UnitZ());
  in[0].state.speed = 1.9999999;
  in[0].state.yaw_rate = -0.3;
  in[1] = in[0];
  in[1].owner = 32;
  in[1].state.t = 1.0;  // a vehicle that has not stepped since its start
  in[1].state.world_from_base = Eigen::Translation3d(5.5, 2.0, 0.1) * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ());
  const FleetStep m = toFleetStep("/fleet_manager_b", 3.27, in);
  EXPECT_EQ(m.manager, "/fleet_manager_b");
  EXPECT_EQ(m.ids, (std::vector<int>{ 31, 32 }));
  const std::vector<OwnedState> out = fromFleetStep(m);
  ASSERT_EQ(out.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i)
  {
    EXPECT_EQ(out[i].owner, in[i].owner);
    EXPECT_EQ(out[i].min, in[i].min);
    EXPECT_EQ(out[i].max, in[i].max);
    EXPECT_EQ(out[i].state.t, in[i].state.t);
    EXPECT_TRUE(out[i].state.world_from_base.matrix() == in[i].state.world_from_base.matrix())
        << out[i].state.world_from_base.matrix() << "\nvs\n" << in[i].state.world_from_base.matrix();
    EXPECT_EQ(out[i].state.speed, in[i].state.speed);
    EXPECT_EQ(out[i].state.yaw_rate, in[i].state.yaw_rate);
  }
  FleetStep bad = m;
  bad.poses.pop_back();
  try
  {
    fromFleetStep(bad);
    FAIL();
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("'/fleet_manager_b'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace romeo
