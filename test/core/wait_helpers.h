// Bounded waits for the threaded I/O tests: poll a condition until it holds or a deadline passes.
#ifndef ROMEO_TEST_CORE_WAIT_HELPERS_H
#define ROMEO_TEST_CORE_WAIT_HELPERS_H

#include <time.h>

#include <chrono>
#include <string>

namespace romeo_test
{

/// Seconds on the steady clock since an arbitrary origin.
inline double steadyNow()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/// Polls pred() every 2 ms until it holds or timeout_s pass; returns pred().
template <typename Pred>
bool waitUntil(Pred pred, double timeout_s)
{
  const double end = steadyNow() + timeout_s;
  while (!pred())
  {
    if (steadyNow() >= end)
      return pred();
    struct timespec ts = { 0, 2 * 1000 * 1000 };
    nanosleep(&ts, nullptr);
  }
  return true;
}

/// A path in /tmp unique to this process and name, for symlinks and ports.
inline std::string tmpPath(const std::string& name)
{
  return "/tmp/romeo_test_" + std::to_string(::getpid()) + "_" + name;
}

}  // namespace romeo_test

#endif  // ROMEO_TEST_CORE_WAIT_HELPERS_H
