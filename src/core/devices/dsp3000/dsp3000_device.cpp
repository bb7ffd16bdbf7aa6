#include "romeo/core/devices/dsp3000/dsp3000_device.h"

#include <cmath>

namespace romeo
{

void Dsp3000Device::command(dsp3000::Command command)
{
  if (command == dsp3000::Command::Zero)
    angle_ = 0.0;
  mode_ = dsp3000::modeAfter(command, mode_);
}

std::string Dsp3000Device::line(double rate_dps, double period_s, bool valid)
{
  // The integral runs in every mode, so P after R reports the angle since the last Z, as a fibre
  // optic gyro's integrator would.
  const double increment = std::isfinite(rate_dps) ? rate_dps * period_s : 0.0;
  angle_ += increment;
  switch (mode_)
  {
    case dsp3000::Mode::IncrementalAngle:
      return dsp3000::encodeLine(increment, valid);
    case dsp3000::Mode::IntegratedAngle:
      return dsp3000::encodeLine(angle_, valid);
    case dsp3000::Mode::Rate:
      break;
  }
  return dsp3000::encodeLine(rate_dps, valid);
}

}  // namespace romeo
