// romeo/Dsp3000GyroDriver: a KVH DSP-3000 fibre-optic gyro on a serial port (38400 8N1). Puts the
// gyro in rate mode (RRR) on every connection and turns its lines (deg/s, valid flag) into GyroSamples
// for the GyroPublisher, the component the gyro simulator feeds. A line flagged 0 (fault) is not
// published. The published variance is the one the datasheet figures of config/gyro.yaml imply
// (GyroModel::variance: ARW² · rate + bias-instability σ²). Stamp: when the line's first byte left
// the gyro (its end's arrival less its wire time).
#ifndef ROMEO_ROS_DSP3000_DRIVER_H
#define ROMEO_ROS_DSP3000_DRIVER_H

#include <functional>
#include <string>

#include <ros/ros.h>

#include "romeo/core/dsp3000.h"
#include "romeo/core/serial_session.h"
#include "romeo/ros/diagnostics.h"
#include "romeo/ros/gyro_publisher.h"
#include "romeo/ros/params.h"
#include "romeo/ros/serial_params.h"

namespace romeo
{

/// Everything the driver is configured with (see README, "Hardware drivers").
struct Dsp3000DriverConfig
{
  SerialSessionConfig serial;       ///< port, baud (38400)
  double variance = 0.0;            ///< (rad/s)² published as angular_velocity_covariance[8]
  double range_dps = 375.0;         ///< input range: a reading at or beyond it is marked saturated
  std::string link = "gyro_link";   ///< the gyro's URDF link: the frame id
  DriverDiagnosticsConfig diagnostics;  ///< diagnostic_period; expected_rate (default gyro.yaml's rate_hz)
};

/// Reads and validates the parameters (the gyro.yaml figures give the variance).
Dsp3000DriverConfig readDsp3000DriverConfig(const ros::NodeHandle& private_nh);

class Dsp3000Driver : public SerialDevice
{
public:
  Dsp3000Driver(ros::NodeHandle nh, const Dsp3000DriverConfig& config, const RobotFrames& frames,
                const std::string& log_name);
  ~Dsp3000Driver() override;

  void configure(SerialLine& line, const StopFlag& stop) override;
  void receive(const char* data, std::size_t size) override;
  void reset() override { parser_.reset(); }

private:
  void publish(const dsp3000::Sample& sample, double stamp, double now);

  Dsp3000DriverConfig config_;
  std::string log_name_;
  GyroPublisher publisher_;
  dsp3000::LineParser parser_;
  bool in_line_ = true;  ///< joined the line mid-line: skip to the first line end
  std::uint64_t errors_seen_ = 0, faults_ = 0;
  LogThrottle error_log_{ 10.0 }, fault_log_{ 5.0 }, saturation_log_{ 5.0 };
  SessionLogger logger_;
  SerialSession session_;  ///< stopped (joined) before anything it calls goes away
  DriverDiagnostics diagnostics_;
};

}  // namespace romeo

#endif  // ROMEO_ROS_DSP3000_DRIVER_H
