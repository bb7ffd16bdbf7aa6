// The fleet manager's scheduler: a queue's callbacks run one at a time and in order, different queues in
// parallel; removeByID keeps ros::CallbackQueue's contract; a waiting thread can lend a hand.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "romeo/ros/common/queue_call.h"
#include "romeo/ros/sim/worker_pool.h"

namespace romeo
{
namespace
{

// Waits (bounded) for a condition another thread makes true.
template <typename Pred>
bool eventually(Pred pred, double seconds = 10.0)
{
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (!pred() && std::chrono::steady_clock::now() < end)
    std::this_thread::yield();
  return pred();
}

// A gate a callback can wait at until the test opens it.
class Gate
{
public:
  void open()
  {
    std::lock_guard<std::mutex> lock(m_);
    open_ = true;
    cv_.notify_all();
  }
  void pass()
  {
    std::unique_lock<std::mutex> lock(m_);
    cv_.wait_for(lock, std::chrono::seconds(10), [&] { return open_; });
  }

private:
  std::mutex m_;
  std::condition_variable cv_;
  bool open_ = false;
};

TEST(WorkerPool, EachQueueRunsItsCallbacksInOrderOneAtATime)
{
  WorkerPool pool(3);
  const int queues = 20, per_queue = 500;
  std::vector<std::shared_ptr<SerialQueue>> q;
  std::vector<std::vector<int>> seen(queues);
  std::vector<std::atomic<int>> inside(queues);
  std::atomic<int> overlaps{ 0 }, done{ 0 };
  for (int i = 0; i < queues; ++i)
    q.push_back(pool.makeQueue());
  // Added from several threads at once, as publishers in different workers do.
  std::vector<std::thread> adders;
  for (int i = 0; i < queues; ++i)
    adders.emplace_back([&, i] {
      for (int k = 0; k < per_queue; ++k)
        queueCall(q[i].get(), 1, [&, i, k] {
          if (inside[i].fetch_add(1) != 0)
            ++overlaps;
          // Long enough for a second thread on the same queue to show up, were there one.
          volatile double x = 0.0;
          for (int j = 0; j < 2000; ++j)
            x = x + j;
          seen[i].push_back(k);
          inside[i].fetch_sub(1);
          ++done;
        });
    });
  for (std::thread& t : adders)
    t.join();
  ASSERT_TRUE(eventually([&] { return done.load() == queues * per_queue; }));
  EXPECT_EQ(overlaps.load(), 0);
  for (int i = 0; i < queues; ++i)
  {
    ASSERT_EQ(seen[i].size(), static_cast<std::size_t>(per_queue));
    for (int k = 0; k < per_queue; ++k)
      ASSERT_EQ(seen[i][k], k) << "queue " << i;
  }
}

TEST(WorkerPool, DifferentQueuesRunInParallel)
{
  WorkerPool pool(2);
  auto a = pool.makeQueue(), b = pool.makeQueue();
  Gate gate;
  std::atomic<int> started{ 0 };
  for (auto* q : { a.get(), b.get() })
    queueCall(q, 1, [&] {
      ++started;
      gate.pass();
    });
  // Both are running at once (each waits at the gate), which only two threads can do.
  EXPECT_TRUE(eventually([&] { return started.load() == 2; }));
  gate.open();
}

TEST(WorkerPool, RemoveByIdDropsQueuedCallbacksAndWaitsForARunningOne)
{
  WorkerPool pool(2);
  auto q = pool.makeQueue();
  Gate gate;
  std::atomic<bool> running{ false }, finished{ false };
  std::atomic<int> others{ 0 };
  queueCall(q.get(), 7, [&] {
    running = true;
    gate.pass();
    finished = true;
  });
  for (int k = 0; k < 5; ++k)
    queueCall(q.get(), 7, [&] { ++others; });  // same owner: dropped
  queueCall(q.get(), 8, [&] { ++others; });    // another owner: kept
  ASSERT_TRUE(eventually([&] { return running.load(); }));
  std::atomic<bool> removed{ false };
  std::thread remover([&] {
    q->removeByID(7);
    removed = true;
  });
  // removeByID must not return while owner 7's callback runs.
  for (int i = 0; i < 1000; ++i)
    std::this_thread::yield();
  EXPECT_FALSE(removed.load());
  gate.open();
  remover.join();
  EXPECT_TRUE(finished.load());
  ASSERT_TRUE(eventually([&] { return others.load() == 1; }));
}

TEST(WorkerPool, RemoveByIdFromWithinTheCallbackDoesNotWaitForItself)
{
  WorkerPool pool(1);
  auto q = pool.makeQueue();
  std::atomic<bool> after{ false };
  queueCall(q.get(), 3, [&] {
    q->removeByID(3);  // e.g. a subscription shut down from its own callback
    after = true;
  });
  EXPECT_TRUE(eventually([&] { return after.load(); }));
}

TEST(WorkerPool, AWaitingThreadCanRunTheWorkItself)
{
  WorkerPool pool(1);
  auto busy = pool.makeQueue(), q = pool.makeQueue();
  Gate gate;
  std::atomic<bool> blocked{ false };
  queueCall(busy.get(), 1, [&] {
    blocked = true;
    gate.pass();
  });
  ASSERT_TRUE(eventually([&] { return blocked.load(); }));  // the only worker is held
  std::thread::id ran_on;
  queueCall(q.get(), 1, [&] { ran_on = std::this_thread::get_id(); });
  EXPECT_TRUE(pool.helpOnce());
  EXPECT_EQ(ran_on, std::this_thread::get_id());
  EXPECT_FALSE(pool.helpOnce());  // nothing left
  gate.open();
}

TEST(WorkerPool, TryAgainCallbacksRunAgain)
{
  struct Twice : ros::CallbackInterface
  {
    std::atomic<int>* calls;
    CallResult call() override { return ++*calls < 3 ? TryAgain : Success; }
  };
  WorkerPool pool(1);
  auto q = pool.makeQueue();
  std::atomic<int> calls{ 0 };
  auto cb = boost::make_shared<Twice>();
  cb->calls = &calls;
  q->addCallback(cb, 1);
  EXPECT_TRUE(eventually([&] { return calls.load() == 3; }));
}

}  // namespace
}  // namespace romeo
