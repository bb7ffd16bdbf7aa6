#include "romeo/ros/command_input.h"

namespace romeo
{

CommandInput::CommandInput(ros::NodeHandle nh, const VehicleConfig& vehicle, double cmd_timeout,
                           const std::string& log_name)
  : guard_(vehicle, cmd_timeout), cmd_timeout_(cmd_timeout), log_name_(log_name)
{
  sub_ = nh.subscribe("cmd", 10, &CommandInput::cmdCb, this, ros::TransportHints().tcpNoDelay());
}

void CommandInput::cmdCb(const DriveCommand::ConstPtr& msg)
{
  const double now = ros::Time::now().toSec();
  const CommandResult r = guard_.submit(now, msg->speed, msg->curvature);
  if (r.verdict == CommandVerdict::RejectedNonFinite && rejected_log_.ready(now))
  {
    ROS_ERROR("[%s] rejected a non-finite command (speed %f, curvature %f): ignored", log_name_.c_str(), msg->speed,
              msg->curvature);
  }
  else if (r.verdict == CommandVerdict::Clamped && clamped_log_.ready(now))
  {
    ROS_WARN("[%s] command (speed %.3f m/s, curvature %.4f 1/m) limited to (%.3f, %.4f)", log_name_.c_str(),
             msg->speed, msg->curvature, r.clamped.reference.speed, r.clamped.reference.curvature);
  }
}

DriveReference CommandInput::reference(double t)
{
  const bool timed_out = guard_.timedOut(t);
  if (timed_out && !was_timed_out_)
    ROS_WARN("[%s] no valid command for %.2f s: stopping", log_name_.c_str(), cmd_timeout_);
  was_timed_out_ = timed_out;
  return guard_.reference(t);
}

}  // namespace romeo
