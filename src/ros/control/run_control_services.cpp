#include "romeo/ros/control/run_control_services.h"

#include <cstdio>
#include <limits>
#include <optional>

#include "romeo/ros/common/params.h"

namespace romeo
{

RunControlConfig readRunControlConfig(const ros::NodeHandle& pnh)
{
  RunControlConfig c;
  readParam(pnh, "control_timeout", c.control_timeout);
  c.validate();
  return c;
}

RunControlServices::RunControlServices(ros::NodeHandle pnh, RunControl& control, double start_time, double step,
                                       const std::string& log_name)
  : control_(control), start_time_(start_time), step_(step), log_name_(log_name)
{
  pnh.setCallbackQueue(&queue_);
  pause_srv_ = pnh.advertiseService("pause", &RunControlServices::pauseCb, this);
  resume_srv_ = pnh.advertiseService("resume", &RunControlServices::resumeCb, this);
  step_srv_ = pnh.advertiseService("step", &RunControlServices::stepCb, this);
  reset_srv_ = pnh.advertiseService("reset", &RunControlServices::resetCb, this);
  // Two threads: a resume must be served while a pause or a step waits for its hold.
  spinner_ = std::make_unique<ros::AsyncSpinner>(2, &queue_);
  spinner_->start();
}

RunControlServices::~RunControlServices()
{
  control_.shutdown();  // wakes the waiting requests, so that the spinner's threads can be joined
  spinner_->stop();
}

ros::Time RunControlServices::tickTime(std::int64_t k) const
{
  // As the clock computes its ticks: from k, not accumulated, so that it equals the messages' stamps.
  return ros::Time(start_time_) + ros::Duration(step_ * k);
}

bool RunControlServices::pauseCb(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res)
{
  const RunControl::Answer a = control_.pause();
  res.success = a.ok;
  char at[64] = "";
  if (a.ok)
    std::snprintf(at, sizeof at, "held at %.6f s", tickTime(a.held).toSec());
  res.message = a.ok ? std::string(at) + (a.message.empty() ? "" : " (" + a.message + ")") : a.message;
  ROS_INFO("[%s] pause: %s", log_name_.c_str(), res.message.c_str());
  return true;
}

bool RunControlServices::resumeCb(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res)
{
  const RunControl::Answer a = control_.resume();
  res.success = a.ok;
  char at[64] = "";
  if (a.from >= 0)
    std::snprintf(at, sizeof at, "resumed from %.6f s", tickTime(a.from).toSec());
  res.message = a.from >= 0 ? std::string(at) : a.message;
  ROS_INFO("[%s] resume: %s", log_name_.c_str(), res.message.c_str());
  return true;
}

bool RunControlServices::stepCb(StepSimulation::Request& req, StepSimulation::Response& res)
{
  const RunControl::Answer a = control_.step(req.steps);
  res.success = a.ok;
  res.message = a.message;
  if (a.from >= 0)
    res.started_at = tickTime(a.from);
  if (a.ok)
  {
    res.held_at = tickTime(a.held);
    char at[64];
    std::snprintf(at, sizeof at, "held at %.6f s", res.held_at.toSec());
    res.message = at;
  }
  else
    ROS_WARN("[%s] step %u: %s", log_name_.c_str(), req.steps, a.message.c_str());
  return true;
}

bool RunControlServices::resetCb(ResetSimulation::Request& req, ResetSimulation::Response& res)
{
  if (req.use_seed && req.seed > static_cast<std::uint32_t>(std::numeric_limits<int>::max()))
  {
    res.message = "seed must be 0 .. 2147483647 (a ROS int parameter, as the launch's seed), got " + std::to_string(req.seed);
    ROS_WARN("[%s] reset: %s", log_name_.c_str(), res.message.c_str());
    return true;
  }
  const RunControl::Answer a = control_.reset(req.use_seed ? std::optional<std::uint64_t>(req.seed) : std::nullopt);
  res.success = a.ok;
  if (a.held >= 0)
    res.held_at = tickTime(a.held);
  char at[96];
  std::snprintf(at, sizeof at, "; held at %.6f s", res.held_at.toSec());
  res.message = a.held >= 0 ? a.message + at : a.message;
  if (a.ok)
    ROS_INFO("[%s] reset%s: %s", log_name_.c_str(), req.use_seed ? (" (seed " + std::to_string(req.seed) + ")").c_str() : "",
             res.message.c_str());
  else
    ROS_WARN("[%s] reset: %s", log_name_.c_str(), res.message.c_str());
  return true;
}

}  // namespace romeo
