// The host side of one device's serial line, as every driver uses it: a thread that opens the line,
// lets the device configure itself, hands every received byte to the device, and when the port is
// missing, unplugged or silent, closes it and tries again with back-off, until stopped. The line is a
// live port (SerialPort) or, with `replay`, a recorded capture (ReplayLine); with `capture`, everything
// read and written is recorded (line_capture.h). ROS-free: what happens is reported through a callback,
// which the ROS layer logs, and through status() for diagnostics.
#ifndef ROMEO_CORE_SERIAL_SERIAL_SESSION_H
#define ROMEO_CORE_SERIAL_SERIAL_SESSION_H

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

#include <memory>
#include <optional>

#include "romeo/core/serial/backoff.h"
#include "romeo/core/serial/line_capture.h"
#include "romeo/core/serial/replay_line.h"
#include "romeo/core/serial/serial_line.h"
#include "romeo/core/serial/serial_port.h"

namespace romeo
{

/// Port settings of a driver; field names are the ROS parameter names.
struct SerialSessionConfig
{
  std::string port;           ///< device path, e.g. /dev/ttyUSB0 or an emulator's /tmp/romeo1_gps
  int baud = 9600;            ///< bit/s, 8N1
  BackoffConfig backoff;      ///< `retry_initial`, `retry_max`, `retry_factor`
  double data_timeout = 2.0;  ///< s without a byte before the line counts as dead and is reopened; 0 = never
  double read_timeout = 0.05; ///< s per blocking read; the line is "idle" after this long without bytes
  /// s after start() during which, until the first connection, a port that cannot be opened is
  /// expected (an emulator still starting, in hil.launch): reported as Waiting rather than
  /// OpenFailed; 0 on the vehicle.
  double open_grace = 0.0;
  /// s between two log lines about the same failure repeating (the first is always logged); the
  /// session itself does not use it, its logger does.
  double error_repeat = 30.0;
  /// Records the line into this file (strftime conversions expanded at the start, e.g.
  /// /data/gps-%Y%m%d-%H%M%S.rlc; an existing file is never replaced); empty: no capture.
  std::string capture;
  /// Reads the line from this capture instead of `port`; empty: the live port.
  std::string replay;
  /// Replay pace: 1 the captured timing, 2 twice as fast, 0 as fast as the driver reads.
  double replay_rate = 1.0;
  /// A replay starts only once the gate given to start() opens (the ROS layer's: every topic of the
  /// driver has a subscriber, as rosbag play --wait-for-subscribers); replay only.
  bool wait_for_subscribers = false;

  /// Throws ConfigError naming the first offending parameter.
  void validate() const;
};

/// A stop request the device can check during a long configuration exchange.
using StopFlag = std::atomic<bool>;

/// What a driver plugs into a session. Every method runs on the session's thread.
class SerialDevice
{
public:
  virtual ~SerialDevice() = default;
  /// Brings the device into its streaming state on a freshly opened port (mode commands, start-up
  /// telegrams). Throws (SerialError, std::runtime_error) to close the port and retry later.
  virtual void configure(SerialLine& line, const StopFlag& stop) = 0;
  /// Bytes received, any chunking.
  virtual void receive(const char* data, std::size_t size) = 0;
  /// No byte for read_timeout: a frame in progress will not complete (SICK's idle()).
  virtual void idle() {}
  /// The port was closed: forget partial input.
  virtual void reset() {}
};

/// What the session reports.
enum class SessionEvent
{
  Waiting,          ///< the port cannot be opened yet, within open_grace of the start: retrying
  OpenFailed,       ///< the port cannot be opened (missing, busy, not a tty): retrying
  ConfigureFailed,  ///< opened, but the device did not come up: retrying
  Connected,        ///< configured; data flows
  Lost,             ///< hang-up or I/O error on an open port: retrying
  Silent,           ///< no byte for data_timeout: reopening
  Finished,         ///< a replay played its last record: the session ends (no retry)
};

/// What a session is doing now.
enum class LineState
{
  Starting,     ///< no attempt yet
  Waiting,      ///< the port cannot be opened yet, within open_grace
  Configuring,  ///< open; the device's start-up runs
  Connected,    ///< configured; data flows
  Retrying,     ///< the last attempt failed (last_failure says how): waiting to retry
  Finished,     ///< a replay played its last record
};

/// A snapshot of a session, for diagnostics.
struct SessionStatus
{
  LineState state = LineState::Starting;
  SessionEvent last_failure = SessionEvent::OpenFailed;  ///< meaningful in Retrying
  std::string message;           ///< the last report, naming the line
  int baud = 0;                  ///< the line speed now (0 while closed)
  std::uint64_t connections = 0; ///< successful connections
  std::uint64_t losses = 0;      ///< connected lines lost (hang-up, I/O error) or fallen silent
  int failures = 0;              ///< failed attempts since the last connection
  double retry_in = 0.0;         ///< s, back-off after the last failure
  std::uint64_t bytes_read = 0, bytes_written = 0;
  double since_data = -1.0;      ///< s since the last byte arrived while connected; -1: none yet
};

/// A capture being recorded.
struct CaptureStatus
{
  std::string path;        ///< the file (strftime expanded)
  std::uint64_t records = 0, bytes = 0;
  std::string error;       ///< empty while recording works
};

/// Runs one line on its own thread.
class SerialSession
{
public:
  /// message: complete, names the port, e.g. "port '/dev/ttyUSB0': cannot open (No such file or
  /// directory); retrying in 0.5 s". retry_in: the back-off delay (s), 0 for Connected.
  using Reporter = std::function<void(SessionEvent event, const std::string& message, double retry_in)>;

  /// config must have passed validate(); device and reporter must outlive the session. Opens the replay
  /// (checking the whole file) or creates the capture now: throws CaptureError naming the file.
  SerialSession(const SerialSessionConfig& config, SerialDevice& device, Reporter reporter);
  /// Stops and joins the thread (within about one read timeout).
  ~SerialSession();
  SerialSession(const SerialSession&) = delete;
  SerialSession& operator=(const SerialSession&) = delete;

  /// Starts the thread. With wait_for_subscribers, the first attempt waits until ready() returns true
  /// (polled every 20 ms, in state Starting; stop() ends the wait).
  void start(std::function<bool()> ready = {});
  void stop();
  /// Writes to the device from any thread; false (nothing written) while not connected or on error.
  bool write(const std::string& bytes);
  bool connected() const { return connected_.load(); }
  /// Successful connections so far.
  std::uint64_t connections() const { return connections_.load(); }
  /// Thread-safe snapshot.
  SessionStatus status() const;
  /// The port's modem lines; nullopt while closed or where there are none (pseudo-terminal, replay).
  std::optional<ModemLines> modemLines();
  /// How the line is named in messages: "port '/dev/ttyUSB0'" or "replay '/data/gps.rlc'".
  std::string describe() const { return describe_; }
  /// The port, or the capture file replayed: the hardware id in diagnostics.
  const std::string& linePath() const { return line_path_; }
  /// The capture being recorded, if any.
  std::optional<CaptureStatus> capture() const;
  /// The replay's progress, if replaying.
  std::optional<ReplayStats> replay() const;

private:
  void run();
  double session(Backoff& backoff);
  /// Waits s seconds unless stopped; false if stopped.
  bool pause(double s);
  void report(SessionEvent event, const std::string& message, double retry_in);
  void setState(LineState state);

  SerialSessionConfig config_;
  SerialDevice& device_;
  Reporter reporter_;
  std::function<bool()> ready_;
  std::unique_ptr<CaptureWriter> capture_;  ///< before line_: outlives it
  ReplayLine* replay_ = nullptr;            ///< line_ when replaying
  std::unique_ptr<SerialLine> line_;
  std::string describe_, line_path_;
  std::mutex port_mutex_;  ///< held to write, and to open/close (the reader thread alone reads)
  mutable std::mutex status_mutex_;
  SessionStatus status_;
  std::atomic<std::int64_t> last_data_ns_{ -1 };  ///< steady clock, while connected
  std::mutex wait_mutex_;
  std::condition_variable wake_;
  StopFlag stop_{ false };
  std::atomic<bool> connected_{ false };
  bool finished_ = false;  ///< reader thread: a replay ended
  std::atomic<std::uint64_t> connections_{ 0 };
  std::chrono::steady_clock::time_point started_;
  std::thread thread_;
};

}  // namespace romeo

#endif  // ROMEO_CORE_SERIAL_SERIAL_SESSION_H
