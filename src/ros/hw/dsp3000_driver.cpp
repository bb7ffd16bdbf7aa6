#include "romeo/ros/hw/dsp3000_driver.h"

#include <cmath>
#include <cstring>

#include "romeo/core/common/config_check.h"
#include "romeo/core/noise/gyro_model.h"
#include "romeo/core/serial/line_timing.h"
#include "romeo/ros/common/model_params.h"

namespace romeo
{
Dsp3000DriverConfig readDsp3000DriverConfig(const ros::NodeHandle& pnh)
{
  Dsp3000DriverConfig c;
  c.serial = readSerialSessionConfig(pnh, 38400);
  // The same figures as the simulator's (config/gyro.yaml), so both publish the same variance.
  const GyroConfig gyro = readGyroConfig(pnh);
  c.variance = GyroModel(gyro).variance();
  c.range_dps = gyro.range_dps;
  readParam(pnh, "link", c.link);
  requireNonEmpty("link", c.link);
  c.diagnostics = readDriverDiagnosticsConfig(pnh, gyro.rate_hz);
  return c;
}

Dsp3000Driver::Dsp3000Driver(ros::NodeHandle nh, const Dsp3000DriverConfig& config, const RobotFrames& frames,
                             const std::string& log_name)
  : config_(config)
  , log_name_(log_name)
  , publisher_(nh, GyroPublisherConfig{ frames.frame(config.link) })
  , logger_(log_name, config.serial.error_repeat)
  , session_(config.serial, *this, std::ref(logger_))
  , diagnostics_(nh, log_name, session_, config_.serial, config.diagnostics, "gyro")
{
  session_.start([this] { return publisher_.subscribed(); });
}

Dsp3000Driver::~Dsp3000Driver()
{
  session_.stop();
}

void Dsp3000Driver::configure(SerialLine& port, const StopFlag&)
{
  // Rate mode on every connection: the gyro may have been left in an angle mode.
  port.write(dsp3000::encodeCommand(dsp3000::Command::Rate), 1.0);
  // The line has no start marker and we may have joined it mid-line, where the tail of a value
  // ("5733   1") would parse as a valid sample: skip to the first line end.
  in_line_ = true;
}

void Dsp3000Driver::publish(const dsp3000::Sample& s, double stamp, double now)
{
  if (!s.valid)
  {
    ++faults_;
    if (fault_log_.ready(now))
      ROS_WARN("[%s] the gyro flags its output as invalid (%llu samples so far): not published", log_name_.c_str(),
               static_cast<unsigned long long>(faults_));
    return;
  }
  GyroSample g;
  g.stamp = stamp;
  g.rate_z = s.value * M_PI / 180.0;
  g.variance = config_.variance;
  g.saturated = std::fabs(s.value) >= config_.range_dps;
  if (g.saturated && saturation_log_.ready(now))
    ROS_WARN("[%s] yaw rate at the input range (%.1f deg/s): output saturated", log_name_.c_str(), config_.range_dps);
  if (publisher_.publish(g))
    diagnostics_.tick();
  else
    ROS_ERROR("[%s] a sample is not finite: not published", log_name_.c_str());
}

void Dsp3000Driver::receive(const char* data, std::size_t size)
{
  const double now = ros::Time::now().toSec();
  if (in_line_)
  {
    const char* end = static_cast<const char*>(std::memchr(data, '\n', size));
    if (!end)
      return;
    in_line_ = false;
    size -= static_cast<std::size_t>(end + 1 - data);
    data = end + 1;
  }
  forEachPiece(data, size, '\n', now, config_.serial.baud, [&](const char* d, std::size_t n, double end_time) {
    // The sample is as old as the line: its first byte left when the gyro output it.
    const double stamp = end_time - lineTime(dsp3000::kLineBytes, config_.serial.baud);
    for (const dsp3000::Sample& s : parser_.feed(d, n))
      publish(s, stamp, now);
  });
  const std::uint64_t errors = parser_.stats().errors();
  diagnostics_.update([&](DecodeCounts& d) {
    d.decoded = parser_.stats().lines;
    d.malformed = errors;  // the line has no checksum
    if (d.extra.empty())
      d.extra.emplace_back("flagged invalid by the gyro", 0);
    d.extra[0].second = faults_;
  });
  if (errors > errors_seen_ && error_log_.ready(now))
    ROS_WARN("[%s] %llu malformed gyro lines so far: skipped", log_name_.c_str(),
             static_cast<unsigned long long>(errors));
  errors_seen_ = errors;
}

}  // namespace romeo
