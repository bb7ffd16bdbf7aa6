#include "romeo/ros/emu/sick_lms_emulator.h"

#include <cmath>

#include "romeo/ros/common/params.h"
#include "romeo/ros/common/serial_params.h"

namespace romeo
{

SickLmsEmulatorConfig readSickLmsEmulatorConfig(const ros::NodeHandle& pnh)
{
  SickLmsEmulatorConfig c;
  c.laser = readLaserSimConfig(pnh);
  c.port = readEmulatedPortConfig(pnh, 9600);
  c.port.baud = 9600;  // the sensor powers up at 9600 whatever a parameter says
  readParam(pnh, "type", c.device.type);
  readParam(pnh, "reset_time", c.device.reset_time);
  c.device.validate();
  return c;
}

LaserConfig laserForVariant(const LaserConfig& base, int angle_deg, sick_lms::Resolution resolution)
{
  LaserConfig l = base;
  l.angle_min = -0.5 * angle_deg * M_PI / 180.0;
  l.angle_max = 0.5 * angle_deg * M_PI / 180.0;
  l.beams = sick_lms::valueCount(angle_deg, resolution);
  return l;
}

SickLmsEmulator::SickLmsEmulator(ros::NodeHandle nh, ros::NodeHandle pnh, ManagerContext& context,
                                 const SickLmsEmulatorConfig& config, const Eigen::Isometry3d& mount,
                                 const std::string& log_name)
  : config_(config)
  , log_name_(log_name)
  , device_(config.device)
  , parser_(sick_lms::parserFor(sick_lms::kHostAddress))
  , model_(laserForVariant(config.laser.laser, device_.angle(), device_.resolution()), config.laser.seed,
           context.worlds.acquire(config.laser.world), context.fleet, mount, config.laser.robot_id, log_name)
  , line_(pnh, config.port, [this](const char* d, std::size_t n) { requests(d, n); }, log_name, "SICK LMS 200")
{
  truth_sub_ = nh.subscribe("ground_truth", 20, &SickLmsEmulator::truthCb, this);
}

void SickLmsEmulator::requests(const char* data, std::size_t size)
{
  std::lock_guard<std::mutex> lock(mutex_);
  for (const sick_lms::Frame& f : parser_.feed(reinterpret_cast<const std::uint8_t*>(data), size))
  {
    if (f.kind != sick_lms::Frame::Kind::Telegram)
      continue;
    const bool was_resetting = device_.resetting();
    SickLmsDevice::Answer a = device_.handle(f.telegram, now_);
    if (!a.bytes.empty())
      line_.send(std::string(a.bytes.begin(), a.bytes.end()), a.baud_after);
    if (a.scan)
      single_pending_ = true;
    if (device_.resetting() && !was_resetting)
      ROS_INFO("[%s] reset by the host: restarting at 9600 baud, power-on telegram in %.1f s", log_name_.c_str(),
               config_.device.reset_time);
    else if (a.baud_after > 0)
      ROS_INFO("[%s] line speed now %d baud (the host asked)", log_name_.c_str(), a.baud_after);
  }
  logRejections();
}

void SickLmsEmulator::logRejections()
{
  const SickLmsDeviceStats& d = device_.stats();
  if (d.naks > naks_seen_ && nak_log_.ready(now_))
    ROS_WARN("[%s] NAK to telegram 0x%02X (unknown command or wrong data size); %llu NAKs so far",
             log_name_.c_str(), d.last_nak_command, static_cast<unsigned long long>(d.naks));
  naks_seen_ = d.naks;
  const std::uint64_t errors = parser_.stats().errors();
  if (errors > parser_errors_seen_ && parser_log_.ready(now_))
    ROS_WARN("[%s] %llu bad telegrams from the host so far (CRC %llu, length %llu, address %llu): ignored",
             log_name_.c_str(), static_cast<unsigned long long>(errors),
             static_cast<unsigned long long>(parser_.stats().crc_errors),
             static_cast<unsigned long long>(parser_.stats().bad_length),
             static_cast<unsigned long long>(parser_.stats().bad_address));
  parser_errors_seen_ = errors;
}

void SickLmsEmulator::sendScan(const TruthState& truth)
{
  const LaserConfig& l = model_.laser();
  if (l.beams != device_.valueCount() || std::fabs(l.angle_max - 0.5 * device_.angle() * M_PI / 180.0) > 1e-9)
    model_.setLaser(laserForVariant(config_.laser.laser, device_.angle(), device_.resolution()));
  model_.scan(truth, ranges_);
  const sick_lms::Bytes t = device_.scanTelegram(ranges_);
  line_.send(std::string(t.begin(), t.end()));
}

void SickLmsEmulator::truthCb(const nav_msgs::Odometry::ConstPtr& msg)
{
  const TruthState truth = truthFromOdometry(*msg);
  std::lock_guard<std::mutex> lock(mutex_);
  now_ = msg->header.stamp.toSec();
  // After a reset the sensor is back once its restart time has passed.
  const SickLmsDevice::Answer up = device_.poll(now_);
  if (!up.bytes.empty())
    line_.send(std::string(up.bytes.begin(), up.bytes.end()));
  // A scan falls due at each epoch; the sensor sends its latest scan as soon as the line is free, so
  // one that falls due while the last is still on the wire goes out at the first step after.
  if (model_.due(truth))
    pending_ = true;
  if (single_pending_)
  {
    // One scan on request (0x30), behind its ACK, whatever the operating mode.
    single_pending_ = false;
    if (line_.listening())
      sendScan(truth);
    return;
  }
  if (!pending_)
    return;
  if (line_.busy() && device_.streaming())
    return;
  pending_ = false;
  // Nobody listening or output off: no casting.
  if (!device_.streaming() || !line_.listening())
    return;
  sendScan(truth);
}

}  // namespace romeo
