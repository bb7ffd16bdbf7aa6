// Stamps for a device that carries its own clock (the DCX feedback's controller time): host time =
// device time + offset, with the offset estimated from the least-delayed sample seen, so the stamps
// keep the device's exact spacing instead of the reader thread's scheduling jitter. ROS-free.
#ifndef ROMEO_CORE_TIME_DEVICE_CLOCK_H
#define ROMEO_CORE_TIME_DEVICE_CLOCK_H

namespace romeo
{

class DeviceClock
{
public:
  /// max_drift: how fast (s/s) the offset may grow between samples, to follow a drifting clock.
  explicit DeviceClock(double max_drift = 1e-4) : max_drift_(max_drift) {}

  /// Host time (s) of a sample taken at device_time (s), whose transmission started at `sent` (s,
  /// host clock: arrival less wire time). Strictly increasing while the device time increases (at
  /// least half the device's spacing apart); no later than `sent` once the offset has settled; a
  /// device clock that stands still or goes back (a restarted controller) starts afresh.
  double stamp(double device_time, double sent);
  void reset() { have_ = false; }

private:
  double max_drift_;
  bool have_ = false;
  double offset_ = 0.0;
  double last_device_ = 0.0;
};

}  // namespace romeo

#endif  // ROMEO_CORE_TIME_DEVICE_CLOCK_H
