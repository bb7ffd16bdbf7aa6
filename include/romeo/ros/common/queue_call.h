// Handing a function to a nodelet's own callback queue (so it runs on the nodelet's thread, in order
// with its other callbacks).
#ifndef ROMEO_ROS_COMMON_QUEUE_CALL_H
#define ROMEO_ROS_COMMON_QUEUE_CALL_H

#include <cstdint>
#include <functional>

#include <boost/make_shared.hpp>
#include <ros/callback_queue_interface.h>

namespace romeo
{

/// A callback that runs a std::function.
class FunctionCallback : public ros::CallbackInterface
{
public:
  explicit FunctionCallback(std::function<void()> fn) : fn_(std::move(fn)) {}
  CallResult call() override
  {
    fn_();
    return Success;
  }

private:
  std::function<void()> fn_;
};

/// Queues fn on queue under owner (removeByID(owner) drops what is still queued).
inline void queueCall(ros::CallbackQueueInterface* queue, std::uint64_t owner, std::function<void()> fn)
{
  queue->addCallback(boost::make_shared<FunctionCallback>(std::move(fn)), owner);
}

}  // namespace romeo

#endif  // ROMEO_ROS_COMMON_QUEUE_CALL_H
