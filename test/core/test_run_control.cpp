// RunControl (pause, resume, step N) against a clock thread that counts its ticks, without a master.
#include <gtest/gtest.h>

#include <atomic>
#include <optional>
#include <thread>

#include "romeo/core/common/config_check.h"
#include "romeo/core/control/run_control.h"

namespace romeo
{
namespace
{

/// A clock as SimClock runs one: decide(k), complete tick k, hold if told, go on to k + 1.
class FakeClock
{
public:
  explicit FakeClock(RunControl& control, bool start = true) : control_(control)
  {
    if (start)
      begin();
  }
  ~FakeClock()
  {
    stop_ = true;
    if (thread_.joinable())
      thread_.join();
  }
  void begin()
  {
    thread_ = std::thread([this] {
      for (std::int64_t k = 0; !stop_; ++k)
      {
        const bool holds = control_.decide(k);
        completed_ = k;  // tick k is done (what a vehicle would publish at k is out)
        const RunControl::Release r = holds ? control_.hold(k, stop_) : RunControl::Release::Run;
        if (r == RunControl::Release::Stop)
          return;
        if (r == RunControl::Release::Reset)
        {
          // The simulation's components are rebuilt here; the new run counts its ticks from 0.
          seed_ = control_.resetSeed();
          ++runs_;
          completed_ = -1;
          k = -1;
          control_.restarted(problems_);
        }
        std::this_thread::sleep_for(std::chrono::microseconds(100));
      }
    });
  }
  std::int64_t completed() const { return completed_; }
  int runs() const { return runs_; }
  std::optional<std::uint64_t> seed() const { return seed_; }
  void failRestartWith(const std::string& problems) { problems_ = problems; }

private:
  RunControl& control_;
  std::atomic<bool> stop_{ false };
  std::atomic<std::int64_t> completed_{ -1 };
  std::atomic<int> runs_{ 0 };
  std::optional<std::uint64_t> seed_;  // written by the clock thread before restarted(), read after reset()
  std::string problems_;
  std::thread thread_;
};

RunControlConfig shortTimeout()
{
  RunControlConfig c;
  c.control_timeout = 2.0;  // wall s: a request that never completes fails the test instead of hanging it
  return c;
}

/// Polls pred (called until it returns true, never after) for up to 5 s of wall time.
template <typename Pred>
bool eventually(Pred pred)
{
  for (int i = 0; i < 5000; ++i)
  {
    if (pred())
      return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return false;
}

TEST(RunControl, PauseHoldsAtTheTickItAnswersAndNoTickFollows)
{
  RunControl control;
  FakeClock clock(control);
  ASSERT_TRUE(eventually([&] { return clock.completed() > 20; }));
  const RunControl::Answer a = control.pause();
  ASSERT_TRUE(a.ok) << a.message;
  EXPECT_TRUE(control.held());
  EXPECT_EQ(clock.completed(), a.held);
  // Held: nothing moves (a bounded look, the clock would tick every 0.1 ms).
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_EQ(clock.completed(), a.held);
  const RunControl::Answer again = control.pause();
  EXPECT_TRUE(again.ok);
  EXPECT_EQ(again.held, a.held);
  EXPECT_EQ(again.message, "already held");
}

TEST(RunControl, StepNHoldsExactlyNTicksLater)
{
  RunControl control;
  FakeClock clock(control);
  const RunControl::Answer p = control.pause();
  ASSERT_TRUE(p.ok) << p.message;
  for (std::int64_t n : { 1, 7, 100, 1 })
  {
    const std::int64_t before = clock.completed();
    const RunControl::Answer s = control.step(n);
    ASSERT_TRUE(s.ok) << s.message;
    EXPECT_EQ(s.from, before);
    EXPECT_EQ(s.held, before + n);
    EXPECT_EQ(clock.completed(), before + n);
    EXPECT_TRUE(control.held());
  }
  const RunControl::Answer zero = control.step(0);
  ASSERT_TRUE(zero.ok);
  EXPECT_EQ(zero.held, clock.completed());
  EXPECT_FALSE(control.step(-1).ok);
}

TEST(RunControl, StepOnARunningClockCountsFromWhereAPauseWouldHold)
{
  RunControl control;
  FakeClock clock(control);
  ASSERT_TRUE(eventually([&] { return clock.completed() > 5; }));
  const RunControl::Answer s = control.step(50);
  ASSERT_TRUE(s.ok) << s.message;
  EXPECT_GE(s.from, 5);
  EXPECT_EQ(s.held, s.from + 50);
  EXPECT_EQ(clock.completed(), s.held);
}

TEST(RunControl, AStepAskedBetweenAPausesDecisionAndItsHoldCountsFromThatHold)
{
  RunControl control;
  std::atomic<bool> stop{ false };
  std::int64_t k = 0;
  ASSERT_FALSE(control.decide(k));
  RunControl::Answer p, s;
  std::thread pauser([&] { p = control.pause(); });
  EXPECT_TRUE(eventually([&] { return control.decide(++k); }));  // tick k holds once complete
  const std::int64_t paused = k;
  std::thread stepper([&] { s = control.step(3); });
  EXPECT_TRUE(eventually([&] { return control.holdsAt() == paused + 3; })) << control.holdsAt();
  pauser.join();
  EXPECT_FALSE(p.ok);  // superseded by the step, which moved the hold
  // The clock reaches the hold of tick k, is let go at once, and holds 3 ticks later.
  std::thread clock([&] {
    control.hold(paused, stop);
    for (std::int64_t i = paused + 1; i <= paused + 10; ++i)
      if (control.decide(i))
      {
        control.hold(i, stop);
        return;
      }
  });
  stepper.join();
  EXPECT_TRUE(s.ok) << s.message;
  EXPECT_EQ(s.from, paused);
  EXPECT_EQ(s.held, paused + 3);
  control.shutdown();
  clock.join();
}

TEST(RunControl, ResumeLetsTheClockRunAndIsIdempotent)
{
  RunControl control;
  FakeClock clock(control);
  const RunControl::Answer p = control.pause();
  ASSERT_TRUE(p.ok);
  const RunControl::Answer r = control.resume();
  EXPECT_TRUE(r.ok);
  EXPECT_EQ(r.message, "resumed from tick " + std::to_string(p.held));
  EXPECT_EQ(r.from, p.held);
  ASSERT_TRUE(eventually([&] { return clock.completed() > p.held + 10; }));
  EXPECT_FALSE(control.held());
  const RunControl::Answer again = control.resume();
  EXPECT_TRUE(again.ok);
  EXPECT_EQ(again.message, "already running");
}

TEST(RunControl, PauseBeforeTheClockStartsHoldsAtTheFirstTick)
{
  RunControl control;
  FakeClock clock(control, false);
  RunControl::Answer a;
  std::thread asker([&] { a = control.pause(); });
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  clock.begin();
  asker.join();
  ASSERT_TRUE(a.ok) << a.message;
  EXPECT_EQ(a.held, 0);
  EXPECT_EQ(clock.completed(), 0);
}

TEST(RunControl, AClockThatMakesNoProgressIsAnsweredAfterTheTimeoutAndTheRequestStays)
{
  RunControlConfig c;
  c.control_timeout = 0.2;
  RunControl control(c);
  FakeClock clock(control, false);
  const auto t0 = std::chrono::steady_clock::now();
  const RunControl::Answer a = control.pause();
  const double waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_FALSE(a.ok);
  EXPECT_NE(a.message.find("control_timeout"), std::string::npos) << a.message;
  EXPECT_GE(waited, 0.2);
  // The pause stays requested: the clock, once it starts, holds at its first tick.
  clock.begin();
  ASSERT_TRUE(eventually([&] { return control.held(); }));
  EXPECT_EQ(clock.completed(), 0);
}

TEST(RunControl, AStepThatWaitsLongerThanTheTimeoutWhileTheClockMovesSucceeds)
{
  RunControlConfig c;
  c.control_timeout = 0.2;
  RunControl control(c);
  FakeClock clock(control);
  ASSERT_TRUE(control.pause().ok);
  // 5000 ticks of >= 0.1 ms each: longer than the timeout, but the clock makes progress all along.
  const RunControl::Answer s = control.step(5000);
  ASSERT_TRUE(s.ok) << s.message;
  EXPECT_EQ(clock.completed(), s.from + 5000);
}

TEST(RunControl, AResumeSupersedesAWaitingStep)
{
  RunControlConfig c;
  c.control_timeout = 5.0;
  RunControl control(c);
  FakeClock clock(control);
  ASSERT_TRUE(control.pause().ok);
  RunControl::Answer s;
  std::atomic<bool> answered{ false };
  std::thread asker([&] {
    s = control.step(1000000000);
    answered = true;
  });
  EXPECT_TRUE(eventually([&] { return !control.held(); }));
  EXPECT_TRUE(control.resume().ok);
  // Bounded: a step the resume did not cancel would wait for its billion ticks.
  EXPECT_TRUE(eventually([&] { return answered.load(); })) << "the step still waits after the resume";
  control.shutdown();
  asker.join();
  EXPECT_FALSE(s.ok);
  EXPECT_NE(s.message.find("resumed"), std::string::npos) << s.message;
}

TEST(RunControl, ShutdownWakesTheClockAndTheRequests)
{
  RunControl control;
  std::atomic<bool> stop{ false };
  bool released = true;
  std::int64_t k = 0;
  ASSERT_FALSE(control.decide(k));
  RunControl::Answer a;
  std::thread asker([&] { a = control.pause(); });
  // The clock ticks on until the pause is in: it holds after the next tick decided.
  EXPECT_TRUE(eventually([&] { return control.decide(++k); }));
  std::thread clock([&] { released = control.hold(k, stop) == RunControl::Release::Run; });
  EXPECT_TRUE(eventually([&] { return control.held(); }));
  asker.join();
  EXPECT_TRUE(a.ok);
  EXPECT_EQ(a.held, k);
  control.shutdown();
  clock.join();
  EXPECT_FALSE(released);
  EXPECT_FALSE(control.step(3).ok);
}

TEST(RunControl, ResetOfARunningClockStartsOverAndHoldsAtItsFirstTick)
{
  RunControl control(shortTimeout());
  FakeClock clock(control);
  ASSERT_TRUE(eventually([&] { return clock.completed() > 20; }));
  const RunControl::Answer a = control.reset(std::uint64_t{ 42 });
  ASSERT_TRUE(a.ok) << a.message;
  EXPECT_EQ(a.held, 0);
  EXPECT_EQ(clock.runs(), 1);
  ASSERT_TRUE(clock.seed().has_value());
  EXPECT_EQ(*clock.seed(), 42u);
  // Held at the new run's tick 0: nothing after it went out, and it stays so.
  EXPECT_TRUE(control.held());
  EXPECT_EQ(clock.completed(), 0);
  // step counts from the new run's tick 0.
  const RunControl::Answer s = control.step(5);
  ASSERT_TRUE(s.ok) << s.message;
  EXPECT_EQ(s.from, 0);
  EXPECT_EQ(s.held, 5);
  EXPECT_EQ(clock.completed(), 5);
}

TEST(RunControl, ResetOfAPausedClockWithoutASeedKeepsTheSeedInForce)
{
  RunControl control(shortTimeout());
  FakeClock clock(control);
  ASSERT_TRUE(control.step(30).ok);
  const RunControl::Answer a = control.reset(std::nullopt);
  ASSERT_TRUE(a.ok) << a.message;
  EXPECT_EQ(clock.runs(), 1);
  EXPECT_FALSE(clock.seed().has_value());
  EXPECT_EQ(clock.completed(), 0);
  // A resume lets the new run go on.
  control.resume();
  EXPECT_TRUE(eventually([&] { return clock.completed() > 10; }));
}

TEST(RunControl, AResetThatCouldNotRebuildEverythingSaysWhat)
{
  RunControl control(shortTimeout());
  FakeClock clock(control);
  clock.failRestartWith("/romeo1/laser: world file gone");
  const RunControl::Answer a = control.reset(std::uint64_t{ 1 });
  EXPECT_FALSE(a.ok);
  EXPECT_NE(a.message.find("/romeo1/laser: world file gone"), std::string::npos) << a.message;
  EXPECT_EQ(clock.runs(), 1);
}

TEST(RunControlConfig, RejectsANonPositiveTimeoutNamingIt)
{
  RunControlConfig c;
  c.control_timeout = 0.0;
  try
  {
    c.validate();
    FAIL() << "accepted control_timeout 0";
  }
  catch (const ConfigError& e)
  {
    EXPECT_NE(std::string(e.what()).find("control_timeout"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace romeo
