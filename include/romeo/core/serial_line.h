// The host's end of a byte line as a driver sees it (STYLE.md 14): a live serial port or pseudo-terminal
// (SerialPort) and a recorded capture played back (ReplayLine) are the same to a driver. The base class
// counts the bytes each way and, given a CaptureWriter, records every opening, read, write, baud change,
// end of the start-up and closing with its time (docs/protocols.md, "Line captures"), so a live line can be
// replayed later through the same driver. POSIX, ROS-free.
#ifndef ROMEO_CORE_SERIAL_LINE_H
#define ROMEO_CORE_SERIAL_LINE_H

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>

namespace romeo
{

class CaptureWriter;

/// A line that cannot be opened, configured, read or written; what() says which line and why.
class SerialError : public std::runtime_error
{
public:
  explicit SerialError(const std::string& what) : std::runtime_error(what) {}
};

/// The input has ended for good (a replay played its last record): not a fault, nothing to retry.
class LineEnded : public SerialError
{
public:
  explicit LineEnded(const std::string& what) : SerialError(what) {}
};

/// RS-232 modem control lines as the port's driver reports them (TIOCMGET).
struct ModemLines
{
  bool dcd = false;  ///< data carrier detect (in)
  bool dsr = false;  ///< data set ready (in)
  bool cts = false;  ///< clear to send (in)
  bool ri = false;   ///< ring indicator (in)
  bool dtr = false;  ///< data terminal ready (out)
  bool rts = false;  ///< request to send (out)
};

/// "DCD on, DSR on, CTS off, RI off, DTR on, RTS on", or "n/a" when the line has none to report (a
/// pseudo-terminal, a replay, a closed port).
std::string describeModemLines(const std::optional<ModemLines>& lines);

/// One line, opened and closed by its user (a SerialSession). Not copyable. Every method throws
/// SerialError naming the line, except where said.
class SerialLine
{
public:
  SerialLine() = default;
  virtual ~SerialLine() = default;
  SerialLine(const SerialLine&) = delete;
  SerialLine& operator=(const SerialLine&) = delete;

  /// Opens path at baud bit/s (8N1). A replay ignores both: it opens the capture's next session.
  void open(const std::string& path, int baud);
  /// Closes (no-op when closed); reason is what the capture records ("hang-up", "stopped"). Never throws.
  void close(const std::string& reason = std::string());
  /// Changes the line speed (e.g. after telling the device to switch).
  void setBaud(int baud);
  /// Waits up to timeout_s for input and reads at most size bytes; 0 on timeout. Throws SerialError
  /// when the line is gone, LineEnded when a replay has nothing left.
  std::size_t read(char* buffer, std::size_t size, double timeout_s);
  /// Writes every byte within timeout_s, or throws.
  void write(const char* data, std::size_t size, double timeout_s);
  void write(const std::string& bytes, double timeout_s) { write(bytes.data(), bytes.size(), timeout_s); }
  /// Tells the line that its device is configured and streams from now on (recorded; a replay stops
  /// holding its records for the driver's start-up writes).
  void configured();
  /// Ends a read() waiting on another thread early (it returns 0); the session calls it to stop.
  virtual void interrupt() {}

  virtual bool isOpen() const = 0;
  /// The device path, or the capture file a replay reads.
  virtual const std::string& path() const = 0;
  virtual int baud() const = 0;
  /// Drops received bytes not read yet (stale input after a reconnect or a baud change).
  virtual void flushInput() = 0;
  /// The modem control lines; nullopt when the line has none (pseudo-terminal, replay) or is closed.
  virtual std::optional<ModemLines> modemLines() const { return std::nullopt; }
  /// How messages name the line: "port '/dev/ttyUSB0'", "replay '/data/gps.rlc'".
  virtual std::string describe() const = 0;

  /// Records from now on into capture (not owned; it must outlive its use); nullptr stops recording.
  void setCapture(CaptureWriter* capture) { capture_ = capture; }
  std::uint64_t bytesRead() const { return bytes_read_.load(); }
  std::uint64_t bytesWritten() const { return bytes_written_.load(); }

protected:
  virtual void doOpen(const std::string& path, int baud) = 0;
  virtual void doClose() = 0;
  virtual void doSetBaud(int baud) = 0;
  virtual std::size_t doRead(char* buffer, std::size_t size, double timeout_s) = 0;
  virtual void doWrite(const char* data, std::size_t size, double timeout_s) = 0;
  virtual void doConfigured() {}

private:
  CaptureWriter* capture_ = nullptr;
  std::atomic<std::uint64_t> bytes_read_{ 0 }, bytes_written_{ 0 };
  bool data_since_timeout_ = false;  ///< reader thread: the next timeout is recorded as an Idle
};

}  // namespace romeo

#endif  // ROMEO_CORE_SERIAL_LINE_H
