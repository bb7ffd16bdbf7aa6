// The registry's index (a snapshot per time, binned on a grid; owners looked up directly) changes nothing:
// for random fleets posting random trajectories, every query gives exactly what asking every body in turn
// gives (the registry as it was before the index), including queries interleaved with posts, posts that
// go back in time, the history's oldest states falling out, bodies removed, several bodies per owner.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <deque>
#include <map>
#include <random>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "romeo/core/fleet/fleet_registry.h"

namespace romeo
{
namespace
{

// The registry before the index: every body asked in turn.
class Reference
{
public:
  int add(int owner, const Eigen::Vector3d& mn, const Eigen::Vector3d& mx)
  {
    bodies_[next_] = Body{ owner, mn, mx, {} };
    return next_++;
  }
  void remove(int h) { bodies_.erase(h); }
  void post(int h, const BodyState& s)
  {
    auto& hist = bodies_.at(h).history;
    if (!hist.empty() && s.t < hist.back().t)
      hist.clear();
    hist.push_back(s);
    while (hist.size() > 128)
      hist.pop_front();
  }
  std::vector<PlacedBox> bodiesAt(double t, int skip, const Eigen::Vector3d& near, double radius) const
  {
    std::vector<PlacedBox> out;
    for (const auto& kv : bodies_)
    {
      const Body& b = kv.second;
      if (b.owner == skip || b.history.empty())
        continue;
      auto it = b.history.end();
      while (it != b.history.begin() && std::prev(it)->t >= t)
        --it;
      const BodyState& s = (it == b.history.begin()) ? b.history.front() : *std::prev(it);
      PlacedBox box;
      box.world_from_body = extrapolate(s, t);
      box.min = b.min;
      box.max = b.max;
      box.owner = b.owner;
      const Eigen::Vector3d centre = box.world_from_body * (0.5 * (b.min + b.max));
      if ((centre - near).norm() > radius + 0.5 * (b.max - b.min).norm())
        continue;
      out.push_back(box);
    }
    // In robot-id order, a robot's bodies in the order added.
    std::stable_sort(out.begin(), out.end(), [](const PlacedBox& a, const PlacedBox& b) { return a.owner < b.owner; });
    return out;
  }
  bool stateAt(int owner, double t, BodyState& out) const
  {
    for (const auto& kv : bodies_)
    {
      const Body& b = kv.second;
      if (b.owner != owner || b.history.empty())
        continue;
      auto it = b.history.end();
      while (it != b.history.begin() && std::prev(it)->t > t)
        --it;
      const BodyState& s = (it == b.history.begin()) ? b.history.front() : *std::prev(it);
      out = s;
      out.world_from_base = extrapolate(s, t);
      out.t = t;
      return true;
    }
    return false;
  }

private:
  struct Body
  {
    int owner;
    Eigen::Vector3d min, max;
    std::deque<BodyState> history;
  };
  std::map<int, Body> bodies_;
  int next_ = 0;
};

void expectSame(const std::vector<PlacedBox>& a, const std::vector<PlacedBox>& b, const std::string& what)
{
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t i = 0; i < a.size(); ++i)
  {
    ASSERT_EQ(a[i].owner, b[i].owner) << what << " box " << i;
    ASSERT_TRUE(a[i].world_from_body.matrix() == b[i].world_from_body.matrix()) << what << " box " << i;
    ASSERT_EQ(a[i].min, b[i].min) << what;
    ASSERT_EQ(a[i].max, b[i].max) << what;
  }
}

TEST(RegistryIndex, EveryQueryAnswersAsAskingEveryBody)
{
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  FleetRegistry reg;
  Reference ref;
  std::vector<std::pair<int, int>> handles;  // registry, reference
  std::vector<int> owners;
  std::vector<BodyState> states;
  const int n = 300;
  for (int i = 0; i < n; ++i)
  {
    const Eigen::Vector3d mn(-0.4 - 0.3 * std::fabs(u(rng)), -0.7, 0.0), mx(2.2, 0.7, 2.0);
    const int owner = i % 97 == 5 ? owners[0] : i;  // a few owners with two bodies
    handles.emplace_back(reg.add(owner, mn, mx), ref.add(owner, mn, mx));
    owners.push_back(owner);
    BodyState s;
    s.world_from_base = Eigen::Translation3d(200.0 * u(rng), 200.0 * u(rng), 0.0) *
                        Eigen::AngleAxisd(M_PI * u(rng), Eigen::Vector3d::UnitZ());
    s.speed = 3.0 * u(rng);
    s.yaw_rate = 0.5 * u(rng);
    states.push_back(s);
  }
  std::size_t answers = 0, nonempty = 0;
  for (int step = 0; step < 400; ++step)
  {
    const double t = 1.0 + 0.01 * step;
    for (int i = 0; i < n; ++i)
    {
      if ((i % 13 == 0 && step % 2 == 1) || (i == 10 && step > 300))
        continue;  // some bodies skip steps ("strictly before" reaches further back); one is gone
      BodyState& s = states[i];
      s.world_from_base = extrapolate(s, t);
      s.t = t;
      if (step == 250 && i == 3)
        s.t = 0.5;  // one body's time goes back (a restart)
      reg.post(handles[i].first, s);
      ref.post(handles[i].second, s);
      s.t = t;
    }
    if (step == 300)
    {
      reg.remove(handles[10].first);
      ref.remove(handles[10].second);
    }
    if (step == 200)
    {
      // A vehicle joins late: asked about before its first state, and again after it.
      const Eigen::Vector3d mn(-0.5, -0.5, 0.0), mx(0.5, 0.5, 1.0);
      const int late[2] = { reg.add(5000, mn, mx), ref.add(5000, mn, mx) };
      const Eigen::Vector3d here = states[0].world_from_base.translation();
      expectSame(reg.bodiesAt(t - 0.1, -1, here, 30.0), ref.bodiesAt(t - 0.1, -1, here, 30.0), "before joining");
      BodyState s = states[0];
      reg.post(late[0], s);
      ref.post(late[1], s);
      const std::vector<PlacedBox> after = reg.bodiesAt(t - 0.1, -1, here, 30.0);
      expectSame(after, ref.bodiesAt(t - 0.1, -1, here, 30.0), "after joining");
      EXPECT_TRUE(std::any_of(after.begin(), after.end(), [](const PlacedBox& b) { return b.owner == 5000; }));
    }
    // Sensors ask about the last few epochs (as far back as the clock's lag), and once far back.
    for (int q = 0; q < 12; ++q)
    {
      const double back = q == 11 ? 2.5 : 0.01 * (rng() % 25);
      const double qt = std::round((t - back) * 10.0) / 10.0 + (q % 3 == 0 ? 0.005 : 0.0);
      const int i = static_cast<int>(rng() % n);
      const Eigen::Vector3d near = states[i].world_from_base.translation() + Eigen::Vector3d(u(rng), u(rng), 0.0);
      // 120 m: about as many cells as bodies, the most a query looks up one by one (more: every body),
      // so that cells sharing a bucket of the snapshot's hash are among them.
      const double radius = q % 4 == 0 ? 9.0 : (q == 7 ? 1e4 : (q == 5 ? 120.0 : 30.0));
      const std::vector<PlacedBox> got = reg.bodiesAt(qt, owners[i], near, radius);
      expectSame(got, ref.bodiesAt(qt, owners[i], near, radius), "step " + std::to_string(step));
      nonempty += !got.empty();
      BodyState a, b;
      const int owner = owners[rng() % n];
      ASSERT_EQ(reg.stateAt(owner, qt, a), ref.stateAt(owner, qt, b));
      ASSERT_TRUE(a.world_from_base.matrix() == b.world_from_base.matrix());
      ++answers;
    }
  }
  EXPECT_GT(nonempty, answers / 4);  // the queries found bodies (not a fleet spread too thin)
  BodyState none;
  EXPECT_FALSE(reg.stateAt(123456, 1.0, none));
}

TEST(RegistryIndex, SmallFleetsAnswerAsAskingEveryBody)
{
  // A few bodies close together and queries whose cells are about as many as the bodies: the snapshot's
  // buckets are few then, so cells of one query share them; still each body within reach once.
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::size_t nonempty = 0;
  for (int trial = 0; trial < 400; ++trial)
  {
    FleetRegistry reg;
    Reference ref;
    const int n = 1 + trial % 8;
    for (int i = 0; i < n; ++i)
    {
      const Eigen::Vector3d mn(-0.4, -0.7, 0.0), mx(2.2, 0.7, 2.0);
      const int h[2] = { reg.add(i, mn, mx), ref.add(i, mn, mx) };
      BodyState s;
      s.world_from_base = Eigen::Translation3d(30.0 * u(rng), 30.0 * u(rng), 0.0) *
                          Eigen::AngleAxisd(M_PI * u(rng), Eigen::Vector3d::UnitZ());
      reg.post(h[0], s);
      ref.post(h[1], s);
    }
    for (int q = 0; q < 20; ++q)
    {
      const Eigen::Vector3d near(30.0 * u(rng), 30.0 * u(rng), 0.0);
      const double radius = 12.0 * (1.0 + u(rng));
      const std::vector<PlacedBox> got = reg.bodiesAt(1.0, -1, near, radius);
      expectSame(got, ref.bodiesAt(1.0, -1, near, radius), "trial " + std::to_string(trial));
      nonempty += !got.empty();
    }
  }
  EXPECT_GT(nonempty, 1000u);
}

TEST(RegistryIndex, LosingTheOldestStateIsSeenWhenALaterTimeWasAskedToo)
{
  // A body whose history is full loses its oldest state with every post; a snapshot of a time before its
  // second-oldest state was placed from the oldest one and must not outlive it, also when the post comes
  // after a query about a later time (one ahead of this body). Its states are not each other extrapolated,
  // so the oldest and the next one place it differently.
  FleetRegistry reg;
  Reference ref;
  const Eigen::Vector3d mn(-0.4, -0.7, 0.0), mx(2.2, 0.7, 2.0);
  const int h[2] = { reg.add(1, mn, mx), ref.add(1, mn, mx) };
  for (int k = 0; k < 140; ++k)
  {
    BodyState s;
    s.t = 0.01 * k;
    s.speed = 1.0 + 0.1 * k;
    s.world_from_base = Eigen::Isometry3d(Eigen::Translation3d(0.05 * k + 0.001 * k * k, 0.0, 0.0));
    reg.post(h[0], s);
    ref.post(h[1], s);
    for (const double t : { 0.0, s.t + 0.5 })  // before the history, and ahead of the body
      expectSame(reg.bodiesAt(t, -1, Eigen::Vector3d::Zero(), 1e3), ref.bodiesAt(t, -1, Eigen::Vector3d::Zero(), 1e3),
                 "post " + std::to_string(k) + ", asked about " + std::to_string(t));
  }
}

TEST(RegistryIndex, ConcurrentPostsAndQueriesStayConsistent)
{
  // Two threads post a moving fleet while two others ask: every answer has one box per other vehicle
  // within reach, at the time asked (no torn states, no crash).
  FleetRegistry reg;
  const int n = 60;
  std::vector<int> h;
  for (int i = 0; i < n; ++i)
    h.push_back(reg.add(i, Eigen::Vector3d(-0.5, -0.5, 0), Eigen::Vector3d(0.5, 0.5, 1)));
  std::atomic<bool> stop{ false };
  std::atomic<int> bad{ 0 };
  auto poster = [&](int first) {
    for (int k = 0; k < 3000 && !stop; ++k)
      for (int i = first; i < n; i += 2)
      {
        BodyState s;
        s.t = 0.01 * k;
        s.world_from_base = Eigen::Isometry3d(Eigen::Translation3d(i * 2.0, 0.0, 0.0));
        reg.post(h[i], s);
      }
  };
  auto asker = [&] {
    for (int k = 0; k < 2000; ++k)
    {
      const auto boxes = reg.bodiesAt(0.01 * (k % 50), 0, Eigen::Vector3d(0, 0, 0), 1000.0);
      for (const PlacedBox& b : boxes)
        if (std::fabs(b.world_from_body.translation().x() - 2.0 * b.owner) > 1e-12)
          ++bad;
    }
  };
  std::thread p0(poster, 0), p1(poster, 1), a0(asker), a1(asker);
  a0.join();
  a1.join();
  stop = true;
  p0.join();
  p1.join();
  EXPECT_EQ(bad.load(), 0);
}

TEST(RegistryIndex, AHeldViewKeepsItsBodiesWhileLaterSnapshotsReuseMemory)
{
  // Snapshots dropped from the cache lend their memory to later ones; one still held by a view (the
  // collision check reads its bodies in place) must not be among them, however many times are asked
  // meanwhile (more than the cache keeps).
  FleetRegistry reg;
  const int n = 20;
  std::vector<int> h;
  for (int i = 0; i < n; ++i)
    h.push_back(reg.add(i, Eigen::Vector3d(-0.5, -0.5, 0), Eigen::Vector3d(0.5, 0.5, 1)));
  auto post = [&](double t) {
    for (int i = 0; i < n; ++i)
    {
      BodyState s;
      s.t = t;
      s.world_from_base = Eigen::Isometry3d(Eigen::Translation3d(3.0 * i + 100.0 * t, 0.0, 0.0));
      reg.post(h[i], s);
    }
  };
  post(0.0);
  TrackView held;
  reg.tracksNear(0.01, -1, Eigen::Vector3d::Zero(), 1e3, held);
  ASSERT_EQ(held.size(), static_cast<std::size_t>(n));
  TrackView other;
  for (int k = 1; k < 200; ++k)
  {
    post(0.01 * k);
    reg.tracksNear(0.01 * k + 0.01, -1, Eigen::Vector3d::Zero(), 1e3, other);
    other.clear();  // dropped: its memory may serve again
    ASSERT_EQ(reg.bodiesAt(0.01 * k + 0.005, -1, Eigen::Vector3d(1e4, 0, 0), 1.0).size(), 0u);
  }
  for (int i = 0; i < n; ++i)
  {
    ASSERT_EQ(held[i].owner, i);
    EXPECT_EQ(held[i].state.t, 0.0) << i;
    EXPECT_EQ(held[i].state.world_from_base.translation().x(), 3.0 * i) << i;
  }
  // And the answers at later times are those of their own time.
  reg.tracksNear(2.0, -1, Eigen::Vector3d::Zero(), 1e4, other);
  ASSERT_EQ(other.size(), static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i)
    EXPECT_DOUBLE_EQ(other[i].state.world_from_base.translation().x(), 3.0 * i + 100.0 * 1.99) << i;
}

TEST(RegistryIndex, ThreadsAskingTheSameNewTimeGetTheSameAnswer)
{
  // Four threads ask about each new time at once (one builds, the others wait for it or find it): every
  // answer is the fleet at that time.
  FleetRegistry reg;
  const int n = 50;
  std::vector<int> h;
  for (int i = 0; i < n; ++i)
    h.push_back(reg.add(i, Eigen::Vector3d(-0.5, -0.5, 0), Eigen::Vector3d(0.5, 0.5, 1)));
  for (int k = 0; k < 130; ++k)
    for (int i = 0; i < n; ++i)
    {
      BodyState s;
      s.t = 0.01 * k;
      s.world_from_base = Eigen::Isometry3d(Eigen::Translation3d(2.0 * i, 0.01 * k, 0.0));
      reg.post(h[i], s);
    }
  std::atomic<int> bad{ 0 };
  auto asker = [&](int self) {
    TrackView view;
    for (int k = 3; k < 129; ++k)
    {
      reg.tracksNear(0.01 * k + 0.001, self, Eigen::Vector3d(2.0 * self, 0, 0), 5.0, view);
      // Within 5 m of vehicle `self` (2 m apart, boxes of 0.87 m reach): the two on either side, twice.
      std::size_t want = 0;
      for (int i = 0; i < n; ++i)
        want += i != self && std::abs(2.0 * (i - self)) <= 5.0 + std::sqrt(0.75) ? 1 : 0;
      if (view.size() != want)
        ++bad;
      for (std::size_t j = 0; j < view.size(); ++j)
        if (view[j].state.t != 0.01 * k || view[j].state.world_from_base.translation().y() != 0.01 * k)
          ++bad;
    }
  };
  std::thread a0(asker, 10), a1(asker, 20), a2(asker, 30), a3(asker, 40);
  a0.join();
  a1.join();
  a2.join();
  a3.join();
  EXPECT_EQ(bad.load(), 0);
}

}  // namespace
}  // namespace romeo
