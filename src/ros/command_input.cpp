#include "romeo/ros/command_input.h"

#include <algorithm>

#include "romeo/core/step_barrier.h"

namespace romeo
{
namespace
{
// Commands stamped further ahead than this are refused: a clock that far off is a fault, not a plan.
constexpr double kMaxScheduleAhead = 10.0;  // s
constexpr std::size_t kMaxScheduled = 1000;
}  // namespace

CommandInput::CommandInput(ros::NodeHandle nh, const VehicleConfig& vehicle, double cmd_timeout,
                           const std::string& log_name)
  : guard_(vehicle, cmd_timeout), cmd_timeout_(cmd_timeout), log_name_(log_name)
{
  sub_ = nh.subscribe("cmd", 100, &CommandInput::cmdCb, this, ros::TransportHints().tcpNoDelay());
}

void CommandInput::cmdCb(const DriveCommand::ConstPtr& msg)
{
  // Under the in-process clock its exact time; /clock (and so ros::Time::now()) may be thinned out.
  const StepBarrier& barrier = StepBarrier::instance();
  const ros::Time now = barrier.claimed() ? ros::Time(barrier.time()) : ros::Time::now();
  if (!msg->header.stamp.isZero() && msg->header.stamp > now)
  {
    if ((msg->header.stamp - now).toSec() > kMaxScheduleAhead || scheduled_.size() >= kMaxScheduled)
    {
      if (refused_log_.ready(now.toSec()))
        ROS_ERROR("[%s] refused a command stamped %.3f s ahead (at most %.0f s, %zu queued)", log_name_.c_str(),
                  (msg->header.stamp - now).toSec(), kMaxScheduleAhead, scheduled_.size());
      return;
    }
    auto at = std::upper_bound(scheduled_.begin(), scheduled_.end(), msg->header.stamp,
                               [](const ros::Time& t, const DriveCommand::ConstPtr& c) { return t < c->header.stamp; });
    scheduled_.insert(at, msg);
    return;
  }
  apply(now.toSec(), *msg);
}

void CommandInput::apply(double now, const DriveCommand& cmd)
{
  const CommandResult r = guard_.submit(now, cmd.speed, cmd.curvature);
  if (r.verdict == CommandVerdict::RejectedNonFinite && rejected_log_.ready(now))
  {
    ROS_ERROR("[%s] rejected a non-finite command (speed %f, curvature %f): ignored", log_name_.c_str(), cmd.speed,
              cmd.curvature);
  }
  else if (r.verdict == CommandVerdict::Clamped && clamped_log_.ready(now))
  {
    ROS_WARN("[%s] command (speed %.3f m/s, curvature %.4f 1/m) limited to (%.3f, %.4f)", log_name_.c_str(),
             cmd.speed, cmd.curvature, r.clamped.reference.speed, r.clamped.reference.curvature);
  }
}

DriveReference CommandInput::reference(double t)
{
  while (!scheduled_.empty() && scheduled_.front()->header.stamp.toSec() <= t)
  {
    apply(scheduled_.front()->header.stamp.toSec(), *scheduled_.front());
    scheduled_.pop_front();
  }
  const bool timed_out = guard_.timedOut(t);
  if (timed_out && !was_timed_out_)
    ROS_WARN("[%s] no valid command for %.2f s: stopping", log_name_.c_str(), cmd_timeout_);
  was_timed_out_ = timed_out;
  return guard_.reference(t);
}

}  // namespace romeo
