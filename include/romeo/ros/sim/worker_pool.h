// The fleet manager's scheduler: every nodelet gets a SerialQueue (a ros::CallbackQueueInterface whose
// callbacks run one at a time, in order, as a nodelet's single-threaded queue does), and a few worker
// threads run whichever queues have work, taking the next one themselves as soon as they finish.
//
// Why not nodelet's own CallbackQueueManager: there, every callback a queue receives is handed to one
// manager thread, which hands it to a worker: two thread hand-overs, each a futex wake-up and a context
// switch, per message (about 480 per vehicle and simulated second in a fleet with consumers). Here a
// callback added while the workers are busy costs a push onto a list; a worker that runs dry spins
// briefly before it sleeps, and only a sleeping worker is woken. A thread that waits for the fleet (the
// lockstep clock) can also lend a hand (helpOnce()).
#ifndef ROMEO_ROS_SIM_WORKER_POOL_H
#define ROMEO_ROS_SIM_WORKER_POOL_H

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include <ros/callback_queue_interface.h>

namespace romeo
{

class WorkerPool;

/// Callbacks of one owner (a nodelet), run one at a time in the order added, by any of the pool's threads.
class SerialQueue : public ros::CallbackQueueInterface, public std::enable_shared_from_this<SerialQueue>
{
public:
  explicit SerialQueue(WorkerPool& pool) : pool_(pool) {}

  void addCallback(const ros::CallbackInterfacePtr& callback, uint64_t owner_id = 0) override;
  /// Drops the queued callbacks of owner_id and, unless called from it, waits for a running one to end
  /// (ros::CallbackQueue's contract: nothing of that owner runs once this returns).
  void removeByID(uint64_t owner_id) override;

  /// Runs up to max callbacks; true when more are queued (the caller reschedules the queue).
  bool run(std::size_t max);

private:
  WorkerPool& pool_;
  std::mutex mutex_;
  std::condition_variable idle_;
  std::deque<std::pair<ros::CallbackInterfacePtr, std::uint64_t>> callbacks_;
  bool scheduled_ = false;  ///< on the pool's ready list, or running
  bool running_ = false;
  std::uint64_t running_owner_ = 0;
  std::thread::id running_thread_;
};

/// Worker threads for SerialQueues.
class WorkerPool
{
public:
  /// threads >= 1.
  explicit WorkerPool(std::size_t threads);
  /// Stops and joins the threads (queued callbacks are not run).
  ~WorkerPool();
  /// The same, earlier (idempotent): afterwards nothing runs the queues.
  void stop();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  /// A new queue; it must not outlive the pool.
  std::shared_ptr<SerialQueue> makeQueue();
  /// Runs one ready queue's callbacks on the calling thread; false when none was ready.
  bool helpOnce();
  std::size_t threads() const { return threads_.size(); }

private:
  friend class SerialQueue;
  /// q has callbacks and is not scheduled: put it on the ready list.
  void ready(std::shared_ptr<SerialQueue> q);
  std::shared_ptr<SerialQueue> take(std::unique_lock<std::mutex>& lock);
  void runQueue(std::shared_ptr<SerialQueue> q);
  void work();

  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<std::shared_ptr<SerialQueue>> ready_;
  std::atomic<std::size_t> pending_{ 0 };  ///< ready_.size(), for spinning threads
  std::size_t sleeping_ = 0;
  bool stop_ = false;
  std::vector<std::thread> threads_;
};

}  // namespace romeo

#endif  // ROMEO_ROS_SIM_WORKER_POOL_H
