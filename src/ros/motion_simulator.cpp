#include "romeo/ros/motion_simulator.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>


#include <nav_msgs/Odometry.h>
#include <sensor_msgs/JointState.h>
#include <tf2/LinearMath/Quaternion.h>

#include "romeo/DcxState.h"
#include "romeo/core/fleet_registry.h"
#include "romeo/core/kinematics.h"
#include "romeo/ros/queue_call.h"
#include "romeo/ros/sensor_seed.h"

namespace romeo
{
namespace
{
// Commands stamped further ahead than this are refused: a clock that far off is a fault, not a plan.
constexpr double kMaxScheduleAhead = 10.0;  // s
constexpr std::size_t kMaxScheduled = 1000;
}  // namespace

MotionConfig readMotionConfig(const ros::NodeHandle& pnh)
{
  MotionConfig c;
  VehicleConfig& v = c.vehicle;
  readParam(pnh, "wheelbase", v.wheelbase);
  readParam(pnh, "track", v.track);
  readParam(pnh, "wheel_radius", v.wheel_radius);
  readParam(pnh, "min_speed", v.min_speed);
  readParam(pnh, "max_speed", v.max_speed);
  readParam(pnh, "max_steering_angle", v.max_steering_angle);
  readParam(pnh, "speed_time_constant", v.speed_time_constant);
  readParam(pnh, "curvature_time_constant", v.curvature_time_constant);
  readParam(pnh, "rate_limits", v.rate_limits);
  readParam(pnh, "max_acceleration", v.max_acceleration);
  readParam(pnh, "max_deceleration", v.max_deceleration);
  readParam(pnh, "max_steering_rate", v.max_steering_rate);
  readParam(pnh, "dcx_speed_noise", c.dcx.speed_noise);
  readParam(pnh, "dcx_steering_noise", c.dcx.steering_noise);
  readParam(pnh, "traction_ticks_per_meter", c.dcx.traction_ticks_per_meter);
  readParam(pnh, "steering_ticks_per_radian", c.dcx.steering_ticks_per_radian);
  readParam(pnh, "step_period", c.step_period);
  readParam(pnh, "control_period", c.control_period);
  readParam(pnh, "cmd_timeout", c.cmd_timeout);
  readParam(pnh, "x", c.initial_pose.x);
  readParam(pnh, "y", c.initial_pose.y);
  double orientation_deg = 0.0;
  readParam(pnh, "orientation_deg", orientation_deg);
  c.initial_pose.theta = orientation_deg * M_PI / 180.0;
  c.seed = readSensorSeed(pnh, kDcxSeedStream);
  c.validate();
  return c;
}

MotionSimulator::MotionSimulator(ros::NodeHandle nh, const MotionConfig& config, const RobotFrames& frames,
                                 const std::string& log_name, int robot_id, const BodyBox& body)
  : config_(config)
  , frames_(frames)
  , log_name_(log_name)
  , model_(config.vehicle, config.initial_pose)
  , guard_(config.vehicle, config.cmd_timeout)
  , dcx_sensor_(config.dcx, config.vehicle, config.seed)
  , barrier_(log_name, StepBarrier::Role::Producer, nh.getNamespace())
  , body_(FleetRegistry::instance().add(robot_id, body.min, body.max))
{
  // The start pose, at the current time, so that sensors due before the first step have a truth.
  const StepBarrier& barrier = StepBarrier::instance();
  postTruth(barrier.claimed() ? ros::Time(barrier.time()) : ros::Time::now());
  // Outgoing queues hold about a second: a subscriber in another process that stalls briefly while the
  // simulation runs faster than real time must not lose messages.
  dcx_pub_ = nh.advertise<DcxState>("dcx", 50);
  truth_pub_ = nh.advertise<nav_msgs::Odometry>("ground_truth", 200);
  joints_pub_ = nh.advertise<sensor_msgs::JointState>("joint_states", 50);
  cmd_sub_ = nh.subscribe("cmd", 100, &MotionSimulator::cmdCb, this, ros::TransportHints().tcpNoDelay());
  // On its own (wall time, or a clock from another process) the model follows a ROS timer; with a
  // romeo/SimClock in this manager, the clock hands every tick to this nodelet's queue instead, so that
  // no step is ever skipped or merged at any real-time factor.
  timer_ = nh.createTimer(ros::Duration(config_.step_period), &MotionSimulator::timerCb, this);
  queue_ = nh.getCallbackQueue();
  barrier_.onTick([this](double t) {
    const ros::Time stamp(t);
    queueCall(queue_, reinterpret_cast<std::uint64_t>(this), [this, stamp] {
      // The ROS timer is not needed any more; left running, every timer of the manager would be
      // re-sorted at each /clock message.
      if (timer_.isValid())
        timer_.stop();
      step(stamp);
    });
  });
}

MotionSimulator::~MotionSimulator()
{
  FleetRegistry::instance().remove(body_);
  barrier_.onTick(nullptr);
  queue_->removeByID(reinterpret_cast<std::uint64_t>(this));
}

void MotionSimulator::cmdCb(const DriveCommand::ConstPtr& msg)
{
  // Under the in-process clock its exact time; /clock (and so ros::Time::now()) may be thinned out.
  const StepBarrier& barrier = StepBarrier::instance();
  const ros::Time now = barrier.claimed() ? ros::Time(barrier.time()) : ros::Time::now();
  if (!msg->header.stamp.isZero() && msg->header.stamp > now)
  {
    if ((msg->header.stamp - now).toSec() > kMaxScheduleAhead || scheduled_.size() >= kMaxScheduled)
    {
      ROS_ERROR_THROTTLE(1.0, "[%s] refused a command stamped %.3f s ahead (at most %.0f s, %zu queued)",
                         log_name_.c_str(), (msg->header.stamp - now).toSec(), kMaxScheduleAhead, scheduled_.size());
      return;
    }
    auto at = std::upper_bound(scheduled_.begin(), scheduled_.end(), msg->header.stamp,
                               [](const ros::Time& t, const DriveCommand::ConstPtr& c) { return t < c->header.stamp; });
    scheduled_.insert(at, msg);
    return;
  }
  apply(now.toSec(), *msg);
}

void MotionSimulator::apply(double t, const DriveCommand& cmd)
{
  const CommandResult r = guard_.submit(t, cmd.speed, cmd.curvature);
  if (r.verdict == CommandVerdict::RejectedNonFinite)
  {
    ROS_ERROR_THROTTLE(1.0, "[%s] rejected a non-finite command (speed %f, curvature %f): ignored", log_name_.c_str(),
                       cmd.speed, cmd.curvature);
  }
  else if (r.verdict == CommandVerdict::Clamped)
  {
    ROS_WARN_THROTTLE(1.0, "[%s] command (speed %.3f m/s, curvature %.4f 1/m) limited to (%.3f, %.4f)",
                      log_name_.c_str(), cmd.speed, cmd.curvature, r.clamped.reference.speed,
                      r.clamped.reference.curvature);
  }
}

void MotionSimulator::timerCb(const ros::TimerEvent& event)
{
  if (StepBarrier::instance().claimed())
    return;  // an in-process SimClock drives the steps
  // The tick's expected time advances by exactly one step per tick.
  step(event.current_expected);
}

void MotionSimulator::step(const ros::Time& stamp)
{
  // dt is the configured step, never a clock difference, so a run replays identically.
  const double t = stamp.toSec();
  while (!scheduled_.empty() && scheduled_.front()->header.stamp <= stamp)
  {
    apply(scheduled_.front()->header.stamp.toSec(), *scheduled_.front());
    scheduled_.pop_front();
  }
  const bool timed_out = guard_.timedOut(t);
  if (timed_out && !was_timed_out_)
    ROS_WARN("[%s] no valid command for %.2f s: stopping", log_name_.c_str(), config_.cmd_timeout);
  was_timed_out_ = timed_out;

  const double distance_before = model_.state().distance;
  model_.step(guard_.reference(t), config_.step_period);
  wheel_spin_.advance(config_.vehicle, model_.state().distance - distance_before, model_.state().curvature);
  // Other nodelets (casters of other vehicles, ground_truth_tf) read the truth from the registry: it is
  // posted before anything is published.
  postTruth(stamp);
  // The seed's control thread: the motor controller reports once per control period.
  if (++steps_since_control_ >= config_.stepsPerControl())
  {
    steps_since_control_ = 0;
    publishControl(stamp, dcx_sensor_.measure(model_.state(), config_.control_period));
  }
  publishTruth(stamp);
  barrier_.report(stamp);
}

void MotionSimulator::publishControl(const ros::Time& stamp, const DcxMeasurement& m)
{
  const VehicleState& s = model_.state();
  DcxState::Ptr dcx(new DcxState);
  dcx->header.stamp = stamp;
  dcx->header.frame_id = frames_.base;
  dcx->speed = m.speed;
  dcx->curvature = m.curvature;
  dcx->steering_angle = m.steering_angle;
  dcx->traction_ticks = m.traction_ticks;
  dcx->steering_ticks = m.steering_ticks;
  dcx_pub_.publish(dcx);

  sensor_msgs::JointState::Ptr joints(new sensor_msgs::JointState);
  joints->header.stamp = stamp;
  const SteeringAngles steer = ackermannAngles(config_.vehicle, s.curvature);
  joints->name = { "front_left_steering_joint", "front_right_steering_joint", "front_left_wheel_joint",
                   "front_right_wheel_joint",   "rear_left_wheel_joint",      "rear_right_wheel_joint" };
  joints->position = { steer.left,           steer.right,          wheel_spin_.front_left,
                       wheel_spin_.front_right, wheel_spin_.rear_left, wheel_spin_.rear_right };
  joints_pub_.publish(joints);
}

void MotionSimulator::postTruth(const ros::Time& stamp)
{
  const VehicleState& s = model_.state();
  BodyState body;
  body.t = stamp.toSec();
  body.world_from_base = Eigen::Translation3d(s.pose.x, s.pose.y, 0.0) *
                         Eigen::AngleAxisd(rep103YawFromSeed(s.pose.theta), Eigen::Vector3d::UnitZ());
  body.speed = s.speed;
  body.yaw_rate = s.yaw_rate;
  FleetRegistry::instance().post(body_, body);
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
  q.setRPY(0.0, 0.0, rep103YawFromSeed(s.pose.theta));
  truth->pose.pose.orientation.x = q.x();
  truth->pose.pose.orientation.y = q.y();
  truth->pose.pose.orientation.z = q.z();
  truth->pose.pose.orientation.w = q.w();
  truth->twist.twist.linear.x = s.speed;
  truth->twist.twist.angular.z = s.yaw_rate;
  truth_pub_.publish(truth);  // covariances stay zero: this is the truth
}

}  // namespace romeo
