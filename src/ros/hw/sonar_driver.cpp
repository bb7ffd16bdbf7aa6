#include "romeo/ros/hw/sonar_driver.h"

#include "romeo/core/common/config_check.h"
#include "romeo/core/serial/line_timing.h"
#include "romeo/core/sensors/rep117.h"

namespace romeo
{
namespace
{
constexpr std::size_t kLineBytes = sonar_line::kLineLength + 1;  // with its CR
}  // namespace

SonarDriverConfig readSonarDriverConfig(const ros::NodeHandle& pnh)
{
  SonarDriverConfig c;
  c.serial = readSerialSessionConfig(pnh, 38400);
  readParam(pnh, "count", c.count);
  readParam(pnh, "field_of_view", c.field_of_view);
  readParam(pnh, "range_min", c.range_min);
  readParam(pnh, "range_max", c.range_max);
  if (c.count < 1 || c.count > sonar_line::kMaxIndex + 1)
    throw ConfigError("count", "must be within [1, 100] (got " + std::to_string(c.count) + ")");
  requireInRange("field_of_view", c.field_of_view, 1e-3, M_PI);
  requirePositive("range_min", c.range_min);
  if (!(c.range_max > c.range_min))
    throw ConfigError("range_max", "must be greater than range_min");
  double firing_rate = 10.0;  // config/sonar.yaml's `rate`: ring firings per second
  readParam(pnh, "rate", firing_rate);
  requirePositive("rate", firing_rate);
  c.diagnostics = readDriverDiagnosticsConfig(pnh, firing_rate * c.count);
  return c;
}

SonarDriver::SonarDriver(ros::NodeHandle nh, const SonarDriverConfig& config, const RobotFrames& frames,
                         const std::string& log_name)
  : config_(config)
  , log_name_(log_name)
  , publisher_(nh, SonarPublisherConfig{ sonarFrameIds(frames, config.count), config.field_of_view,
                                         config.range_min, config.range_max })
  , logger_(log_name, config.serial.error_repeat)
  , session_(config.serial, *this, std::ref(logger_))
  , diagnostics_(nh, log_name, session_, config_.serial, config.diagnostics, "sonar")
{
  session_.start([this] { return publisher_.subscribed(); });
}

SonarDriver::~SonarDriver()
{
  session_.stop();
}

void SonarDriver::publish(const sonar_line::Reading& r, const ros::Time& stamp, double now)
{
  const float range = rep117Range(r.echo, r.range_m, config_.range_min, config_.range_max);
  if (publisher_.publish(stamp, static_cast<std::size_t>(r.index), range))
  {
    diagnostics_.tick();
    return;
  }
  ++strays_;
  if (stray_log_.ready(now))
    ROS_WARN("[%s] reading from sonar %d, but the ring has %d (%llu so far): dropped", log_name_.c_str(), r.index,
             config_.count, static_cast<unsigned long long>(strays_));
}

void SonarDriver::receive(const char* data, std::size_t size)
{
  const ros::Time now = ros::Time::now();
  forEachPiece(data, size, '\r', now.toSec(), config_.serial.baud, [&](const char* d, std::size_t n, double end_time) {
    const ros::Time stamp(end_time - lineTime(kLineBytes, config_.serial.baud));
    for (const sonar_line::Reading& r : parser_.feed(d, n))
      publish(r, stamp, now.toSec());
  });
  const std::uint64_t errors = parser_.stats().errors();
  diagnostics_.update([&](DecodeCounts& d) {
    const sonar_line::Stats& s = parser_.stats();
    d.decoded = s.readings;
    d.checksum = s.bad_checksum;
    d.malformed = errors - s.bad_checksum;
    d.garbage_bytes = s.garbage_bytes;
    if (d.extra.empty())
      d.extra.emplace_back("readings of sonars outside the ring", 0);
    d.extra[0].second = strays_;
  });
  if (errors > errors_seen_ && error_log_.ready(now.toSec()))
    ROS_WARN("[%s] %llu malformed sonar lines so far: skipped", log_name_.c_str(),
             static_cast<unsigned long long>(errors));
  errors_seen_ = errors;
}

}  // namespace romeo
