// The serial-line parameters of the hardware drivers and the emulators, and how a driver logs what
// happens on its line.
//   driver:   port (path), baud, retry_initial, retry_max, retry_factor (s, s, -), data_timeout (s),
//             open_grace, error_repeat (s), capture (file to record the line into), replay (capture file
//             to read instead of the port), replay_rate (1 captured pace, 0 as fast as possible)
//   emulator: port (the symlink it creates: the driver's port), baud, queue_limit
#ifndef ROMEO_ROS_SERIAL_PARAMS_H
#define ROMEO_ROS_SERIAL_PARAMS_H

#include <string>

#include <ros/node_handle.h>

#include "romeo/core/emulated_port.h"
#include "romeo/core/log_throttle.h"
#include "romeo/core/serial_session.h"

namespace romeo
{

/// Reads the driver's line parameters (each optional; baud defaults to default_baud, port to
/// /dev/ttyUSB0) and validates them; throws ConfigError naming the parameter.
SerialSessionConfig readSerialSessionConfig(const ros::NodeHandle& private_nh, int default_baud);

/// Reads the emulator's line parameters (baud defaults to default_baud) and validates them.
EmulatedPortConfig readEmulatedPortConfig(const ros::NodeHandle& private_nh, int default_baud);

/// Logs a SerialSession's reports: ERROR when the port cannot be opened, is lost or the device does
/// not come up, WARN when the line falls silent, INFO when connected, waiting (open_grace) or a replay
/// has finished. While the same failure repeats
/// it is logged the first time and then at most once per repeat_period (s), with the attempt count.
class SessionLogger
{
public:
  explicit SessionLogger(const std::string& log_name, double repeat_period = 30.0);
  void operator()(SessionEvent event, const std::string& message, double retry_in);

private:
  std::string log_name_;
  double repeat_period_;
  LogThrottle repeat_;
  SessionEvent last_ = SessionEvent::Connected;
  int failures_ = 0;
};

}  // namespace romeo

#endif  // ROMEO_ROS_SERIAL_PARAMS_H
