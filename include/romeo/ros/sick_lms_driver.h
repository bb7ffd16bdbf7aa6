// romeo/SickLmsDriver: a SICK LMS 2xx on a serial port. On every connection it runs the start-up
// (finds the sensor's rate from 9600 up, switches to `baud`, sets the variant, mm units, continuous
// output), then decodes the 0xB0 scans into the LaserPublisher, the component the laser simulator
// feeds: `scan` with REP-117 values (+Inf no return or an error code, -Inf closer than range_min).
// Stamp: arrival of the telegram's end less its wire time.
#ifndef ROMEO_ROS_SICK_LMS_DRIVER_H
#define ROMEO_ROS_SICK_LMS_DRIVER_H

#include <functional>
#include <string>
#include <vector>

#include <ros/ros.h>

#include "romeo/core/serial_session.h"
#include "romeo/ros/diagnostics.h"
#include "romeo/core/sick_lms.h"
#include "romeo/core/sick_lms_startup.h"
#include "romeo/ros/laser_publisher.h"
#include "romeo/ros/params.h"
#include "romeo/ros/serial_params.h"

namespace romeo
{

/// Everything the driver is configured with (see README, "Hardware drivers").
struct SickLmsDriverConfig
{
  SerialSessionConfig serial;      ///< port, baud (the working rate, default 38400)
  SickLmsStartupConfig startup;    ///< angle, resolution, units (mm), reply_timeout
  double range_min = 0.1;          ///< m; closer readings are published as -Inf
  std::string link = "laser_link"; ///< the laser's URDF link: the frame id
  /// diagnostic_period; expected_rate (default: what the line carries, 1/scan_time of the start-up's setup)
  DriverDiagnosticsConfig diagnostics;
  bool expected_rate_given = false;  ///< `expected_rate` was set: kept after the start-up
};

/// Reads and validates the parameters; throws ConfigError naming the parameter.
SickLmsDriverConfig readSickLmsDriverConfig(const ros::NodeHandle& private_nh);

/// The scan's fixed fields for what the start-up set: angles, beam time, the line-limited scan time
/// (a scan telegram's wire time at `baud`, at least a mirror turn), and the units' range.
LaserPublisherConfig sickPublisherConfig(const SickLmsSetup& setup, double range_min, const std::string& frame_id);

class SickLmsDriver : public SerialDevice
{
public:
  SickLmsDriver(ros::NodeHandle nh, const SickLmsDriverConfig& config, const RobotFrames& frames,
                const std::string& log_name);
  ~SickLmsDriver() override;

  void configure(SerialLine& line, const StopFlag& stop) override;
  void receive(const char* data, std::size_t size) override;
  void idle() override;
  void reset() override { parser_.reset(); }

private:
  void handle(const std::vector<sick_lms::Frame>& frames);
  void noteStartup(const sick_lms::ParserStats& before);

  SickLmsDriverConfig config_;
  std::string log_name_;
  std::string frame_id_;
  LaserPublisher publisher_;
  sick_lms::FrameParser parser_;
  SickLmsSetup setup_;
  double range_max_ = 0.0;
  std::vector<float> ranges_;
  std::uint64_t errors_seen_ = 0;
  /// Errors and garbage of the start-ups' baud searches (reader thread): not counted in diagnostics.
  std::uint64_t startup_crc_ = 0, startup_errors_ = 0, startup_garbage_ = 0;
  LogThrottle error_log_{ 10.0 };
  SessionLogger logger_;
  SerialSession session_;  ///< stopped (joined) before anything it calls goes away
  DriverDiagnostics diagnostics_;
};

}  // namespace romeo

#endif  // ROMEO_ROS_SICK_LMS_DRIVER_H
