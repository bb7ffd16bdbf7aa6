// The lockstep barrier, the fleet registry, scripted commands and fleet validation.
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "romeo/core/vehicle/command_script.h"
#include "romeo/core/common/config_check.h"
#include "romeo/core/fleet/fleet_config.h"
#include "romeo/core/fleet/fleet_registry.h"
#include "romeo/core/time/step_barrier.h"

namespace romeo
{
namespace
{

// The barrier is a process singleton: each test leaves it as it found it (members removed).
class StepBarrierTest : public ::testing::Test
{
protected:
  StepBarrier& b_ = StepBarrier::instance();
  std::vector<int> ids_;
  void SetUp() override { b_.setTime(0.0); }
  void TearDown() override
  {
    for (int id : ids_)
      b_.leave(id);
  }
  int join(const std::string& name, StepBarrier::Role role, const std::string& group)
  {
    ids_.push_back(b_.join(name, role, group));
    return ids_.back();
  }
};

TEST_F(StepBarrierTest, ProducersMustFinishTheStepConsumersMayTrailByTheLag)
{
  const int motion = join("motion", StepBarrier::Role::Producer, "/r1");
  const int laser = join("laser", StepBarrier::Role::Consumer, "/r1");
  EXPECT_TRUE(b_.clear(0.0, 0.2));
  EXPECT_FALSE(b_.clear(0.01, 0.2));  // the producer has not stepped 0.01 yet
  EXPECT_EQ(b_.holder(0.01, 0.2), "motion");
  b_.report(motion, 0.01);
  EXPECT_TRUE(b_.clear(0.01, 0.2));
  b_.report(motion, 0.30);
  EXPECT_FALSE(b_.clear(0.30, 0.2));  // the consumer is still at 0
  EXPECT_EQ(b_.holder(0.30, 0.2), "laser");
  b_.report(laser, 0.10);
  EXPECT_TRUE(b_.clear(0.30, 0.2));
  EXPECT_TRUE(b_.waitClear(0.30, 0.2, 0.01));
}

TEST_F(StepBarrierTest, ConsumersOfGroupsWithoutProducersNeverHold)
{
  join("lonely_laser", StepBarrier::Role::Consumer, "/nobody");
  EXPECT_TRUE(b_.clear(100.0, 0.1));
}

TEST_F(StepBarrierTest, PeriodicMembersAreHandedTheirTimesAndMustFinishThem)
{
  join("motion", StepBarrier::Role::Producer, "/r1");
  std::vector<double> handed;
  const int gps = b_.joinPeriodic("gps", "/r1", 0.2, [&](double t) { handed.push_back(t); });
  ids_.push_back(gps);
  b_.dispatch(0.0);
  b_.dispatch(0.15);
  b_.dispatch(0.41);
  ASSERT_EQ(handed.size(), 3u);
  EXPECT_DOUBLE_EQ(handed[0], 0.0);
  EXPECT_DOUBLE_EQ(handed[1], 0.2);
  EXPECT_DOUBLE_EQ(handed[2], 0.4);
  // Producer aside (give it progress), the unfinished times hold the clock once they are lag behind.
  b_.report(ids_[0], 10.0);
  EXPECT_TRUE(b_.clear(0.3, 0.5));
  EXPECT_FALSE(b_.clear(0.6, 0.3));
  EXPECT_EQ(b_.holder(0.6, 0.3), "gps");
  b_.finish(gps, 0.2);
  EXPECT_TRUE(b_.clear(0.6, 0.3));  // 0.4 is outstanding but within the lag
  b_.finish(gps, 0.4);
  EXPECT_TRUE(b_.clear(5.0, 0.0));
}

TEST_F(StepBarrierTest, TicksReachOnlyProducers)
{
  const int motion = join("motion", StepBarrier::Role::Producer, "/r1");
  const int odo = join("odometry", StepBarrier::Role::Consumer, "/r1");
  int produced = 0, consumed = 0;
  b_.setTickHandler(motion, [&](double) { ++produced; });
  b_.setTickHandler(odo, [&](double) { ++consumed; });
  b_.tick(0.01);
  EXPECT_EQ(produced, 1);
  EXPECT_EQ(consumed, 0);
}

TEST(FleetRegistry, OthersAtTheTimeOfTheCastStrictlyFromThePast)
{
  FleetRegistry& r = FleetRegistry::instance();
  const int a = r.add(1, Eigen::Vector3d(-0.4, -0.7, 0.0), Eigen::Vector3d(2.2, 0.7, 2.0));
  const int b = r.add(2, Eigen::Vector3d(-0.4, -0.7, 0.0), Eigen::Vector3d(2.2, 0.7, 2.0));
  BodyState s;
  s.speed = 2.0;
  for (int k = 0; k <= 10; ++k)
  {
    s.t = 0.01 * k;
    s.world_from_base = Eigen::Translation3d(2.0 * s.t, 10.0, 0.0) * Eigen::Quaterniond::Identity();
    r.post(b, s);
  }
  // At t = 0.1 robot 1 sees robot 2 from its state at 0.09 moved on to 0.1: exactly where it is at 0.1.
  const std::vector<PlacedBox> seen = r.bodiesAt(0.1, 1, Eigen::Vector3d::Zero(), 30.0);
  ASSERT_EQ(seen.size(), 1u);
  EXPECT_NEAR(seen[0].world_from_body.translation().x(), 0.2, 1e-12);
  EXPECT_EQ(seen[0].owner, 2);
  EXPECT_TRUE(r.bodiesAt(0.1, 2, Eigen::Vector3d::Zero(), 30.0).empty());  // no self-hits, robot 1 never posted
  EXPECT_TRUE(r.bodiesAt(0.1, 1, Eigen::Vector3d(100, 0, 0), 30.0).empty());  // culled by distance
  BodyState at;
  ASSERT_TRUE(r.stateAt(2, 0.05, at));
  EXPECT_NEAR(at.world_from_base.translation().x(), 0.1, 1e-12);
  EXPECT_FALSE(r.stateAt(7, 0.05, at));
  r.remove(a);
  r.remove(b);
}

TEST(FleetRegistry, ExtrapolationFollowsTheArc)
{
  BodyState s;
  s.speed = 2.0;
  s.yaw_rate = 0.4;  // radius 5 m
  const Eigen::Isometry3d p = extrapolate(s, 1.0);
  const double th = 0.4;
  EXPECT_NEAR(p.translation().x(), 5.0 * std::sin(th), 1e-12);
  EXPECT_NEAR(p.translation().y(), 5.0 * (1.0 - std::cos(th)), 1e-12);
  EXPECT_NEAR(std::atan2(p.linear()(1, 0), p.linear()(0, 0)), th, 1e-12);
}

TEST(CommandScript, EmitsEveryCommandOnceAheadOfItsStamp)
{
  CommandScriptConfig c;
  c.commands = { { 1.0, 2.0, 0.0 }, { 1.25, 1.0, 0.1 }, { 1.5, 0.0, 0.0 } };
  c.rate_hz = 10.0;
  c.lead = 0.5;
  ASSERT_NO_THROW(c.validate());
  CommandScript s(c);
  EXPECT_TRUE(s.due(0.4).empty());
  std::vector<ScriptedCommand> all;
  for (double now = 0.4; now < 2.0; now += 0.01)
    for (const ScriptedCommand& x : s.due(now))
      all.push_back(x);
  ASSERT_EQ(all.size(), 6u);  // 1.0, 1.1, ..., 1.5
  EXPECT_NEAR(all[0].t, 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(all[2].speed, 2.0);  // 1.2 s: still the first command
  EXPECT_DOUBLE_EQ(all[3].speed, 1.0);  // 1.3 s: the second
  EXPECT_DOUBLE_EQ(all[5].speed, 0.0);
  EXPECT_TRUE(s.finished());
}

TEST(CommandScript, NonsenseIsRejectedByName)
{
  CommandScriptConfig c;
  EXPECT_THROW(c.validate(), ConfigError);
  c.commands = { { 2.0, 1.0, 0.0 }, { 1.0, 0.0, 0.0 } };
  try
  {
    c.validate();
    FAIL();
  }
  catch (const ConfigError& e)
  {
    EXPECT_EQ(e.param(), "commands[1].t");
  }
}

TEST(FleetConfig, DuplicateAndBadEntriesAreNamed)
{
  auto rejected = [](const std::vector<FleetVehicle>& v) {
    try
    {
      validateFleet(v);
    }
    catch (const ConfigError& e)
    {
      return e.param();
    }
    return std::string();
  };
  EXPECT_EQ(rejected({ { 1, 0, 0, 0 }, { 2, 5, 0, 0 } }), "");
  EXPECT_EQ(rejected({ { 1, 0, 0, 0 }, { 2, 5, 0, 0 }, { 1, 9, 9, 0 } }), "vehicles[2].id");
  EXPECT_EQ(rejected({ { -1, 0, 0, 0 } }), "vehicles[0].id");
  EXPECT_EQ(rejected({ { 3, NAN, 0, 0 } }), "vehicles[0].x");
  EXPECT_EQ(rejected({}), "vehicles");
}

}  // namespace
}  // namespace romeo
