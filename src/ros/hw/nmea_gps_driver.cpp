#include "romeo/ros/hw/nmea_gps_driver.h"

#include "romeo/core/common/config_check.h"

namespace romeo
{

NmeaGpsDriverConfig readNmeaGpsDriverConfig(const ros::NodeHandle& pnh)
{
  NmeaGpsDriverConfig c;
  c.serial = readSerialSessionConfig(pnh, 38400);
  readParam(pnh, "vel_sigma_h", c.fix.vel_sigma_h);
  requirePositive("vel_sigma_h", c.fix.vel_sigma_h);
  readParam(pnh, "use_receiver_time", c.use_receiver_time);
  readParam(pnh, "link", c.link);
  requireNonEmpty("link", c.link);
  c.combiner.validate();
  c.diagnostics = readDriverDiagnosticsConfig(pnh, 5.0);
  return c;
}

NmeaGpsDriver::NmeaGpsDriver(ros::NodeHandle nh, const NmeaGpsDriverConfig& config, const RobotFrames& frames,
                             const std::string& log_name)
  : config_(config)
  , log_name_(log_name)
  , publisher_(nh, GpsPublisherConfig{ frames.frame(config.link) })
  , combiner_(config.combiner)
  , logger_(log_name, config.serial.error_repeat)
  , session_(config.serial, *this, std::ref(logger_))
  , diagnostics_(nh, log_name, session_, config_.serial, config.diagnostics, "gps/fix")
{
  session_.start([this] { return publisher_.subscribed(); });
}

NmeaGpsDriver::~NmeaGpsDriver()
{
  session_.stop();
}

void NmeaGpsDriver::configure(SerialLine&, const StopFlag&)
{
  // An NMEA receiver talks as soon as it has power: nothing to set up.
}

void NmeaGpsDriver::reset()
{
  parser_.reset();
  combiner_ = nmea::FixCombiner(config_.combiner);
}

void NmeaGpsDriver::receive(const char* data, std::size_t size)
{
  const double arrival = ros::Time::now().toSec();
  for (const nmea::Sentence& s : parser_.feed(data, size))
    for (const nmea::Fix& f : combiner_.add(s))
      publish(f, arrival);
  const std::uint64_t errors = parser_.stats().errors();
  diagnostics_.update([&](DecodeCounts& d) { countFramed(d, parser_.stats()); });
  if (errors > errors_seen_ && error_log_.ready(arrival))
    ROS_WARN("[%s] %llu malformed NMEA sentences so far (checksum, length or fields): skipped", log_name_.c_str(),
             static_cast<unsigned long long>(errors));
  errors_seen_ = errors;
}

void NmeaGpsDriver::publish(const nmea::Fix& fix, double arrival)
{
  const double stamp = (config_.use_receiver_time && fix.time) ? stampFromTimeOfDay(*fix.time, arrival) : arrival;
  if (publisher_.publish(gpsFixOf(fix, stamp, config_.fix)))
    diagnostics_.tick();
  else
    ROS_ERROR("[%s] a fix at %.3f s has a non-finite field: not published", log_name_.c_str(), stamp);
}

}  // namespace romeo
