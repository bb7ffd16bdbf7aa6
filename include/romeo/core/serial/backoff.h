// Retry delays for reconnecting to a device: start short, double after every failure, cap. ROS-free.
#ifndef ROMEO_CORE_SERIAL_BACKOFF_H
#define ROMEO_CORE_SERIAL_BACKOFF_H

namespace romeo
{

/// Back-off figures; field names are the ROS parameter names.
struct BackoffConfig
{
  double retry_initial = 0.5;  ///< s, delay before the first retry
  double retry_max = 5.0;      ///< s, longest delay between retries
  double retry_factor = 2.0;   ///< growth of the delay after each failed attempt (>= 1)

  /// Throws ConfigError naming the first offending parameter.
  void validate() const;
};

/// Exponential back-off: next() = initial, initial·factor, ... capped at retry_max; reset() after
/// a success starts again from initial.
class Backoff
{
public:
  /// config must have passed validate().
  explicit Backoff(const BackoffConfig& config = BackoffConfig());

  /// The delay to wait before the next attempt (s); grows the one after.
  double next();
  /// The delay next() would return, without growing it (s).
  double peek() const { return delay_; }
  /// Back to the initial delay (after a success).
  void reset();
  /// next() calls since the last reset(): the failed attempts in a row.
  int failures() const { return failures_; }

private:
  BackoffConfig config_;
  double delay_;
  int failures_ = 0;
};

}  // namespace romeo

#endif  // ROMEO_CORE_SERIAL_BACKOFF_H
