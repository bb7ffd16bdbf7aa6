#include "romeo/ros/sim/worker_pool.h"

#include <algorithm>
#include <chrono>

namespace romeo
{
namespace
{
// Callbacks one queue runs before the worker moves on to the next ready queue (fairness).
constexpr std::size_t kBatch = 16;
// How long a worker that ran out of work keeps looking before it sleeps: about one lockstep tick of a
// small fleet flat out, so that a busy simulation never pays for a wake-up.
constexpr std::chrono::microseconds kSpin(50);
}  // namespace

void SerialQueue::addCallback(const ros::CallbackInterfacePtr& callback, uint64_t owner_id)
{
  {
    std::lock_guard<std::mutex> lock(mutex_);
    callbacks_.emplace_back(callback, owner_id);
    if (scheduled_)
      return;  // a thread has it, or it is on the ready list
    scheduled_ = true;
  }
  pool_.ready(shared_from_this());
}

void SerialQueue::removeByID(uint64_t owner_id)
{
  std::unique_lock<std::mutex> lock(mutex_);
  callbacks_.erase(std::remove_if(callbacks_.begin(), callbacks_.end(),
                                  [&](const auto& c) { return c.second == owner_id; }),
                   callbacks_.end());
  if (running_thread_ == std::this_thread::get_id())
    return;  // from within the running callback: it ends when it returns
  idle_.wait(lock, [&] { return !(running_ && running_owner_ == owner_id); });
}

bool SerialQueue::run(std::size_t max)
{
  for (std::size_t n = 0; n < max; ++n)
  {
    ros::CallbackInterfacePtr cb;
    std::uint64_t owner;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (callbacks_.empty())
      {
        scheduled_ = false;
        return false;
      }
      cb = std::move(callbacks_.front().first);
      owner = callbacks_.front().second;
      callbacks_.pop_front();
      running_ = true;
      running_owner_ = owner;
      running_thread_ = std::this_thread::get_id();
    }
    const ros::CallbackInterface::CallResult result = cb->call();
    std::lock_guard<std::mutex> lock(mutex_);
    running_ = false;
    running_thread_ = std::thread::id();
    if (result == ros::CallbackInterface::TryAgain)
      callbacks_.emplace_back(std::move(cb), owner);
    idle_.notify_all();
  }
  std::lock_guard<std::mutex> lock(mutex_);
  if (callbacks_.empty())
  {
    scheduled_ = false;
    return false;
  }
  return true;
}

WorkerPool::WorkerPool(std::size_t threads)
{
  for (std::size_t i = 0; i < std::max<std::size_t>(1, threads); ++i)
    threads_.emplace_back(&WorkerPool::work, this);
}

WorkerPool::~WorkerPool()
{
  stop();
}

void WorkerPool::stop()
{
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (std::thread& t : threads_)
    if (t.joinable())
      t.join();
}

std::shared_ptr<SerialQueue> WorkerPool::makeQueue()
{
  return std::make_shared<SerialQueue>(*this);
}

void WorkerPool::ready(std::shared_ptr<SerialQueue> q)
{
  bool wake = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ready_.push_back(std::move(q));
    pending_.store(ready_.size(), std::memory_order_release);
    wake = sleeping_ > 0;
  }
  if (wake)
    wake_.notify_one();
}

std::shared_ptr<SerialQueue> WorkerPool::take(std::unique_lock<std::mutex>&)
{
  std::shared_ptr<SerialQueue> q = std::move(ready_.front());
  ready_.pop_front();
  pending_.store(ready_.size(), std::memory_order_release);
  return q;
}

void WorkerPool::runQueue(std::shared_ptr<SerialQueue> q)
{
  if (q->run(kBatch))
  {
    // More to do: to the back of the list, behind the queues that waited meanwhile.
    std::lock_guard<std::mutex> lock(mutex_);
    ready_.push_back(std::move(q));
    pending_.store(ready_.size(), std::memory_order_release);
  }
}

bool WorkerPool::helpOnce()
{
  std::shared_ptr<SerialQueue> q;
  {
    std::unique_lock<std::mutex> lock(mutex_);
    if (ready_.empty() || stop_)
      return false;
    q = take(lock);
  }
  runQueue(std::move(q));
  return true;
}

void WorkerPool::work()
{
  for (;;)
  {
    std::shared_ptr<SerialQueue> q;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      if (ready_.empty() && !stop_)
      {
        // Keep looking for a moment before sleeping (see kSpin).
        lock.unlock();
        const auto until = std::chrono::steady_clock::now() + kSpin;
        while (pending_.load(std::memory_order_acquire) == 0 && std::chrono::steady_clock::now() < until)
          std::this_thread::yield();
        lock.lock();
        ++sleeping_;
        wake_.wait(lock, [&] { return stop_ || !ready_.empty(); });
        --sleeping_;
      }
      if (stop_)
        return;
      q = take(lock);
    }
    runQueue(std::move(q));
  }
}

}  // namespace romeo
