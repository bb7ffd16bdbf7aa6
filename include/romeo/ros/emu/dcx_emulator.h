// romeo/DcxEmulator: the DCX motion controller's end of an emulated serial line, and the link between
// the hardware path and the simulator's physics in hil.launch. Set-points read from the line go
// through the DcxController (limits, its own watchdog and status bits) and are published as the
// physics' reference on `hil/cmd` (romeo/DriveCommand; MotionSimulator's `cmd` is remapped there and
// its own guard stays the physics' last link). The simulated DCX measurements (MotionSimulator's
// DcxMeasurementModel, remapped from `dcx` to `hil/dcx`) go back on the line as feedback, at the line's rate.
#ifndef ROMEO_ROS_EMU_DCX_EMULATOR_H
#define ROMEO_ROS_EMU_DCX_EMULATOR_H

#include <mutex>
#include <string>

#include <ros/ros.h>

#include "romeo/DcxState.h"
#include "romeo/core/devices/dcx/dcx_controller.h"
#include "romeo/core/devices/dcx/dcx_protocol.h"
#include "romeo/core/serial/emulated_port.h"
#include "romeo/core/vehicle/motion_config.h"
#include "romeo/ros/emu/emulated_line.h"

namespace romeo
{

/// Everything the emulator is configured with (see docs/protocols.md §8, "Emulators").
struct DcxEmulatorConfig
{
  MotionConfig motion;      ///< limits and cmd_timeout (config/vehicle.yaml), as the simulator's
  EmulatedPortConfig port;  ///< link, baud (115200), queue_limit
};

/// Reads and validates the parameters; throws ConfigError naming the parameter.
DcxEmulatorConfig readDcxEmulatorConfig(const ros::NodeHandle& private_nh);

class DcxEmulator
{
public:
  /// nh: the robot's namespace (hil/cmd out, hil/dcx in); pnh: the emulator's own.
  DcxEmulator(ros::NodeHandle nh, ros::NodeHandle pnh, const DcxEmulatorConfig& config, const std::string& log_name);

private:
  void measurementCb(const DcxState::ConstPtr& msg);
  void setpoints(const char* data, std::size_t size);  // the line's reader thread

  std::mutex mutex_;  ///< guards controller_, parser_ and the clock origin
  DcxController controller_;
  dcx::Parser parser_;
  bool started_ = false;
  double start_ = 0.0;  ///< s, ROS time of the first measurement: the controller clock's zero
  ros::Publisher cmd_pub_;
  EmulatedLine line_;
  ros::Subscriber measurement_sub_;
};

}  // namespace romeo

#endif  // ROMEO_ROS_EMU_DCX_EMULATOR_H
