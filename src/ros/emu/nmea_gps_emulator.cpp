#include "romeo/ros/emu/nmea_gps_emulator.h"

#include "romeo/ros/sim/truth_state.h"

#include "romeo/ros/common/serial_params.h"

namespace romeo
{

NmeaGpsEmulatorConfig readNmeaGpsEmulatorConfig(const ros::NodeHandle& pnh)
{
  NmeaGpsEmulatorConfig c;
  c.gps = readGpsSimulatorConfig(pnh);
  readParam(pnh, "talker", c.nmea.talker);
  readParam(pnh, "minute_decimals", c.nmea.minute_decimals);
  readParam(pnh, "geoid_separation", c.nmea.geoid_separation);
  readParam(pnh, "satellites", c.nmea.satellites);
  c.nmea.validate();
  c.port = readEmulatedPortConfig(pnh, 38400);
  return c;
}

NmeaGpsEmulator::NmeaGpsEmulator(ros::NodeHandle nh, ros::NodeHandle pnh, const NmeaGpsEmulatorConfig& config,
                                 const Eigen::Isometry3d& mount, const RobotFrames& frames,
                                 const std::string& log_name)
  : config_(config)
  , model_(config.gps, mount, frames, log_name)
  , line_(pnh, config.port, nullptr, log_name, "NMEA GPS receiver")
{
  truth_sub_ = nh.subscribe("ground_truth", 100, &NmeaGpsEmulator::truthCb, this, ros::TransportHints().tcpNoDelay());
}

void NmeaGpsEmulator::truthCb(const nav_msgs::Odometry::ConstPtr& msg)
{
  // The model runs whether or not a driver listens, so its error processes stay continuous; a fix
  // released is written at once, as a receiver does at the end of its latency.
  for (const GpsFix& f : model_.update(truthFromOdometry(*msg)))
    line_.send(encodeFixSentences(f, config_.nmea));
}

}  // namespace romeo
