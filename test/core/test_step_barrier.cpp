// The lockstep barrier of one manager: who holds the clock, what periodic members are handed, and the
// count of laggards kept up to date by joins, leaves, reports and finishes (checked against a count from
// scratch).
#include <algorithm>
#include <cstdint>
#include <deque>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "romeo/core/time/step_barrier.h"

namespace romeo
{
namespace
{

// Each test has a barrier of its own, as each manager does.
class StepBarrierTest : public ::testing::Test
{
protected:
  StepBarrier b_;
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

// The barrier keeps its count of laggards incrementally. Here the same members are kept in a plain
// list and clear() is decided from scratch after every operation, with the target left unchanged so that
// nothing in the barrier recounts for us.
struct ModelMember
{
  int id;
  StepBarrier::Role role;
  std::string group;
  double progress;
  std::deque<double> outstanding;
  double period;
  std::int64_t next_k;
};

bool modelClear(const std::vector<ModelMember>& members, double t, double lag)
{
  for (const ModelMember& m : members)
  {
    if (m.role == StepBarrier::Role::Producer && m.progress < t)
      return false;
    if (m.role == StepBarrier::Role::Periodic && !m.outstanding.empty() && m.outstanding.front() < t - lag - 1e-9)
      return false;
    if (m.role == StepBarrier::Role::Consumer && m.progress < t - lag - 1e-9 &&
        std::any_of(members.begin(), members.end(), [&](const ModelMember& p) {
          return p.role == StepBarrier::Role::Producer && p.group == m.group;
        }))
      return false;
  }
  return true;
}

TEST(StepBarrierCount, JoinsLeavesReportsAndFinishesKeepTheCountOfLaggardsExact)
{
  std::mt19937 rng(20261217);
  const std::vector<std::string> groups{ "/r0", "/r1", "/r2" };
  for (int round = 0; round < 40; ++round)
  {
    StepBarrier b;
    std::vector<ModelMember> model;
    const double lag = 0.05 * (round % 3);
    double t = 0.0;
    for (int op = 0; op < 300; ++op)
    {
      // Now and then time moves on (the barrier recounts then; the model does not need to).
      if (rng() % 25 == 0)
      {
        t += 0.01;
        b.setTime(t);
      }
      const unsigned kind = rng() % 6;
      const std::string& group = groups[rng() % groups.size()];
      if (kind == 0 || model.empty())
      {
        const auto role = static_cast<StepBarrier::Role>(rng() % 2);
        model.push_back({ b.join("m", role, group), role, group, t, {}, 0.0, 0 });
      }
      else if (kind == 1)
      {
        const double period = 0.01 * (1 + rng() % 3);
        const int id = b.joinPeriodic("p", group, period, nullptr);
        model.push_back({ id, StepBarrier::Role::Periodic, group, t, {}, period,
                          static_cast<std::int64_t>(std::ceil(t / period - 1e-9)) });
      }
      else if (kind == 2)
      {
        const std::size_t i = rng() % model.size();
        b.leave(model[i].id);
        model.erase(model.begin() + static_cast<std::ptrdiff_t>(i));
      }
      else if (kind == 3 || kind == 4)
      {
        ModelMember& m = model[rng() % model.size()];
        const double to = t + 0.01 * (static_cast<int>(rng() % 5) - 2);
        if (m.role == StepBarrier::Role::Periodic)
        {
          b.finish(m.id, to);
          while (!m.outstanding.empty() && m.outstanding.front() <= to + 1e-12)
            m.outstanding.pop_front();
        }
        else
        {
          b.report(m.id, to);
          m.progress = std::max(m.progress, to);
        }
      }
      else
      {
        b.dispatch(t);
        for (ModelMember& m : model)
          while (m.role == StepBarrier::Role::Periodic && static_cast<double>(m.next_k) * m.period <= t + 1e-9)
            m.outstanding.push_back(static_cast<double>(m.next_k++) * m.period);
      }
      ASSERT_EQ(b.clear(t, lag), modelClear(model, t, lag)) << "round " << round << ", operation " << op;
      ASSERT_EQ(b.size(), model.size());
    }
  }
}

TEST(StepBarrierCount, AMemberThatLeavesIsGoneForEveryCall)
{
  StepBarrier b;
  const int motion = b.join("motion", StepBarrier::Role::Producer, "/r1");
  int ticks = 0;
  b.setTickHandler(motion, [&](double) { ++ticks; });
  b.leave(motion);
  b.leave(motion);  // twice: nothing happens
  b.tick(0.01);
  b.report(motion, 1.0);
  b.setTickHandler(motion, [&](double) { ++ticks; });
  b.tick(0.02);
  EXPECT_EQ(ticks, 0);
  EXPECT_EQ(b.size(), 0u);
  EXPECT_TRUE(b.clear(5.0, 0.0));
  EXPECT_EQ(b.holder(5.0, 0.0), "");
}

}  // namespace
}  // namespace romeo
