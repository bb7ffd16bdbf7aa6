#include "romeo/ros/hw/sick_lms_driver.h"

#include <cmath>

#include "romeo/core/common/config_check.h"
#include "romeo/core/sensors/rep117.h"
#include "romeo/core/devices/sick_lms/sick_lms_commands.h"

namespace romeo
{

SickLmsDriverConfig readSickLmsDriverConfig(const ros::NodeHandle& pnh)
{
  SickLmsDriverConfig c;
  c.serial = readSerialSessionConfig(pnh, 38400);
  c.startup.baud = c.serial.baud;
  readParam(pnh, "angle", c.startup.angle_deg);
  readParam(pnh, "resolution", c.startup.resolution_cdeg);
  readParam(pnh, "millimetres", c.startup.millimetres);
  readParam(pnh, "reply_timeout", c.startup.reply_timeout);
  readParam(pnh, "range_min", c.range_min);
  readParam(pnh, "link", c.link);
  c.startup.validate();
  requirePositive("range_min", c.range_min);
  requireNonEmpty("link", c.link);
  c.expected_rate_given = pnh.hasParam("expected_rate");
  // Until the start-up has run: the configured variant at the working rate.
  SickLmsSetup planned;
  planned.baud = c.startup.baud;
  planned.angle_deg = c.startup.angle_deg;
  planned.resolution = c.startup.resolution();
  planned.units = c.startup.units();
  c.diagnostics = readDriverDiagnosticsConfig(pnh, 1.0 / sickPublisherConfig(planned, c.range_min, "").scan_time);
  return c;
}

LaserPublisherConfig sickPublisherConfig(const SickLmsSetup& s, double range_min, const std::string& frame_id)
{
  LaserPublisherConfig c;
  c.frame_id = frame_id;
  // Values run counter-clockwise from the sensor's right, so angle_min is -angle/2.
  c.angle_min = -0.5 * s.angle_deg * M_PI / 180.0;
  c.angle_max = 0.5 * s.angle_deg * M_PI / 180.0;
  c.angle_increment = static_cast<int>(s.resolution) / 100.0 * M_PI / 180.0;
  c.time_increment = lmsBeamTime(c.angle_increment);
  c.scan_time = sick_lms::scanPeriod(static_cast<std::size_t>(sick_lms::valueCount(s.angle_deg, s.resolution)), s.baud);
  c.range_min = range_min;
  c.range_max = sick_lms::countsToRange(8182, s.units);  // the largest code that is a range
  return c;
}

SickLmsDriver::SickLmsDriver(ros::NodeHandle nh, const SickLmsDriverConfig& config, const RobotFrames& frames,
                             const std::string& log_name)
  : config_(config)
  , log_name_(log_name)
  , frame_id_(frames.frame(config.link))
  , publisher_(nh, LaserPublisherConfig{})
  , parser_(sick_lms::parserFor(sick_lms::kSensorAddress))
  , logger_(log_name, config.serial.error_repeat)
  , session_(config.serial, *this, std::ref(logger_))
  , diagnostics_(nh, log_name, session_, config_.serial, config.diagnostics, "scan")
{
  session_.start([this] { return publisher_.subscribed(); });
}

SickLmsDriver::~SickLmsDriver()
{
  session_.stop();
}

void SickLmsDriver::configure(SerialLine& port, const StopFlag& stop)
{
  parser_.reset();
  const sick_lms::ParserStats before = parser_.stats();
  SerialSickLink link(port, parser_);
  try
  {
    setup_ = startSickLms(link, config_.startup, &stop);
  }
  catch (...)
  {
    noteStartup(before);
    throw;
  }
  noteStartup(before);
  const LaserPublisherConfig pc = sickPublisherConfig(setup_, config_.range_min, frame_id_);
  range_max_ = pc.range_max;
  publisher_.setConfig(pc);
  errors_seen_ = parser_.stats().errors();  // the baud search's garbage is not news
  if (!config_.expected_rate_given)
    diagnostics_.setExpectedRate(1.0 / pc.scan_time);
  ROS_INFO("[%s] LMS found at %d baud; now %d baud, %d deg at %.2f deg, %s", log_name_.c_str(), setup_.found_baud,
           setup_.baud, setup_.angle_deg, static_cast<int>(setup_.resolution) / 100.0,
           setup_.units == sick_lms::Units::Millimetres ? "mm" : "cm");
}

void SickLmsDriver::noteStartup(const sick_lms::ParserStats& before)
{
  const sick_lms::ParserStats& after = parser_.stats();
  startup_crc_ += after.crc_errors - before.crc_errors;
  startup_errors_ += after.errors() - before.errors();
  startup_garbage_ += after.garbage_bytes - before.garbage_bytes;
}

void SickLmsDriver::receive(const char* data, std::size_t size)
{
  handle(parser_.feed(reinterpret_cast<const std::uint8_t*>(data), size));
}

void SickLmsDriver::idle()
{
  handle(parser_.idle());
}

void SickLmsDriver::handle(const std::vector<sick_lms::Frame>& frames)
{
  const ros::Time now = ros::Time::now();
  for (const sick_lms::Frame& f : frames)
  {
    sick_lms::Scan scan;
    if (f.kind != sick_lms::Frame::Kind::Telegram || !sick_lms::decodeScan(f.telegram, scan))
      continue;
    ranges_.resize(scan.ranges.size());
    for (std::size_t i = 0; i < scan.ranges.size(); ++i)
    {
      // Codes above the largest range (dazzle, no return) give +inf: no hit.
      const double r = sick_lms::countsToRange(scan.ranges[i], setup_.units);
      ranges_[i] = rep117Range(std::isfinite(r), r, config_.range_min, range_max_);
    }
    // The scan was complete when its telegram began to leave the sensor.
    publisher_.publish(now - ros::Duration(sick_lms::scanWireTime(scan.ranges.size(), setup_.baud)), ranges_);
    diagnostics_.tick();
  }
  const std::uint64_t errors = parser_.stats().errors();
  diagnostics_.update([&](DecodeCounts& d) {
    const sick_lms::ParserStats& s = parser_.stats();
    d.decoded = s.telegrams;
    d.checksum = s.crc_errors - startup_crc_;
    d.malformed = (errors - startup_errors_) - d.checksum;
    d.garbage_bytes = s.garbage_bytes - startup_garbage_;
  });
  if (errors > errors_seen_ && error_log_.ready(now.toSec()))
    ROS_WARN("[%s] %llu bad LMS telegrams so far (CRC, length, truncated): skipped", log_name_.c_str(),
             static_cast<unsigned long long>(errors));
  errors_seen_ = errors;
}

}  // namespace romeo
