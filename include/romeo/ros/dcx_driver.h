// romeo/DcxDriver: the DCX motion controller over its line protocol (docs/protocols.md, DcxLink /
// StreamDcxLink on a serial port, 115200 8N1). `cmd` and `cmd_vel` go through CommandInput, the same
// guard as the simulator's (non-finite rejection, clamping, cmd_timeout watchdog); every control_period the
// guarded reference is sent as a set-point. Feedback lines become `dcx` through the DcxPublisher and
// `joint_states` through the JointStatesPublisher, the components the simulator feeds. Stamps: the
// controller's clock mapped onto ROS time (DeviceClock), so they keep its exact period. Controller
// faults are logged.
#ifndef ROMEO_ROS_DCX_DRIVER_H
#define ROMEO_ROS_DCX_DRIVER_H

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>

#include <ros/ros.h>

#include "romeo/core/ackermann.h"
#include "romeo/core/dcx_link.h"
#include "romeo/core/device_clock.h"
#include "romeo/core/motion_config.h"
#include "romeo/core/serial_session.h"
#include "romeo/ros/command_input.h"
#include "romeo/ros/dcx_publisher.h"
#include "romeo/ros/diagnostics.h"
#include "romeo/ros/joint_states_publisher.h"
#include "romeo/ros/params.h"
#include "romeo/ros/serial_params.h"

namespace romeo
{

/// Everything the driver is configured with (see README, "Hardware drivers").
struct DcxDriverConfig
{
  SerialSessionConfig serial;  ///< port, baud (115200)
  /// From config/vehicle.yaml, as the simulator reads it: limits and cmd_timeout for the guard,
  /// control_period for the set-points, geometry and encoder resolution for the joint states.
  MotionConfig motion;
  DriverDiagnosticsConfig diagnostics;  ///< diagnostic_period; expected_rate (default 1/control_period)
};

/// Reads and validates the parameters; throws ConfigError naming the parameter.
DcxDriverConfig readDcxDriverConfig(const ros::NodeHandle& private_nh);

class DcxDriver : public SerialDevice
{
public:
  DcxDriver(ros::NodeHandle nh, const DcxDriverConfig& config, const RobotFrames& frames, const std::string& log_name);
  ~DcxDriver() override;

  void configure(SerialLine& line, const StopFlag& stop) override;
  void receive(const char* data, std::size_t size) override;

private:
  void controlCb(const ros::TimerEvent& event);
  void publish(const dcx::Feedback& feedback, const ros::Time& arrival);
  void reportStatus(std::uint16_t status, std::uint32_t seq, double now);
  void controllerStatus(DiagnosticStatus& status);

  DcxDriverConfig config_;
  std::string log_name_;
  CommandInput input_;
  DcxPublisher dcx_publisher_;
  JointStatesPublisher joints_publisher_;
  std::uint32_t seq_ = 0;
  // Reader thread only:
  DeviceClock clock_;
  WheelSpin wheel_spin_;
  bool have_ticks_ = false;
  std::int64_t last_ticks_ = 0;
  std::uint64_t errors_seen_ = 0;
  LogThrottle error_log_{ 10.0 }, fault_log_{ 5.0 }, watchdog_log_{ 5.0 }, rejected_log_{ 5.0 };
  SessionLogger logger_;
  StreamDcxLink link_;
  // The controller's last feedback, for diagnostics (written by the reader thread).
  std::atomic<int> last_status_{ -1 };  ///< kStatus* bits; -1 none since connecting
  std::atomic<std::uint32_t> last_seq_{ 0 };
  SerialSession session_;  ///< stopped (joined) before anything it calls goes away
  DriverDiagnostics diagnostics_;
  ros::Timer timer_;
};

}  // namespace romeo

#endif  // ROMEO_ROS_DCX_DRIVER_H
