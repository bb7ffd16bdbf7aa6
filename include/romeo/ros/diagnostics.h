// A component's health on /diagnostics (diagnostic_msgs/DiagnosticArray) through diagnostic_updater:
// statuses named "<nodelet>: <task>" (e.g. "romeo1/gps_driver: connection") with the device's port, or
// the simulated sensor's frame, as hardware_id. Names, fields and levels: docs/diagnostics.md.
// Cost and determinism: every diagnostic_period (1 s of steady wall time) one thread per process
// (DiagnosticsClock) asks once whether /diagnostics has a subscriber and, only then, hands each
// component's update to the component's own callback queue (until the first subscriber, not even the
// updaters exist); a message costs one FrequencyStatus::tick() (a mutex and a counter). Not a roscpp timer per
// component: roscpp re-sorts its timer list, comparing by linear look-ups, at every event, which for a
// fleet's hundreds of components costs more than the vehicles. Nothing here reads or writes what the
// simulation computes, so the topics are the same bytes with or without it. diagnostic_period 0 turns
// it all off.
#ifndef ROMEO_ROS_DIAGNOSTICS_H
#define ROMEO_ROS_DIAGNOSTICS_H

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <condition_variable>
#include <map>
#include <mutex>
#include <thread>
#include <string>
#include <utility>
#include <vector>

#include <diagnostic_updater/DiagnosticStatusWrapper.h>
#include <diagnostic_updater/diagnostic_updater.h>
#include <diagnostic_updater/update_functions.h>
#include <ros/ros.h>

#include "romeo/core/serial_session.h"

namespace romeo
{

using DiagnosticStatus = diagnostic_updater::DiagnosticStatusWrapper;

/// `diagnostic_period` (s, default 1; 0: no diagnostics), searched from the private namespace upwards
/// (~diagnostic_period, then <ns>/diagnostic_period, then /diagnostic_period), so one parameter can set a
/// vehicle or a whole fleet. Throws ConfigError unless 0 or within [0.1, 60].
double readDiagnosticPeriod(const ros::NodeHandle& private_nh);

/// A publishing rate against the expected one: diagnostic_updater's FrequencyStatus over the last five
/// periods, ±10 %. tick() once per message, from any thread. A default-constructed Rate (diagnostics off)
/// does nothing.
class Rate
{
public:
  Rate() = default;
  void tick()
  {
    if (task_)
      task_->status.tick();
  }
  /// Changes the expected rate (Hz), e.g. once a device's start-up has set it.
  void setExpected(double hz);

private:
  friend class Diagnostics;
  struct Task
  {
    Task(double hz, const std::string& name);
    std::mutex mutex;  ///< expected vs. run()
    double expected;
    diagnostic_updater::FrequencyStatus status;
  };
  std::shared_ptr<Task> task_;
};

/// Calls registered functions every period on their components' callback queues, from one thread per
/// process, while /diagnostics has a subscriber; entries of the same period fire together, on a grid of
/// the period.
class DiagnosticsClock
{
public:
  static DiagnosticsClock& instance();
  ~DiagnosticsClock();
  /// fn runs on queue (under owner, for removeByID) every period s. Returns the entry's id.
  int add(double period, ros::CallbackQueueInterface* queue, std::uint64_t owner, std::function<void()> fn);
  /// After this returns nothing more is queued for id (what is queued already: removeByID(owner)).
  void remove(int id);

private:
  using Clock = std::chrono::steady_clock;
  struct Entry
  {
    double period;
    Clock::time_point next;
    ros::CallbackQueueInterface* queue;
    std::uint64_t owner;
    std::function<void()> fn;
  };
  DiagnosticsClock() = default;
  void run();

  std::mutex mutex_;
  std::condition_variable wake_;
  std::map<int, Entry> entries_;
  int next_id_ = 0;
  bool stop_ = false;
  /// Advertised at the first add(), before any updater: the process's first advertisement sets the
  /// shared publication's outgoing queue, which must hold every component's report of one instant.
  std::unique_ptr<ros::Publisher> probe_;
  std::thread thread_;
};

/// One component's statuses.
class Diagnostics
{
public:
  using Fill = std::function<void(DiagnosticStatus&)>;
  /// Why a rate is not expected now (e.g. "no subscriber: not cast"); empty when it is.
  using Idle = std::function<std::string()>;

  /// nh: the component's node handle (its callback queue runs the timer); name: the nodelet's name
  /// (getName(), "/romeo1/gps_driver"); hardware_id: the port, or the simulated sensor's frame.
  /// period from readDiagnosticPeriod(); 0 makes every method a no-op.
  Diagnostics(ros::NodeHandle nh, const std::string& name, const std::string& hardware_id, double period);
  ~Diagnostics();
  Diagnostics(const Diagnostics&) = delete;
  Diagnostics& operator=(const Diagnostics&) = delete;
  bool enabled() const { return period_ > 0.0; }

  /// A status named "<name>: <task>", filled each period by fill (on the component's queue).
  void add(const std::string& task, Fill fill);
  /// A rate status "<name>: <task>" expecting hz; idle, if given, turns "no events" into OK with its reason.
  Rate addRate(const std::string& task, double hz, Idle idle = nullptr);

private:
  void update();

  ros::NodeHandle nh_;
  std::string name_, hardware_id_;
  double period_;
  std::vector<std::pair<std::string, Fill>> tasks_;
  std::unique_ptr<diagnostic_updater::Updater> updater_;
  int clock_id_ = -1;
};

/// Level and summary by a session's state: OK connected (or a replay finished), WARN starting, waiting
/// (open_grace) or configuring the device, ERROR cannot open, lost, silent or the device did not come up.
void fillConnectionStatus(DiagnosticStatus& status, SerialSession& session, const SerialSessionConfig& config);

/// Decoding counters of a driver's parser, cumulative.
struct DecodeCounts
{
  std::uint64_t decoded = 0;        ///< messages decoded
  std::uint64_t checksum = 0;       ///< rejected for a bad checksum or CRC
  std::uint64_t malformed = 0;      ///< rejected for anything else (syntax, length, fields, truncated)
  std::uint64_t garbage_bytes = 0;  ///< bytes outside any message (line noise, joining mid-message)
  std::vector<std::pair<std::string, std::uint64_t>> extra;  ///< device-specific counters
};

/// Adds "<name>: data": the counters; WARN while checksum or malformed counts grew since the last period.
/// counts() is called on the component's queue and must be thread-safe.
void addDecodeStatus(Diagnostics& diagnostics, std::function<DecodeCounts()> counts);

/// Adds "<name>: connection" for a driver's session.
void addConnectionStatus(Diagnostics& diagnostics, SerialSession& session, const SerialSessionConfig& config);

/// What a serial driver's diagnostics are configured with.
struct DriverDiagnosticsConfig
{
  double period = 1.0;         ///< `diagnostic_period` (readDiagnosticPeriod)
  double expected_rate = 0.0;  ///< Hz of the driver's main topic: `expected_rate`, or the device's configured rate
};

/// Reads diagnostic_period and expected_rate (default: default_rate); throws ConfigError naming them.
DriverDiagnosticsConfig readDriverDiagnosticsConfig(const ros::NodeHandle& private_nh, double default_rate);

/// The three statuses of a serial driver: "connection" (the session), "<topic> rate" and "data" (its
/// parser's counters). tick() and update() are called from the reader thread. Also logs a capture or a
/// replay, and sets ~capture_file to the file being recorded.
class DriverDiagnostics
{
public:
  /// session and config must outlive this; the session must be stopped before this goes.
  DriverDiagnostics(ros::NodeHandle nh, const std::string& name, SerialSession& session,
                    const SerialSessionConfig& config, const DriverDiagnosticsConfig& diagnostics,
                    const std::string& topic);
  /// One message published on the topic.
  void tick() { rate_.tick(); }
  void setExpectedRate(double hz) { rate_.setExpected(hz); }
  /// Updates the counters in place (no allocation once `extra` has its entries).
  template <typename F>
  void update(F f)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    f(counts_);
  }
  Diagnostics& diagnostics() { return diagnostics_; }

private:
  Diagnostics diagnostics_;
  Rate rate_;
  std::mutex mutex_;
  DecodeCounts counts_;
};

}  // namespace romeo

#endif  // ROMEO_ROS_DIAGNOSTICS_H
