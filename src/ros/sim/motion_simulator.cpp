#include "romeo/ros/sim/motion_simulator.h"

#include <cmath>

#include <nav_msgs/Odometry.h>
#include <tf2/LinearMath/Quaternion.h>

#include "romeo/core/fleet/fleet_registry.h"
#include "romeo/core/vehicle/kinematics.h"
#include "romeo/ros/common/queue_call.h"
#include "romeo/ros/common/sensor_seed.h"

namespace romeo
{

MotionSimulator::MotionSimulator(ros::NodeHandle nh, ManagerContext& context, const MotionConfig& config,
                                 const RobotFrames& frames, const std::string& log_name, int robot_id,
                                 const BodyBox& body, double diagnostic_period, const CollisionSetup& collision)
  : context_(context)
  , config_(config)
  , frames_(frames)
  , log_name_(log_name)
  , queue_(nh.getCallbackQueue())
  , nh_(queue_.handle(nh))
  , model_(config.vehicle, config.initial_pose)
  , input_(nh_, config, log_name, [this] { return now(); },
           [&context](const std::string& topic) { return context.command_delays.delay(topic); })
  , dcx_sensor_(config.dcx, config.vehicle, config.seed)
  , dcx_publisher_(nh_, frames.base)
  , joints_publisher_(nh_, config.vehicle)
  , grid_(std::llround(config.step_period * 1e9), kMaxCatchUp)
  , body_(context.fleet.add(robot_id, body.min, body.max, collision.config.padding))
  , barrier_(context.barrier, log_name, StepBarrier::Role::Producer, nh.getNamespace(), &queue_)
  , reported_wall_(ros::WallTime::now())
  , diagnostics_(nh_, log_name, frames.base + " (simulated)", diagnostic_period)
{
  diagnostics_.add("simulation", [this](DiagnosticStatus& s) { simulationStatus(s); });
  collision_ = std::make_unique<CollisionMonitor>(nh_, context, collision, config.vehicle, frames, log_name, robot_id,
                                                  body, diagnostics_);
  set_pose_ = std::make_unique<SetPoseService>(nh_, teleport_, log_name);
  // The start pose, at the current time, so that sensors due before the first step have a truth.
  postTruth(now());
  // Outgoing queues hold about a second: a subscriber in another process that stalls briefly while the
  // simulation runs faster than real time must not lose messages.
  truth_pub_ = NumberedPublisher::advertise<nav_msgs::Odometry>(nh_, "ground_truth", 200);
  truth_batch_ = std::make_unique<TruthBatchPublisher>(nh_, frames_.world, frames_.base, config_.stepsPerControl());
  // On its own (wall time, or a clock from another process) the model follows a ROS timer; with a
  // romeo/SimClock in this manager, the clock hands every tick to this nodelet's queue instead.
  {
    const std::lock_guard<std::mutex> lock(timer_mutex_);
    timer_ = nh_.createTimer(ros::Duration(config_.step_period), &MotionSimulator::timerCb, this);
  }
  // Last: from here on the clock may hand this vehicle a step at any moment.
  barrier_.join([this](double t) {
    const ros::Time stamp(t);
    queueCall(&queue_, reinterpret_cast<std::uint64_t>(this), [this, stamp] {
      barrier_.begin(stamp);
      lockstep_ = true;
      step(stamp);
    });
  });
}

ros::Time MotionSimulator::now() const
{
  const StepBarrier& barrier = context_.barrier;
  return barrier.claimed() ? ros::Time(barrier.time()) : ros::Time::now();
}

MotionSimulator::~MotionSimulator()
{
  context_.fleet.remove(body_);
  // No tick may queue a step for this object once it is going (leave() waits for a tick being handed out).
  barrier_.leave();
  queue_.removeByID(reinterpret_cast<std::uint64_t>(this));
}

void MotionSimulator::timerCb(const ros::TimerEvent& event)
{
  if (context_.barrier.claimed())
  {
    // An in-process SimClock drives the steps. The timer is not needed any more; left running, every
    // timer of the manager would be re-sorted at each /clock message.
    const std::lock_guard<std::mutex> lock(timer_mutex_);
    timer_.stop();
    return;
  }
  // Every step due by this tick (StepGrid: a timer that fell behind skipped some), so the physics
  // keeps to the clock the commands are timed by.
  const std::vector<std::int64_t> due = grid_.due(static_cast<std::int64_t>(event.current_expected.toNSec()));
  if (due.size() > 1)
    made_up_ += due.size() - 1;
  for (const std::int64_t ns : due)
  {
    ros::Time stamp;
    stamp.fromNSec(static_cast<std::uint64_t>(ns));
    step(stamp);
  }
}

void MotionSimulator::step(const ros::Time& stamp)
{
  // dt is the configured step, never a clock difference, so a run replays identically.
  if (const std::optional<TeleportRequest> pose = teleport_.take())
  {
    model_.setState(teleported(model_.state(), *pose));
    collision_->teleported();
  }
  const double distance_before = model_.state().distance;
  collision_->step(model_, input_.reference(stamp.toSec()), stamp, config_.step_period);
  wheel_spin_.advance(config_.vehicle, model_.state().distance - distance_before, model_.state().curvature);
  // Other nodelets (casters of other vehicles, ground_truth_tf) read the truth from the registry: it is
  // posted before anything is published.
  postTruth(stamp);
  // The original HAM's control thread: the motor controller reports once per control period.
  const bool control = ++steps_since_control_ >= config_.stepsPerControl();
  if (control)
  {
    steps_since_control_ = 0;
    dcx_publisher_.publish(stamp, dcx_sensor_.measure(model_.state(), config_.control_period));
    joints_publisher_.publish(stamp, model_.state().curvature, wheel_spin_);
    collision_->control(model_.state(), stamp);
  }
  publishTruth(stamp);
  truth_batch_->add(stamp, model_.state());
  if (control)
    truth_batch_->publish();
  barrier_.report(stamp);
  ++steps_;
  last_step_ns_ = static_cast<std::int64_t>(stamp.toNSec());
}

void MotionSimulator::simulationStatus(DiagnosticStatus& s)
{
  using Level = diagnostic_msgs::DiagnosticStatus;
  // Runs on the nodelet's queue, like step(): the model and the guard are read between steps.
  const ros::WallTime wall = ros::WallTime::now();
  const std::uint64_t steps = steps_.load();
  const std::int64_t step_ns = last_step_ns_.load();
  const double wall_s = (wall - reported_wall_).toSec();
  const double sim_s = (reported_step_ns_ >= 0 && step_ns >= 0) ? (step_ns - reported_step_ns_) * 1e-9 : 0.0;
  const double rtf = wall_s > 0.0 ? sim_s / wall_s : 0.0;
  const bool stepped = steps > reported_steps_;
  const bool watchdog = step_ns >= 0 && input_.timedOut(step_ns * 1e-9);
  const bool measured = reported_step_ns_ >= 0 && wall_s > 0.0;  // the first report has no span to measure
  const char* wd = watchdog ? "holding (no command)" : "released";
  if (!stepped)
    s.summary(Level::WARN, "no simulation step in the last period: the clock is paused or stalled");
  else if (!measured)
    s.summaryf(Level::OK, "running; watchdog %s", wd);
  else if (!lockstep_ && rtf < 0.9)
    s.summaryf(Level::WARN, "falling behind real time: real-time factor %.2f", rtf);
  else
    s.summaryf(Level::OK, "real-time factor %.2f; watchdog %s", rtf, wd);
  if (measured)
    s.addf("real-time factor", "%.3f", rtf);
  else
    s.add("real-time factor", "n/a (first report)");
  s.add("clock", lockstep_ ? "romeo/SimClock in this manager (lockstep)" : "ROS timer");
  s.addf("simulated time (s)", "%.3f", step_ns >= 0 ? step_ns * 1e-9 : 0.0);
  s.add("steps", steps);
  s.addf("step rate (Hz of simulated time)", "%.1f", sim_s > 0.0 ? (steps - reported_steps_) / sim_s : 0.0);
  s.addf("expected step rate (Hz)", "%.1f", 1.0 / config_.step_period);
  s.add("steps made up after the timer fell behind", made_up_.load());
  s.add("watchdog", watchdog ? "holding: no valid cmd within cmd_timeout, speed reference 0" :
                               "released: valid cmd within cmd_timeout");
  s.addf("cmd_timeout (s)", "%.3f", config_.cmd_timeout);
  s.addf("speed (m/s)", "%.3f", model_.state().speed);
  s.addf("curvature (1/m)", "%.4f", model_.state().curvature);
  reported_wall_ = wall;
  reported_steps_ = steps;
  reported_step_ns_ = step_ns;
}

void MotionSimulator::postTruth(const ros::Time& stamp)
{
  const VehicleState& s = model_.state();
  BodyState body;
  body.t = stamp.toSec();
  body.world_from_base = Eigen::Translation3d(s.pose.x, s.pose.y, 0.0) *
                         Eigen::AngleAxisd(rep103YawFromHam(s.pose.theta), Eigen::Vector3d::UnitZ());
  body.speed = s.speed;
  body.yaw_rate = s.yaw_rate;
  context_.fleet.post(body_, body);
}

void MotionSimulator::publishTruth(const ros::Time& stamp)
{
  const VehicleState& s = model_.state();
  nav_msgs::Odometry::Ptr truth(new nav_msgs::Odometry);
  truth->header.stamp = stamp;
  truth->header.frame_id = frames_.world;
  truth->child_frame_id = frames_.base;
  truth->pose.pose.position.x = s.pose.x;
  truth->pose.pose.position.y = s.pose.y;
  tf2::Quaternion q;
  q.setRPY(0.0, 0.0, rep103YawFromHam(s.pose.theta));
  truth->pose.pose.orientation.x = q.x();
  truth->pose.pose.orientation.y = q.y();
  truth->pose.pose.orientation.z = q.z();
  truth->pose.pose.orientation.w = q.w();
  truth->twist.twist.linear.x = s.speed;
  truth->twist.twist.angular.z = s.yaw_rate;
  truth_pub_.publish(truth);  // covariances stay zero: this is the truth
}

}  // namespace romeo
