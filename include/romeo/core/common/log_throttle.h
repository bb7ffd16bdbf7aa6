// Per-instance log rate limiting. ROS's *_THROTTLE macros keep one state per call site, shared by
// every nodelet in a manager: one driver's repeated error would hide another's.
#ifndef ROMEO_CORE_COMMON_LOG_THROTTLE_H
#define ROMEO_CORE_COMMON_LOG_THROTTLE_H

namespace romeo
{

/// ready(now) is true at most once per period (s, any clock), and always the first time.
class LogThrottle
{
public:
  explicit LogThrottle(double period_s) : period_(period_s) {}

  bool ready(double now)
  {
    if (have_last_ && now - last_ < period_ && now >= last_)
      return false;
    have_last_ = true;
    last_ = now;
    return true;
  }

private:
  double period_;
  bool have_last_ = false;
  double last_ = 0.0;
};

}  // namespace romeo

#endif  // ROMEO_CORE_COMMON_LOG_THROTTLE_H
