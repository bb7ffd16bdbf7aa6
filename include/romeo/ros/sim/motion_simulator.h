// ROS side of the original HAM's control thread. Every step_period (the simulation's heartbeat) it steps the
// vehicle model with the guarded reference and publishes the true pose (a step the timer skipped on a
// loaded machine is made up at the next tick); every control_period it
// publishes the DCX data and the joint states. Sensor simulators take their timing from the
// ground_truth stamps, so the whole vehicle follows this one clock.
// Topics (relative to the robot's namespace): cmd, cmd_vel (in), dcx, ground_truth, ground_truth_batch (every
// step's truth, once per control period), joint_states (out);
// collision, clearance, collision_markers and the service clear_collision (its CollisionMonitor).
// In hil.launch cmd and dcx are remapped to the DCX emulator's internal topics (hil/cmd, hil/dcx) and
// cmd_vel to hil/cmd_vel, so the vehicle is driven, and measured, through the DCX serial line and its
// driver.
// With a romeo/SimClock in the same manager, the clock hands every step to this nodelet directly (the
// lockstep that makes runs replay) and the ROS timer is stopped. Every step's true pose also goes to the
// manager's FleetRegistry, where the other vehicles' sensors see this one. Each step goes through the
// CollisionMonitor, which sweeps the vehicle's box along the step and stops it at a contact.
#ifndef ROMEO_ROS_SIM_MOTION_SIMULATOR_H
#define ROMEO_ROS_SIM_MOTION_SIMULATOR_H

#include <atomic>
#include <memory>
#include <mutex>
#include <string>

#include <ros/ros.h>

#include "romeo/core/common/manager_context.h"
#include "romeo/core/vehicle/wheel_geometry.h"
#include "romeo/core/vehicle/dcx_measurement.h"
#include "romeo/core/vehicle/motion_config.h"
#include "romeo/core/time/step_grid.h"
#include "romeo/core/vehicle/vehicle_model.h"
#include "romeo/ros/common/barrier_member.h"
#include "romeo/ros/common/command_input.h"
#include "romeo/ros/common/counted_queue.h"
#include "romeo/ros/common/dcx_publisher.h"
#include "romeo/ros/common/diagnostics.h"
#include "romeo/ros/common/joint_states_publisher.h"
#include "romeo/ros/common/model_params.h"
#include "romeo/ros/common/params.h"
#include "romeo/ros/common/urdf_mount.h"
#include "romeo/ros/common/numbered_publisher.h"
#include "romeo/core/control/teleport.h"
#include "romeo/ros/control/set_pose_service.h"
#include "romeo/ros/sim/collision_monitor.h"
#include "romeo/ros/sim/truth_batch_publisher.h"

namespace romeo
{

/// Owns the model, the command input (guard) and the DCX sensor of one vehicle.
class MotionSimulator
{
public:
  /// nh: the robot's namespace (topics); context: the manager's (it outlives this); config validated;
  /// frames from RobotFrames::read; robot_id and body: how the other vehicles' sensors in this manager
  /// see this one. diagnostic_period (readDiagnosticPeriod): "<log_name>: simulation", the achieved
  /// real-time factor and the watchdog. collision: what the vehicle hits and what then (CollisionMonitor).
  MotionSimulator(ros::NodeHandle nh, ManagerContext& context, const MotionConfig& config, const RobotFrames& frames,
                  const std::string& log_name, int robot_id, const BodyBox& body, double diagnostic_period = 0.0,
                  const CollisionSetup& collision = CollisionSetup());
  ~MotionSimulator();

private:
  void timerCb(const ros::TimerEvent& event);
  /// One physics step ending at stamp, with its dcx/joint_states (every control period) and truth.
  void step(const ros::Time& stamp);
  void publishTruth(const ros::Time& stamp);
  void postTruth(const ros::Time& stamp);
  void simulationStatus(DiagnosticStatus& status);

  /// Most skipped timer ticks made up in one callback (1 s of 0.01 s steps); more is a new clock.
  static constexpr std::int64_t kMaxCatchUp = 100;

  /// The exact simulated time under an in-process clock, else ROS time (/clock may be thinned out).
  ros::Time now() const;

  ManagerContext& context_;
  MotionConfig config_;
  RobotFrames frames_;
  std::string log_name_;
  CountedQueue queue_;   ///< the nodelet's queue, counted for hold reports
  ros::NodeHandle nh_;   ///< the robot's namespace, callbacks through queue_
  VehicleModel model_;
  CommandInput input_;
  DcxMeasurementModel dcx_sensor_;
  WheelSpin wheel_spin_;
  int steps_since_control_ = 0;

  DcxPublisher dcx_publisher_;
  JointStatesPublisher joints_publisher_;
  StepGrid grid_;  ///< which steps each timer tick is due
  NumberedPublisher truth_pub_;
  std::unique_ptr<TruthBatchPublisher> truth_batch_;  ///< ground_truth_batch, every control period
  std::mutex timer_mutex_;  ///< timer_ is made in the constructor and stopped from its own callback
  ros::Timer timer_;
  int body_;  ///< handle in the manager's FleetRegistry
  BarrierMember barrier_;  ///< joined at the end of the constructor
  // Progress, for diagnostics only (never read by the simulation).
  std::atomic<std::uint64_t> steps_{ 0 };        ///< physics steps made
  std::atomic<std::uint64_t> made_up_{ 0 };      ///< of which the timer made up after falling behind
  std::atomic<std::int64_t> last_step_ns_{ -1 }; ///< stamp of the last step
  bool lockstep_ = false;                         ///< the last step came from an in-process SimClock
  std::uint64_t reported_steps_ = 0;
  std::int64_t reported_step_ns_ = -1;
  ros::WallTime reported_wall_;
  Diagnostics diagnostics_;
  std::unique_ptr<CollisionMonitor> collision_;  ///< steps the model: the sweep and the response
  PendingTeleport teleport_;                     ///< set_pose's request, taken by the next step
  std::unique_ptr<SetPoseService> set_pose_;
};

}  // namespace romeo

#endif  // ROMEO_ROS_SIM_MOTION_SIMULATOR_H
