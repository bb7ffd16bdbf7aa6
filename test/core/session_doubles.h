// Test doubles for SerialSession tests without hardware (test_emulated_port, test_line_capture): a device
// that records what it receives and how often it was configured, and a log of the session's events.
#ifndef ROMEO_TEST_CORE_SESSION_DOUBLES_H
#define ROMEO_TEST_CORE_SESSION_DOUBLES_H

#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "romeo/core/serial/serial_session.h"

namespace romeo
{

/// Records bytes and configurations; its start-up writes "RRR" (or fails, with fail_configure).
struct FakeDevice : SerialDevice
{
  std::mutex mutex;
  std::string bytes;
  int configured = 0;
  bool fail_configure = false;
  void configure(SerialLine& port, const StopFlag&) override
  {
    std::lock_guard<std::mutex> lock(mutex);
    ++configured;
    if (fail_configure)
      throw SerialError("no answer to the mode command");
    port.write("RRR", 1.0);
  }
  void receive(const char* d, std::size_t n) override
  {
    std::lock_guard<std::mutex> lock(mutex);
    bytes.append(d, n);
  }
  std::string get()
  {
    std::lock_guard<std::mutex> lock(mutex);
    return bytes;
  }
};

/// The session's reports, in order.
struct Events
{
  std::mutex mutex;
  std::vector<std::pair<SessionEvent, std::string>> list;
  SerialSession::Reporter reporter()
  {
    return [this](SessionEvent e, const std::string& m, double) {
      std::lock_guard<std::mutex> lock(mutex);
      list.emplace_back(e, m);
    };
  }
  int count(SessionEvent e)
  {
    std::lock_guard<std::mutex> lock(mutex);
    int n = 0;
    for (const auto& p : list)
      n += p.first == e;
    return n;
  }
  /// The first message of kind e, or "".
  std::string first(SessionEvent e)
  {
    std::lock_guard<std::mutex> lock(mutex);
    for (const auto& p : list)
      if (p.first == e)
        return p.second;
    return "";
  }
  /// The last message, or "".
  std::string last()
  {
    std::lock_guard<std::mutex> lock(mutex);
    return list.empty() ? "" : list.back().second;
  }
};

}  // namespace romeo

#endif  // ROMEO_TEST_CORE_SESSION_DOUBLES_H
