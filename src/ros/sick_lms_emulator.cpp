#include "romeo/ros/sick_lms_emulator.h"

#include "romeo/ros/truth_state.h"

#include <cmath>

#include "romeo/ros/serial_params.h"

namespace romeo
{
namespace
{
sick_lms::ParserConfig fromHost()
{
  sick_lms::ParserConfig c;
  c.address = sick_lms::kHostAddress;
  return c;
}
}  // namespace

SickLmsEmulatorConfig readSickLmsEmulatorConfig(const ros::NodeHandle& pnh)
{
  SickLmsEmulatorConfig c;
  c.laser = readLaserSimConfig(pnh);
  c.port = readEmulatedPortConfig(pnh, 9600);
  c.port.baud = 9600;  // the sensor powers up at 9600 whatever a parameter says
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

SickLmsEmulator::SickLmsEmulator(ros::NodeHandle nh, ros::NodeHandle pnh, const SickLmsEmulatorConfig& config,
                                 std::shared_ptr<const World> world, const Eigen::Isometry3d& mount,
                                 const std::string& log_name)
  : config_(config)
  , parser_(fromHost())
  , model_(laserForVariant(config.laser.laser, device_.angle(), device_.resolution()), config.laser.seed,
           std::move(world), mount, config.laser.robot_id, log_name)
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
    SickLmsDevice::Answer a = device_.handle(f.telegram);
    line_.send(std::string(a.bytes.begin(), a.bytes.end()), a.baud_after);
  }
}

void SickLmsEmulator::truthCb(const nav_msgs::Odometry::ConstPtr& msg)
{
  // A scan falls due at each epoch; the sensor sends its latest scan as soon as the line is free, so
  // one that falls due while the last is still on the wire goes out at the first step after.
  if (model_.due(truthFromOdometry(*msg)))
    pending_ = true;
  if (!pending_)
    return;
  std::lock_guard<std::mutex> lock(mutex_);
  if (line_.busy() && device_.streaming())
    return;
  pending_ = false;
  // Nobody listening or output off: no casting.
  if (!device_.streaming() || !line_.listening())
    return;
  const LaserConfig& l = model_.laser();
  if (l.beams != device_.valueCount() || std::fabs(l.angle_max - 0.5 * device_.angle() * M_PI / 180.0) > 1e-9)
    model_.setLaser(laserForVariant(config_.laser.laser, device_.angle(), device_.resolution()));
  model_.scan(truthFromOdometry(*msg), ranges_);
  const sick_lms::Bytes t = device_.scanTelegram(ranges_);
  line_.send(std::string(t.begin(), t.end()));
}

}  // namespace romeo
