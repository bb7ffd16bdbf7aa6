// The simulated clock: publishes /clock (rosgraph_msgs/Clock) in steps of `step` seconds at
// real_time_factor times wall speed (0 = as fast as possible), holding each step until the manager's
// StepBarrier is clear, so that every MotionSimulator steps exactly once per tick and no consumer falls
// behind. Runs on wall time in its own thread (a sim-time timer would wait on itself). With `managers`,
// the fleet is split over those managers and every step also waits for all of them (fleet_lockstep.h):
// the first one's clock publishes /clock and paces the fleet, the others follow it. Nodes outside the
// simulation take part in the lockstep through its Participation (`wait_for_topics`, exact participants).
#ifndef ROMEO_ROS_SIM_SIM_CLOCK_H
#define ROMEO_ROS_SIM_SIM_CLOCK_H

#include <atomic>
#include <memory>
#include <optional>
#include <string>
#include <thread>

#include <ros/ros.h>
#include <std_srvs/Empty.h>

#include "romeo/core/common/manager_context.h"
#include "romeo/core/control/run_control.h"
#include "romeo/core/participation/participation_config.h"
#include "romeo/ros/control/run_control_services.h"
#include "romeo/ros/participation/participation.h"
#include "romeo/ros/sim/fleet_lockstep.h"

namespace romeo
{

/// Parameters of the clock.
struct SimClockConfig
{
  double real_time_factor = 1.0;  ///< simulated seconds per wall second; 0 = as fast as possible
  double step = 0.01;             ///< s per tick: the vehicles' step_period
  double start_time = 1.0;        ///< s, first published time; > 0, since ROS time 0 means "no time
                                  ///< yet" and nodes such as robot_state_publisher wait for more
  double lag = 0.2;               ///< s a consumer may trail its producers
  int wait_for = 0;               ///< barrier participants to wait for before the first tick
  bool autostart = true;          ///< false: hold at start_time until ~start is called
  double clock_period = 0.0;      ///< s of simulated time between /clock messages (0: every tick); the
                                  ///< steps themselves are never thinned, only what the graph hears
  FleetLockstepConfig fleet;      ///< `managers`, `join_timeout`; no managers: this one alone. `stall_report`
                                  ///< (s): a hold longer than this is reported, naming who holds it
  ParticipationConfig participation;  ///< `wait_for_topics`, `participants` (the fleet's clock only)
  RunControlConfig control;       ///< `control_timeout`: pause, resume, step (the fleet's clock only)

  void validate() const;
};

/// Reads and validates the clock parameters (private node handle).
SimClockConfig readSimClockConfig(const ros::NodeHandle& private_nh);

/// Owns the clock thread.
class SimClock
{
public:
  /// context: the manager's (its barrier, which this clock drives, and its vehicles; it outlives this).
  SimClock(ros::NodeHandle private_nh, ManagerContext& context, const SimClockConfig& config,
           const std::string& log_name);
  ~SimClock();

private:
  void run();
  bool startCb(std_srvs::Empty::Request&, std_srvs::Empty::Response&);
  void publish(double t);
  /// WARNs for every member that joined after time started (StepBarrier::takeLateJoins).
  void reportLateJoins();
  /// Run control: tick k at t is complete and the fleet holds after it; returns when released (false:
  /// stopping). Everything of t is out when the services answer: the manager's queues are idle.
  RunControl::Release holdAfter(std::int64_t k, double t);
  /// Run control's reset, at a hold: the participants settle, every resettable component is rebuilt (in
  /// every manager of a split fleet: the clock's release tells the others), time goes back to t0 (s) and
  /// the barrier starts over there.
  void startOver(double t0);

  ManagerContext& context_;
  StepBarrier& barrier_;
  SimClockConfig config_;
  std::unique_ptr<FleetLockstep> fleet_;  ///< with `managers`
  std::unique_ptr<Participation> participation_;  ///< the fleet's clock (or the only one)
  RunControl control_;                             ///< pause, resume, step: the fleet's clock decides
  std::unique_ptr<RunControlServices> services_;   ///< the fleet's clock (or the only one)
  std::string log_name_;
  ros::Publisher clock_pub_;
  ros::ServiceServer start_srv_;
  std::atomic<bool> started_;
  std::atomic<bool> stop_{ false };
  std::optional<std::string> restart_problems_;   ///< the clock thread's: set by a reset until its first round
  std::thread thread_;
};

}  // namespace romeo

#endif  // ROMEO_ROS_SIM_SIM_CLOCK_H
