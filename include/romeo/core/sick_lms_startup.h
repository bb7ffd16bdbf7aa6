// The SICK LMS 2xx start-up a driver runs on a freshly opened port: find the sensor's line speed
// (it powers up at 9600 but keeps a faster rate across a driver restart), switch to the working rate,
// set the scan variant (e.g. 180 deg at 0.5 deg), set the range units (mm) and the 8 m / 80 m
// measuring mode through installation mode and the configuration block, and start continuous output.
// Every step waits for ACK and the reply, and a failure names the step. ROS-free; the line is behind SickLmsLink.
#ifndef ROMEO_CORE_SICK_LMS_STARTUP_H
#define ROMEO_CORE_SICK_LMS_STARTUP_H

#include <atomic>
#include <optional>
#include <string>

#include "romeo/core/serial_line.h"
#include "romeo/core/sick_lms.h"
#include "romeo/core/sick_lms_commands.h"

namespace romeo
{

/// What the driver sets up; field names are the ROS parameter names.
struct SickLmsStartupConfig
{
  int baud = 38400;              ///< working line speed: 9600, 19200, 38400 or 500000
  int angle_deg = 180;           ///< scan angle: 100 or 180
  int resolution_cdeg = 50;      ///< angular resolution in 1/100 deg: 50 or 100 (25 is not supported)
  bool millimetres = true;       ///< range units mm (8.18 m range) rather than cm (81.8 m)
  double reply_timeout = 0.5;    ///< s to wait for each reply, on top of the telegrams' wire time
  std::string password = "SICK_LMS";  ///< installation-mode password

  /// Throws ConfigError naming the first offending parameter.
  void validate() const;
  sick_lms::Resolution resolution() const { return static_cast<sick_lms::Resolution>(resolution_cdeg); }
  sick_lms::Units units() const { return millimetres ? sick_lms::Units::Millimetres : sick_lms::Units::Centimetres; }
};

/// The host's side of the line during start-up.
class SickLmsLink
{
public:
  virtual ~SickLmsLink() = default;
  virtual void send(const sick_lms::Bytes& bytes) = 0;
  /// Switches the host's line speed (bit/s) and forgets partial input.
  virtual void setBaud(int baud) = 0;
  virtual int baud() const = 0;
  /// The next telegram, ACK or NAK within timeout_s (s); empty on timeout.
  virtual std::optional<sick_lms::Frame> receive(double timeout_s) = 0;
};

/// What the start-up found and set.
struct SickLmsSetup
{
  int found_baud = 0;  ///< the rate the sensor answered at
  int baud = 0;        ///< the rate now in use
  int angle_deg = 0;
  sick_lms::Resolution resolution = sick_lms::Resolution::Half;
  sick_lms::Units units = sick_lms::Units::Centimetres;
};

/// Runs the start-up. Throws SerialError naming the failed step ("no answer at 9600, 38400 ... baud",
/// "set variant 180 deg x 0.50 deg: refused", ...). stop, if given, ends the wait early (throws).
SickLmsSetup startSickLms(SickLmsLink& link, const SickLmsStartupConfig& config,
                          const std::atomic<bool>* stop = nullptr);

/// SickLmsLink over an open SerialLine, parsing with `parser` (which the driver keeps using after).
class SerialSickLink : public SickLmsLink
{
public:
  SerialSickLink(SerialLine& port, sick_lms::FrameParser& parser) : port_(port), parser_(parser) {}
  void send(const sick_lms::Bytes& bytes) override;
  void setBaud(int baud) override;
  int baud() const override { return port_.baud(); }
  std::optional<sick_lms::Frame> receive(double timeout_s) override;

private:
  SerialLine& port_;
  sick_lms::FrameParser& parser_;
  std::vector<sick_lms::Frame> pending_;
};

}  // namespace romeo

#endif  // ROMEO_CORE_SICK_LMS_STARTUP_H
