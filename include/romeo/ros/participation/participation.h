// Nodes outside the simulation in its lockstep, for romeo/SimClock to compose (docs/fleets.md, "Guidance in
// the loop"): topic participants (`wait_for_topics`, topic_participants.h) and exact participants (the
// client helper, exact_participants.h), each an external member of the manager's StepBarrier. Their
// subscriptions, the join service and their answers run on a callback queue and thread of their own, so
// that the clock never waits on a worker for them. Failure is loud: a participant that holds time longer
// than stall_report is named in an ERROR (with who publishes its topic, or whether its node is still on the
// master) every stall_report, and time stays held; a topic participant that never published is waited for
// up to join_timeout, then a FATAL names it and time stops for good.
#ifndef ROMEO_ROS_PARTICIPATION_PARTICIPATION_H
#define ROMEO_ROS_PARTICIPATION_PARTICIPATION_H

#include <atomic>
#include <map>
#include <memory>
#include <string>

#include <ros/callback_queue.h>
#include <ros/ros.h>

#include "romeo/core/common/manager_context.h"
#include "romeo/core/participation/participation_config.h"
#include "romeo/ros/participation/exact_participants.h"
#include "romeo/ros/participation/topic_participants.h"

namespace romeo
{

class Participation
{
public:
  /// context: the manager's (it outlives this); step (s): the clock's; join_timeout, stall_report (wall s):
  /// the clock's.
  Participation(ManagerContext& context, const ParticipationConfig& config, double step, double join_timeout,
                double stall_report, const std::string& log_name);
  ~Participation();
  Participation(const Participation&) = delete;
  Participation& operator=(const Participation&) = delete;

  /// Every member of the simulation is in and time is about to start: subscribes to the topic participants,
  /// accepts joins, waits for the listed exact participants. False (stopped, or a FATAL said why): time
  /// must not start.
  bool begin(const std::atomic<bool>& stop);
  /// The clock has been held at t for held_s (wall s): reports the participants that hold it. False after a
  /// FATAL: time stops for good.
  bool held(double t, double lag, double held_s);
  /// The clock has handed out the times up to t: the exact participants due at t learn their inputs.
  void dispatched(double t, const std::atomic<bool>& stop) { exact_.announce(t, stop); }
  /// Run control's reset, before anything is rebuilt: the exact participants answer what they were told of.
  void settle(const std::atomic<bool>& stop) { exact_.drain(join_timeout_, stop); }
  /// The run has started over at t0 (s): the exact participants are told. A topic participant is not: what
  /// it sent for the old run and is still on its way may reach the new one (docs/topics.md#run-time-control).
  void restart(double t0)
  {
    exact_.restart(t0);
    reports_.clear();
  }

private:
  StepBarrier& barrier_;
  ParticipationConfig config_;
  double join_timeout_, stall_report_;
  std::string log_name_;
  ros::CallbackQueue queue_;
  ros::NodeHandle nh_;
  TopicParticipants topics_;
  ExactParticipants exact_;
  std::unique_ptr<ros::AsyncSpinner> spinner_;
  struct Report
  {
    double t;     ///< s: the time held at
    double next;  ///< wall s of that hold at which it is reported next
  };
  std::map<int, Report> reports_;  ///< per member (clock thread)
};

}  // namespace romeo

#endif  // ROMEO_ROS_PARTICIPATION_PARTICIPATION_H
