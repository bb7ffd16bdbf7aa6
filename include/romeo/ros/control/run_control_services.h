// The ROS services of the run control (docs/topics.md#run-time-control), in the clock's private namespace:
// `pause` and `resume` (std_srvs/Trigger), `step` (romeo/StepSimulation) and `reset` (romeo/ResetSimulation). They run on a callback queue
// and threads of their own, since a pause or a step answers only once the clock holds, which takes the
// manager's worker threads to finish the tick.
#ifndef ROMEO_ROS_CONTROL_RUN_CONTROL_SERVICES_H
#define ROMEO_ROS_CONTROL_RUN_CONTROL_SERVICES_H

#include <memory>
#include <string>

#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <std_srvs/Trigger.h>

#include "romeo/ResetSimulation.h"
#include "romeo/StepSimulation.h"
#include "romeo/core/control/run_control.h"

namespace romeo
{

/// Reads and validates `control_timeout` (private node handle of the clock).
RunControlConfig readRunControlConfig(const ros::NodeHandle& private_nh);

class RunControlServices
{
public:
  /// control: the clock's (outlives this); tick k is the simulated time start_time + k * step (s).
  RunControlServices(ros::NodeHandle private_nh, RunControl& control, double start_time, double step,
                     const std::string& log_name);
  ~RunControlServices();

private:
  bool pauseCb(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res);
  bool resumeCb(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res);
  bool stepCb(StepSimulation::Request& req, StepSimulation::Response& res);
  bool resetCb(ResetSimulation::Request& req, ResetSimulation::Response& res);
  ros::Time tickTime(std::int64_t k) const;

  RunControl& control_;
  double start_time_, step_;
  std::string log_name_;
  ros::CallbackQueue queue_;
  ros::ServiceServer pause_srv_, resume_srv_, step_srv_, reset_srv_;
  std::unique_ptr<ros::AsyncSpinner> spinner_;
};

}  // namespace romeo

#endif  // ROMEO_ROS_CONTROL_RUN_CONTROL_SERVICES_H
