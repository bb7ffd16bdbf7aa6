// The KVH DSP-3000's output side as its emulator runs it: the output mode the host selected with
// R, A or P (Z zeroes the integrated angle and keeps the mode), and the line printed for each rate
// sample in that mode. ROS-free.
#ifndef ROMEO_CORE_DEVICES_DSP3000_DSP3000_DEVICE_H
#define ROMEO_CORE_DEVICES_DSP3000_DSP3000_DEVICE_H

#include <string>

#include "romeo/core/devices/dsp3000/dsp3000.h"

namespace romeo
{

class Dsp3000Device
{
public:
  /// Obeys one host command.
  void command(dsp3000::Command command);
  /// The line for one sample: rate_dps (deg/s, + counter-clockwise) held over period_s (s), printed as
  /// the rate (R, the power-up mode), the angle turned in the period (A, deg) or the angle integrated
  /// since the last Z (P, deg). valid = false prints flag 0.
  std::string line(double rate_dps, double period_s, bool valid);

  dsp3000::Mode mode() const { return mode_; }
  /// Angle integrated since the last Z, deg.
  double integratedAngle() const { return angle_; }

private:
  dsp3000::Mode mode_ = dsp3000::Mode::Rate;
  double angle_ = 0.0;
};

}  // namespace romeo

#endif  // ROMEO_CORE_DEVICES_DSP3000_DSP3000_DEVICE_H
