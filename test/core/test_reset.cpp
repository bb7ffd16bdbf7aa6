// What a reset of the simulation relies on in the core (docs/topics.md#run-time-control): the registry of
// resettable components (ResetHooks: load order, the seed in force, failures named) and the barrier starting
// over (StepBarrier::restart: every member has completed the start time again, periodic members and external
// participants owe their times from it, and components rebuilt before the next start are not late).
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "romeo/core/control/reset_hooks.h"
#include "romeo/core/time/step_barrier.h"

namespace romeo
{
namespace
{
using Role = StepBarrier::Role;

TEST(ResetHooks, RebuildsInLoadOrderWithTheSeedInForceAndNamesFailures)
{
  ResetHooks hooks;
  std::vector<std::string> calls;
  auto record = [&calls](const std::string& name) {
    return [&calls, name](const std::optional<std::uint64_t>& seed) {
      calls.push_back(name + ":" + (seed ? std::to_string(*seed) : std::string("launch")));
    };
  };
  hooks.add("/romeo1/motion", record("motion"));
  const int laser = hooks.add("/romeo1/laser", record("laser"));
  hooks.add("/romeo1/gps", [](const std::optional<std::uint64_t>&) { throw std::runtime_error("world file gone"); });
  EXPECT_EQ(hooks.size(), 3u);

  EXPECT_EQ(hooks.resetAll(std::nullopt), std::vector<std::string>{ "/romeo1/gps: world file gone" });
  EXPECT_EQ(calls, (std::vector<std::string>{ "motion:launch", "laser:launch" }));
  EXPECT_FALSE(hooks.seed().has_value());

  calls.clear();
  hooks.resetAll(std::uint64_t{ 7 });
  EXPECT_EQ(calls, (std::vector<std::string>{ "motion:7", "laser:7" }));
  // A reset without a seed keeps the last one given.
  calls.clear();
  hooks.remove(laser);
  hooks.resetAll(std::nullopt);
  EXPECT_EQ(calls, (std::vector<std::string>{ "motion:7" }));
  ASSERT_TRUE(hooks.seed().has_value());
  EXPECT_EQ(*hooks.seed(), 7u);
}

TEST(StepBarrierRestart, EveryMemberStartsOverAtTheStartTime)
{
  StepBarrier b;
  b.setTime(1.0);
  std::vector<double> steps, samples;
  const int motion = b.join("motion", Role::Producer, "/r1", [&](double t) { steps.push_back(t); });
  const int gps = b.joinPeriodic("gps", "/r1", 0.2, [&](double t) { samples.push_back(t); });
  const int guidance = b.joinExternal("/guidance", 0.05, 0.05);
  b.start(1.0);
  // The run goes to 2.0 s: every member has done its part.
  for (int k = 1; k <= 100; ++k)
  {
    const double t = 1.0 + 0.01 * k;
    b.setTime(t);
    b.tick(t);
    b.report(motion, t);
    b.dispatch(t);
  }
  for (double e : samples)
    b.finish(gps, e);
  b.report(guidance, 1.95);
  ASSERT_TRUE(b.clear(2.0, 0.05));

  b.restart(1.0);
  EXPECT_DOUBLE_EQ(b.time(), 1.0);
  // The producer has completed 1.0 again and must step 1.01 next.
  EXPECT_TRUE(b.clear(1.0, 0.2));
  steps.clear();
  b.tick(1.01);
  EXPECT_EQ(steps, std::vector<double>{ 1.01 });
  for (int k = 1; k <= 5; ++k)
    b.report(motion, 1.0 + 0.01 * k);
  // The vehicle is at 1.05; the guidance owes its answer to 1.0 s of the new run (its answer to 1.95 s was the
  // old run's), and the clock waits for it.
  EXPECT_FALSE(b.clear(1.05, 0.0)) << "an answer of the old run counted for the new one";
  b.report(guidance, 1.0);
  EXPECT_TRUE(b.clear(1.05, 0.0));
  // The GPS is handed 1.0 s again, as at the first start.
  samples.clear();
  b.dispatch(1.0);
  EXPECT_EQ(samples, std::vector<double>{ 1.0 });
  // A component rebuilt between restart() and start() is not late.
  b.join("motion (rebuilt)", Role::Producer, "/r1", [](double) {});
  b.start(1.0);
  EXPECT_TRUE(b.takeLateJoins().empty());
}

}  // namespace
}  // namespace romeo
