// romeo/SickLmsEmulator: the SICK LMS 2xx's end of an emulated serial line. It powers up at 9600 baud
// and answers the host's telegrams as the sensor does (SickLmsDevice: ACK + reply, baud changes after
// the reply, status, type, errors, reset and power-on, variant, units and measuring mode, operating
// modes), so third-party drivers (sicktoolbox, Player, MRPT) start it as they would the sensor. While
// continuous output is on and a driver listens, each scan the LaserSampler casts (the simulator's
// laser model on ground_truth, with the variant the host set) goes out as a 0xB0 telegram paced at
// the line's rate; a single scan asked for with 0x30 goes out at the next ground_truth. Like the
// sensor, it sends its latest scan as soon as the line is free: at 38400 baud a 361-value scan takes
// 0.19 s, so the 10 Hz epochs give about 5 scans/s, each cast when it is sent. Telegrams it NAKs and
// telegrams the frame parser rejects (CRC, length) are logged, at most every 5 s.
#ifndef ROMEO_ROS_EMU_SICK_LMS_EMULATOR_H
#define ROMEO_ROS_EMU_SICK_LMS_EMULATOR_H

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>

#include "romeo/core/common/manager_context.h"
#include "romeo/core/serial/emulated_port.h"
#include "romeo/core/common/log_throttle.h"
#include "romeo/core/devices/sick_lms/sick_lms.h"
#include "romeo/core/devices/sick_lms/sick_lms_device.h"
#include "romeo/ros/emu/emulated_line.h"
#include "romeo/ros/sim/laser_sampler.h"
#include "romeo/ros/sim/truth_state.h"

namespace romeo
{

/// Everything the emulator is configured with (see docs/protocols.md §8, "Emulators").
struct SickLmsEmulatorConfig
{
  LaserSimConfig laser;     ///< rate, noise, range and world as the simulator's (config/laser.yaml);
                            ///< the angles and beams follow the variant the host sets
  EmulatedPortConfig port;  ///< link, queue_limit; baud is the power-up 9600 (the host changes it)
  SickLmsDeviceConfig device;  ///< type (0xBA), reset_time
};

/// Reads and validates the parameters; throws ConfigError naming the parameter.
SickLmsEmulatorConfig readSickLmsEmulatorConfig(const ros::NodeHandle& private_nh);

/// The laser model's configuration for a sensor variant: angle_min = -angle/2, values at resolution.
LaserConfig laserForVariant(const LaserConfig& base, int angle_deg, sick_lms::Resolution resolution);

class SickLmsEmulator
{
public:
  /// context: the manager's (the world and the vehicles the scans see; it outlives this).
  SickLmsEmulator(ros::NodeHandle nh, ros::NodeHandle pnh, ManagerContext& context, const SickLmsEmulatorConfig& config,
                  const Eigen::Isometry3d& mount, const std::string& log_name);

private:
  void truthCb(const nav_msgs::Odometry::ConstPtr& msg);
  void requests(const char* data, std::size_t size);  // the line's reader thread
  void sendScan(const TruthState& truth);              // call with mutex_ held
  void logRejections();                                // call with mutex_ held

  SickLmsEmulatorConfig config_;
  std::string log_name_;
  /// Guards device_, parser_, model_ and the rest below: the ROS thread and the line's reader share them.
  std::mutex mutex_;
  SickLmsDevice device_;
  sick_lms::FrameParser parser_;
  LaserSampler model_;
  std::vector<float> ranges_;
  bool pending_ = false;         ///< a scan fell due and waits for the line
  bool single_pending_ = false;  ///< the host asked for one scan (0x30)
  double now_ = 0.0;             ///< s, stamp of the latest ground_truth: the device's clock
  std::uint64_t naks_seen_ = 0, parser_errors_seen_ = 0;
  LogThrottle nak_log_{ 5.0 }, parser_log_{ 5.0 };
  EmulatedLine line_;
  ros::Subscriber truth_sub_;
};

}  // namespace romeo

#endif  // ROMEO_ROS_EMU_SICK_LMS_EMULATOR_H
