// romeo/NmeaGpsDriver: a GNSS receiver speaking NMEA 0183 on a serial port. Its sentences go through the
// core parser and fix combiner into the GpsPublisher, the same component the GPS simulator feeds, so
// gps/fix and gps/vel are identical in type, frame and conventions. Covariance from GST when the
// receiver sends it (DIAGONAL_KNOWN), else from HDOP and the fix quality (APPROXIMATED). Stamps: the
// receiver's UTC time of validity (use_receiver_time, default), or the arrival time.
#ifndef ROMEO_ROS_NMEA_GPS_DRIVER_H
#define ROMEO_ROS_NMEA_GPS_DRIVER_H

#include <functional>
#include <string>

#include <ros/ros.h>

#include "romeo/core/nmea.h"
#include "romeo/core/nmea_fix.h"
#include "romeo/core/nmea_gnss.h"
#include "romeo/core/serial_session.h"
#include "romeo/ros/diagnostics.h"
#include "romeo/ros/gps_publisher.h"
#include "romeo/ros/params.h"
#include "romeo/ros/serial_params.h"

namespace romeo
{

/// Everything the driver is configured with (see README, "Hardware drivers").
struct NmeaGpsDriverConfig
{
  SerialSessionConfig serial;        ///< port, baud (default 38400: four sentences at 5 Hz need > 9600)
  NmeaFixConfig fix;                 ///< vel_sigma_h
  nmea::FixCombinerConfig combiner;  ///< σ per fix quality for the HDOP fallback (defaults: docs/protocols.md)
  bool use_receiver_time = true;     ///< stamp = the fix's UTC time (nearest day to arrival); false: arrival
  std::string link = "gps_link";     ///< the antenna's URDF link: the frame id
  DriverDiagnosticsConfig diagnostics;  ///< diagnostic_period; expected_rate (default 5 Hz, config/gps.yaml's)
};

/// Reads and validates the parameters; throws ConfigError naming the parameter.
NmeaGpsDriverConfig readNmeaGpsDriverConfig(const ros::NodeHandle& private_nh);

class NmeaGpsDriver : public SerialDevice
{
public:
  /// Starts the port thread; returns at once (a missing port is retried, not fatal).
  NmeaGpsDriver(ros::NodeHandle nh, const NmeaGpsDriverConfig& config, const RobotFrames& frames,
                const std::string& log_name);
  ~NmeaGpsDriver() override;

  void configure(SerialLine& line, const StopFlag& stop) override;
  void receive(const char* data, std::size_t size) override;
  void reset() override;

private:
  void publish(const nmea::Fix& fix, double arrival);

  NmeaGpsDriverConfig config_;
  std::string log_name_;
  GpsPublisher publisher_;
  nmea::Parser parser_;
  nmea::FixCombiner combiner_;
  std::uint64_t errors_seen_ = 0;
  LogThrottle error_log_{ 10.0 };
  SessionLogger logger_;
  SerialSession session_;  ///< stopped (joined) before anything it calls goes away
  DriverDiagnostics diagnostics_;
};

}  // namespace romeo

#endif  // ROMEO_ROS_NMEA_GPS_DRIVER_H
