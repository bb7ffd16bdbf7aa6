// romeo/NmeaGpsEmulator: the GPS receiver's end of an emulated serial line. The GpsSampler (the
// simulator's GPS model on ground_truth) releases fixes; each is printed as GGA, GST, RMC and VTG and
// written onto a pseudo-terminal at the line's baud rate, for romeo/NmeaGpsDriver to read. Bytes from
// the host (receiver configuration commands) are read and ignored.
#ifndef ROMEO_ROS_EMU_NMEA_GPS_EMULATOR_H
#define ROMEO_ROS_EMU_NMEA_GPS_EMULATOR_H

#include <string>

#include <Eigen/Geometry>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>

#include "romeo/core/serial/emulated_port.h"
#include "romeo/core/devices/nmea/nmea_gps.h"
#include "romeo/ros/emu/emulated_line.h"
#include "romeo/ros/sim/gps_sampler.h"
#include "romeo/ros/common/params.h"

namespace romeo
{

/// Everything the emulator is configured with (see docs/protocols.md §8, "Emulators").
struct NmeaGpsEmulatorConfig
{
  GpsSimulatorConfig gps;   ///< the GPS model, as the simulator's (config/gps.yaml)
  NmeaOutputConfig nmea;    ///< talker, minute_decimals, geoid_separation, satellites
  EmulatedPortConfig port;  ///< link, baud (38400), queue_limit
};

/// Reads and validates the parameters; throws ConfigError naming the parameter.
NmeaGpsEmulatorConfig readNmeaGpsEmulatorConfig(const ros::NodeHandle& private_nh);

class NmeaGpsEmulator
{
public:
  /// nh: the robot's namespace (ground_truth); pnh: the emulator's own (~connected, ~slave_path).
  NmeaGpsEmulator(ros::NodeHandle nh, ros::NodeHandle pnh, const NmeaGpsEmulatorConfig& config,
                  const Eigen::Isometry3d& mount, const RobotFrames& frames, const std::string& log_name);

private:
  void truthCb(const nav_msgs::Odometry::ConstPtr& msg);

  NmeaGpsEmulatorConfig config_;
  GpsSampler model_;
  EmulatedLine line_;
  ros::Subscriber truth_sub_;
};

}  // namespace romeo

#endif  // ROMEO_ROS_EMU_NMEA_GPS_EMULATOR_H
