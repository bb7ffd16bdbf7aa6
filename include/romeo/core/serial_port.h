// The host end of a live serial line (RS-232 port, USB adapter or the slave side of a pseudo-terminal):
// open with termios in raw 8N1 mode, read with a timeout, write with a timeout. POSIX, ROS-free.
#ifndef ROMEO_CORE_SERIAL_PORT_H
#define ROMEO_CORE_SERIAL_PORT_H

#include <cstddef>
#include <optional>
#include <string>

#include "romeo/core/serial_line.h"

namespace romeo
{

/// True for the line speeds (bit/s) termios offers here: 1200 ... 921600.
bool supportedBaud(int baud);
/// Throws ConfigError naming `param` unless supportedBaud(baud).
void requireBaud(const std::string& param, int baud);
/// Seconds `bytes` take on an 8N1 line (10 bits a byte) at baud bit/s.
inline double lineTime(std::size_t bytes, int baud) { return static_cast<double>(bytes) * 10.0 / baud; }
/// The line speed (bit/s) a terminal's termios is set to; 0 if unknown.
int terminalBaud(int fd);

/// One serial port. open() follows symlinks and sets raw 8N1 at the baud rate, without modem control
/// or flow control, for exclusive use, and discards whatever was waiting in the buffers. Every method
/// throws SerialError naming the port ("port '/dev/ttyUSB0': hang-up (device unplugged ...)").
class SerialPort : public SerialLine
{
public:
  SerialPort() = default;
  ~SerialPort() override;

  bool isOpen() const override { return fd_ >= 0; }
  const std::string& path() const override { return path_; }
  int baud() const override { return baud_; }
  void flushInput() override;
  /// TIOCMGET; nullopt where the device has no modem lines (a pseudo-terminal) or the port is closed.
  std::optional<ModemLines> modemLines() const override;
  std::string describe() const override { return "port '" + path_ + "'"; }

protected:
  void doOpen(const std::string& path, int baud) override;
  void doClose() override;
  void doSetBaud(int baud) override;
  std::size_t doRead(char* buffer, std::size_t size, double timeout_s) override;
  void doWrite(const char* data, std::size_t size, double timeout_s) override;

private:
  [[noreturn]] void fail(const std::string& what) const;

  int fd_ = -1;
  int baud_ = 0;
  std::string path_;
};

}  // namespace romeo

#endif  // ROMEO_CORE_SERIAL_PORT_H
