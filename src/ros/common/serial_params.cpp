#include "romeo/ros/common/serial_params.h"

#include <ros/console.h>

#include "romeo/core/common/config_check.h"
#include "romeo/ros/common/params.h"

namespace romeo
{

SerialSessionConfig readSerialSessionConfig(const ros::NodeHandle& pnh, int default_baud)
{
  SerialSessionConfig c;
  c.port = "/dev/ttyUSB0";
  c.baud = default_baud;
  readParam(pnh, "port", c.port);
  readParam(pnh, "baud", c.baud);
  readParam(pnh, "retry_initial", c.backoff.retry_initial);
  readParam(pnh, "retry_max", c.backoff.retry_max);
  readParam(pnh, "retry_factor", c.backoff.retry_factor);
  readParam(pnh, "data_timeout", c.data_timeout);
  readParam(pnh, "open_grace", c.open_grace);
  readParam(pnh, "error_repeat", c.error_repeat);
  readParam(pnh, "capture", c.capture);
  readParam(pnh, "replay", c.replay);
  readParam(pnh, "replay_rate", c.replay_rate);
  readParam(pnh, "wait_for_subscribers", c.wait_for_subscribers);
  c.validate();
  return c;
}

EmulatedPortConfig readEmulatedPortConfig(const ros::NodeHandle& pnh, int default_baud)
{
  EmulatedPortConfig c;
  c.baud = default_baud;
  readParam(pnh, "port", c.port);
  readParam(pnh, "baud", c.baud);
  int queue_limit = static_cast<int>(c.queue_limit);
  readParam(pnh, "queue_limit", queue_limit);
  if (queue_limit < 1)
    throw ConfigError("queue_limit", "must be >= 1 (got " + std::to_string(queue_limit) + ")");
  c.queue_limit = static_cast<std::size_t>(queue_limit);
  c.validate();
  return c;
}

SessionLogger::SessionLogger(const std::string& log_name, double repeat_period)
  : log_name_(log_name), repeat_period_(repeat_period), repeat_(repeat_period)
{
}

void SessionLogger::operator()(SessionEvent event, const std::string& message, double /*retry_in*/)
{
  const char* name = log_name_.c_str();
  if (event == SessionEvent::Waiting)
  {
    if (last_ != event)
      ROS_INFO("[%s] waiting for the port: %s", name, message.c_str());
    last_ = event;
    return;
  }
  if (event == SessionEvent::Finished)
  {
    ROS_INFO("[%s] %s", name, message.c_str());
    last_ = event;
    return;
  }
  if (event == SessionEvent::Connected)
  {
    ROS_INFO("[%s] %s", name, message.c_str());
    failures_ = 0;
    last_ = event;
    return;
  }
  // A new kind of failure is always news; the same one again is news only now and then.
  const double now = ros::WallTime::now().toSec();
  const bool repeat = event == last_;
  last_ = event;
  ++failures_;
  if (!repeat)
    repeat_ = LogThrottle(repeat_period_);
  if (!repeat_.ready(now))
    return;
  if (event == SessionEvent::Silent)
    ROS_WARN("[%s] %s", name, message.c_str());
  else if (repeat && failures_ > 1)
    ROS_ERROR("[%s] %s (%d attempts so far)", name, message.c_str(), failures_);
  else
    ROS_ERROR("[%s] %s", name, message.c_str());
}

}  // namespace romeo
