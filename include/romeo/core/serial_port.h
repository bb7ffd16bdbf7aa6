// The host end of a serial line (RS-232 port, USB adapter or the slave side of a pseudo-terminal):
// open with termios in raw 8N1 mode, read with a timeout, write with a timeout. POSIX, ROS-free.
#ifndef ROMEO_CORE_SERIAL_PORT_H
#define ROMEO_CORE_SERIAL_PORT_H

#include <cstddef>
#include <stdexcept>
#include <string>

namespace romeo
{

/// A port that cannot be opened, configured, read or written; what() says which port and why.
class SerialError : public std::runtime_error
{
public:
  explicit SerialError(const std::string& what) : std::runtime_error(what) {}
};

/// True for the line speeds (bit/s) termios offers here: 1200 ... 921600.
bool supportedBaud(int baud);
/// Throws ConfigError naming `param` unless supportedBaud(baud).
void requireBaud(const std::string& param, int baud);
/// Seconds `bytes` take on an 8N1 line (10 bits a byte) at baud bit/s.
inline double lineTime(std::size_t bytes, int baud) { return static_cast<double>(bytes) * 10.0 / baud; }
/// The line speed (bit/s) a terminal's termios is set to; 0 if unknown.
int terminalBaud(int fd);

/// One open serial port. Not copyable; every method throws SerialError naming the port.
class SerialPort
{
public:
  SerialPort() = default;
  ~SerialPort();
  SerialPort(const SerialPort&) = delete;
  SerialPort& operator=(const SerialPort&) = delete;

  /// Opens path (following symlinks) in raw 8N1 mode at baud bit/s, without modem control or flow
  /// control, for exclusive use, and discards whatever was waiting in its buffers.
  void open(const std::string& path, int baud);
  void close();
  bool isOpen() const { return fd_ >= 0; }
  const std::string& path() const { return path_; }
  int baud() const { return baud_; }

  /// Changes the line speed (e.g. after telling the device to switch).
  void setBaud(int baud);
  /// Waits up to timeout_s for input and reads at most size bytes; 0 on timeout. Throws SerialError
  /// when the line is gone (hang-up, device unplugged, I/O error).
  std::size_t read(char* buffer, std::size_t size, double timeout_s);
  /// Writes every byte within timeout_s, or throws.
  void write(const char* data, std::size_t size, double timeout_s);
  void write(const std::string& bytes, double timeout_s) { write(bytes.data(), bytes.size(), timeout_s); }
  /// Drops received bytes not read yet (stale input after a reconnect).
  void flushInput();

private:
  [[noreturn]] void fail(const std::string& what) const;

  int fd_ = -1;
  int baud_ = 0;
  std::string path_;
};

}  // namespace romeo

#endif  // ROMEO_CORE_SERIAL_PORT_H
