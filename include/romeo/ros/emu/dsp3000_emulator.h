// romeo/Dsp3000Emulator: the KVH DSP-3000's end of an emulated serial line. The GyroSampler (the
// simulator's gyro model on ground_truth) gives samples at their epochs; each is printed in the mode
// the host selected (R rate, A incremental angle, P integrated angle; Z zeroes) and written onto a
// pseudo-terminal at 38400 baud, for romeo/Dsp3000GyroDriver.
#ifndef ROMEO_ROS_EMU_DSP3000_EMULATOR_H
#define ROMEO_ROS_EMU_DSP3000_EMULATOR_H

#include <mutex>
#include <string>

#include <Eigen/Geometry>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>

#include "romeo/core/devices/dsp3000/dsp3000.h"
#include "romeo/core/devices/dsp3000/dsp3000_device.h"
#include "romeo/core/serial/emulated_port.h"
#include "romeo/ros/emu/emulated_line.h"
#include "romeo/ros/sim/gyro_sampler.h"

namespace romeo
{

/// Everything the emulator is configured with (see docs/protocols.md §8, "Emulators").
struct Dsp3000EmulatorConfig
{
  GyroSimulatorConfig gyro;  ///< the gyro model, as the simulator's (config/gyro.yaml)
  EmulatedPortConfig port;   ///< link, baud (38400), queue_limit
};

/// Reads and validates the parameters; throws ConfigError naming the parameter.
Dsp3000EmulatorConfig readDsp3000EmulatorConfig(const ros::NodeHandle& private_nh);

class Dsp3000Emulator
{
public:
  Dsp3000Emulator(ros::NodeHandle nh, ros::NodeHandle pnh, const Dsp3000EmulatorConfig& config,
                  const Eigen::Isometry3d& mount, const std::string& log_name);

private:
  void truthCb(const nav_msgs::Odometry::ConstPtr& msg);
  void commands(const char* data, std::size_t size);  // the line's reader thread

  Dsp3000EmulatorConfig config_;
  GyroSampler model_;
  std::mutex mutex_;  ///< guards device_ and commands_: the ROS thread and the line's reader share them
  Dsp3000Device device_;
  dsp3000::CommandParser commands_;
  EmulatedLine line_;
  ros::Subscriber truth_sub_;
};

}  // namespace romeo

#endif  // ROMEO_ROS_EMU_DSP3000_EMULATOR_H
