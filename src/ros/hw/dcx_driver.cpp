#include "romeo/ros/hw/dcx_driver.h"

#include "romeo/ros/common/model_params.h"

namespace romeo
{

DcxDriverConfig readDcxDriverConfig(const ros::NodeHandle& pnh)
{
  DcxDriverConfig c;
  c.serial = readSerialSessionConfig(pnh, 115200);
  c.motion = readMotionConfig(pnh);
  c.diagnostics = readDriverDiagnosticsConfig(pnh, 1.0 / c.motion.control_period);
  return c;
}

DcxDriver::DcxDriver(ros::NodeHandle nh, const DcxDriverConfig& config, const RobotFrames& frames,
                     const std::string& log_name)
  : config_(config)
  , log_name_(log_name)
  , input_(nh, config.motion, log_name, [] { return ros::Time::now(); })
  , dcx_publisher_(nh, frames.base)
  , joints_publisher_(nh, config.motion.vehicle)
  , logger_(log_name, config.serial.error_repeat)
  , link_([this](const std::string& bytes) { return session_.write(bytes); })
  , session_(config.serial, *this, std::ref(logger_))
  , diagnostics_(nh, log_name, session_, config_.serial, config.diagnostics, "dcx")
{
  diagnostics_.diagnostics().add("controller", [this](DiagnosticStatus& s) { controllerStatus(s); });
  session_.start([this] { return dcx_publisher_.subscribed() && joints_publisher_.subscribed(); });
  timer_ = nh.createTimer(ros::Duration(config_.motion.control_period), &DcxDriver::controlCb, this);
}

DcxDriver::~DcxDriver()
{
  timer_.stop();
  session_.stop();
}

void DcxDriver::configure(SerialLine&, const StopFlag&)
{
  // The controller needs no start-up; a partial line or stale feedback from before is dropped.
  link_.reset();
  have_ticks_ = false;
  clock_.reset();
  last_status_ = -1;
}

void DcxDriver::controlCb(const ros::TimerEvent& event)
{
  // The guarded reference, sent even while nothing commands: a stop set-point keeps the
  // controller's own watchdog for the case that this driver dies.
  const DriveReference ref = input_.reference(event.current_real.toSec());
  if (!session_.connected())
    return;  // the session logs the port's state
  dcx::Setpoint sp;
  sp.seq = ++seq_;
  sp.speed = ref.speed;
  sp.kind = dcx::SteeringKind::Curvature;
  sp.steering = ref.curvature;
  link_.sendSetpoint(sp);
}

void DcxDriver::receive(const char* data, std::size_t size)
{
  const ros::Time now = ros::Time::now();
  link_.receive(data, size);
  while (const std::optional<dcx::Feedback> f = link_.pollFeedback())
    publish(*f, now);
  const std::uint64_t errors = link_.stats().errors();
  diagnostics_.update([&](DecodeCounts& d) { countFramed(d, link_.stats()); });
  if (errors > errors_seen_ && error_log_.ready(now.toSec()))
    ROS_WARN("[%s] %llu malformed DCX lines so far: skipped", log_name_.c_str(),
             static_cast<unsigned long long>(errors));
  errors_seen_ = errors;
}

void DcxDriver::publish(const dcx::Feedback& f, const ros::Time& arrival)
{
  // The controller's clock keeps the samples' exact spacing; the line's wire time (its length,
  // re-encoded: the format is fixed) is what separates the sample from its arrival.
  const double sent = arrival.toSec() - lineTime(dcx::encodeFeedback(f).size(), config_.serial.baud);
  const ros::Time stamp(clock_.stamp(f.time, sent));
  DcxMeasurement m;
  m.speed = f.speed;
  m.curvature = f.curvature;
  m.steering_angle = f.steering_angle;
  m.traction_ticks = f.traction_count;
  m.steering_ticks = f.steering_count;
  dcx_publisher_.publish(stamp, m);
  diagnostics_.tick();
  last_status_ = f.status;
  last_seq_ = f.seq;

  // Wheel spin from the traction encoder; the first sample after (re)connecting only sets the origin.
  if (have_ticks_)
    wheel_spin_.advance(config_.motion.vehicle,
                        static_cast<double>(f.traction_count - last_ticks_) / config_.motion.dcx.traction_ticks_per_meter,
                        f.curvature);
  have_ticks_ = true;
  last_ticks_ = f.traction_count;
  joints_publisher_.publish(stamp, f.curvature, wheel_spin_);
  reportStatus(f.status, f.seq, arrival.toSec());
}

void DcxDriver::reportStatus(std::uint16_t status, std::uint32_t seq, double now)
{
  const char* name = log_name_.c_str();
  if ((status & (dcx::kStatusEstop | dcx::kStatusTractionFault | dcx::kStatusSteeringFault)) && fault_log_.ready(now))
    ROS_ERROR("[%s] DCX reports%s%s%s", name, (status & dcx::kStatusEstop) ? " EMERGENCY STOP" : "",
              (status & dcx::kStatusTractionFault) ? " traction fault" : "",
              (status & dcx::kStatusSteeringFault) ? " steering fault" : "");
  // seq 0: the controller has had no set-point since it started, so its watchdog is simply not
  // released yet (a driver starting up), not news.
  if ((status & dcx::kStatusWatchdog) && seq != 0 && watchdog_log_.ready(now))
    ROS_WARN("[%s] the DCX watchdog holds the vehicle: no set-point reached it in time", name);
  if ((status & dcx::kStatusRejected) && rejected_log_.ready(now))
    ROS_WARN("[%s] the DCX rejected a set-point line", name);
}

void DcxDriver::controllerStatus(DiagnosticStatus& s)
{
  using Level = diagnostic_msgs::DiagnosticStatus;
  const int status = last_status_.load();
  // This driver's own guard: the set-points it sends are a stop once cmd is older than cmd_timeout.
  const bool commanded = !input_.timedOut(ros::Time::now().toSec());
  s.add("command watchdog", commanded ? "released: valid commands within cmd_timeout" :
                                        "holding: no valid command within cmd_timeout, sending stop");
  if (status < 0)
  {
    s.summary(Level::WARN, "no feedback from the controller yet");
    return;
  }
  const auto bit = [status](std::uint16_t b) { return (status & b) != 0; };
  s.add("status bits", status);
  s.add("emergency stop", bit(dcx::kStatusEstop));
  s.add("traction fault", bit(dcx::kStatusTractionFault));
  s.add("steering fault", bit(dcx::kStatusSteeringFault));
  s.add("controller watchdog", bit(dcx::kStatusWatchdog));
  s.add("set-point limited", bit(dcx::kStatusLimited));
  s.add("set-point rejected", bit(dcx::kStatusRejected));
  s.add("last set-point seq echoed", last_seq_.load());
  if (bit(dcx::kStatusEstop) || bit(dcx::kStatusTractionFault) || bit(dcx::kStatusSteeringFault))
    s.summary(Level::ERROR, bit(dcx::kStatusEstop) ? "emergency stop" : "drive fault");
  else if (bit(dcx::kStatusWatchdog) && last_seq_.load() != 0)
    s.summary(Level::WARN, "the controller's watchdog holds the vehicle: no set-point reached it in time");
  else if (bit(dcx::kStatusRejected))
    s.summary(Level::WARN, "the controller rejected a set-point line");
  else
    s.summary(Level::OK, commanded ? "driving on commands" : "stopped: no command");
}

}  // namespace romeo
