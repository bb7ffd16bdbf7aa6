// An emulator's serial line on the ROS side: opens the EmulatedPort when the emulator starts, sets
// ~slave_path (the pseudo-terminal, e.g. /dev/pts/3) and logs it with the symlink, offers the service
// ~connected (std_srvs/SetBool: false unplugs the line, true plugs it in again on a new
// pseudo-terminal behind the same symlink), warns when the line cannot keep up, and reports the line on
// /diagnostics as "<emulator>: line" (docs/diagnostics.md).
#ifndef ROMEO_ROS_EMULATED_LINE_H
#define ROMEO_ROS_EMULATED_LINE_H

#include <mutex>
#include <string>

#include <ros/ros.h>
#include <std_srvs/SetBool.h>

#include "romeo/core/emulated_port.h"
#include "romeo/core/log_throttle.h"
#include "romeo/ros/diagnostics.h"

namespace romeo
{

class EmulatedLine
{
public:
  /// pnh: the emulator's private node handle; device: what it emulates, for the log ("NMEA GPS").
  /// Throws SerialError when the pseudo-terminal or the symlink cannot be made, ConfigError for a bad
  /// diagnostic_period.
  EmulatedLine(ros::NodeHandle pnh, const EmulatedPortConfig& config, EmulatedPort::Receiver receiver,
               const std::string& log_name, const std::string& device);
  ~EmulatedLine();

  /// Queues bytes for the driver; warns (at most every 5 s) when a message had to be dropped.
  void send(std::string bytes, int baud_after = 0);
  /// True while a driver has the port open (emulators skip the casting otherwise).
  bool listening() const { return port_.listening(); }
  /// True while output is still on the wire.
  bool busy() const { return port_.busy(); }
  int baud() const { return port_.baud(); }

private:
  bool connectedCb(std_srvs::SetBool::Request& req, std_srvs::SetBool::Response& res);
  void announce();
  void lineStatus(DiagnosticStatus& status);

  ros::NodeHandle pnh_;
  EmulatedPortConfig config_;
  std::string log_name_, device_;
  std::mutex log_mutex_;
  LogThrottle drop_log_{ 5.0 };
  ros::ServiceServer connected_srv_;
  std::uint64_t dropped_reported_ = 0;  ///< messages_dropped at the last diagnostics report
  EmulatedPort port_;  ///< its threads are joined before anything they may use goes away
  Diagnostics diagnostics_;
};

}  // namespace romeo

#endif  // ROMEO_ROS_EMULATED_LINE_H
