// romeo/SonarDriver: the ultrasonic ring's serial line (docs/protocols.md, "Sonar ring line protocol",
// 38400 8N1 for 8 sonars at 10 Hz). Each reading line goes to the SonarPublisher, the component the
// sonar simulator feeds: sonar/<i>, REP-117 values (+Inf no echo, -Inf closer than range_min). Stamp:
// when the line's first byte left the ring (its end's arrival less its wire time).
#ifndef ROMEO_ROS_SONAR_DRIVER_H
#define ROMEO_ROS_SONAR_DRIVER_H

#include <functional>
#include <string>

#include <ros/ros.h>

#include "romeo/core/serial_session.h"
#include "romeo/ros/diagnostics.h"
#include "romeo/core/sonar_line.h"
#include "romeo/ros/params.h"
#include "romeo/ros/serial_params.h"
#include "romeo/ros/sonar_publisher.h"

namespace romeo
{

/// Everything the driver is configured with (see README, "Hardware drivers").
struct SonarDriverConfig
{
  SerialSessionConfig serial;          ///< port, baud (38400)
  int count = 8;                       ///< sonars in the ring: readings of other indices are dropped
  double field_of_view = 25.0 * M_PI / 180.0;  ///< rad, full cone, as published
  double range_min = 0.15;             ///< m
  double range_max = 6.0;              ///< m
  DriverDiagnosticsConfig diagnostics;  ///< diagnostic_period; expected_rate (readings/s: count x sonar.yaml's rate)
};

/// Reads and validates the parameters (the same names as config/sonar.yaml).
SonarDriverConfig readSonarDriverConfig(const ros::NodeHandle& private_nh);

class SonarDriver : public SerialDevice
{
public:
  SonarDriver(ros::NodeHandle nh, const SonarDriverConfig& config, const RobotFrames& frames,
              const std::string& log_name);
  ~SonarDriver() override;

  void configure(SerialLine&, const StopFlag&) override {}  // the ring has no commands
  void receive(const char* data, std::size_t size) override;
  void reset() override { parser_.reset(); }

private:
  void publish(const sonar_line::Reading& reading, const ros::Time& stamp, double now);

  SonarDriverConfig config_;
  std::string log_name_;
  SonarPublisher publisher_;
  sonar_line::Parser parser_;
  std::uint64_t errors_seen_ = 0, strays_ = 0;
  LogThrottle error_log_{ 10.0 }, stray_log_{ 10.0 };
  SessionLogger logger_;
  SerialSession session_;  ///< stopped (joined) before anything it calls goes away
  DriverDiagnostics diagnostics_;
};

}  // namespace romeo

#endif  // ROMEO_ROS_SONAR_DRIVER_H
