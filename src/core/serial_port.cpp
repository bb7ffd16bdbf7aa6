#include "romeo/core/serial_port.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>

#include "romeo/core/config_check.h"

namespace romeo
{
namespace
{

struct Speed
{
  int baud;
  speed_t code;
};
const Speed kSpeeds[] = { { 1200, B1200 },     { 2400, B2400 },     { 4800, B4800 },     { 9600, B9600 },
                          { 19200, B19200 },   { 38400, B38400 },   { 57600, B57600 },   { 115200, B115200 },
                          { 230400, B230400 }, { 460800, B460800 }, { 500000, B500000 }, { 921600, B921600 } };

speed_t speedCode(int baud)
{
  for (const Speed& s : kSpeeds)
    if (s.baud == baud)
      return s.code;
  return B0;
}

std::string errnoText(int e)
{
  return std::strerror(e);
}

int timeoutMs(double timeout_s)
{
  return timeout_s <= 0.0 ? 0 : static_cast<int>(std::ceil(timeout_s * 1000.0));
}

}  // namespace

bool supportedBaud(int baud)
{
  return speedCode(baud) != B0;
}

void requireBaud(const std::string& param, int baud)
{
  if (!supportedBaud(baud))
    throw ConfigError(param, "must be one of 1200, 2400, 4800, 9600, 19200, 38400, 57600, 115200, 230400, "
                             "460800, 500000, 921600 (got " + std::to_string(baud) + ")");
}

int terminalBaud(int fd)
{
  termios t{};
  if (tcgetattr(fd, &t) != 0)
    return 0;
  const speed_t code = cfgetospeed(&t);
  for (const Speed& s : kSpeeds)
    if (s.code == code)
      return s.baud;
  return 0;
}

SerialPort::~SerialPort()
{
  close("closed");
}

void SerialPort::fail(const std::string& what) const
{
  throw SerialError("port '" + path_ + "': " + what);
}

void SerialPort::doOpen(const std::string& path, int baud)
{
  doClose();
  path_ = path;
  if (!supportedBaud(baud))
    fail("unsupported baud rate " + std::to_string(baud));
  // Non-blocking, so that neither open (waiting for carrier) nor a write can hang the reader thread.
  const int fd = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0)
    fail("cannot open (" + errnoText(errno) + ")");
  if (!isatty(fd))
  {
    ::close(fd);
    fail("not a serial port (not a terminal device)");
  }
  // Exclusive: a second driver opening the same device would steal half of every telegram.
  if (ioctl(fd, TIOCEXCL) != 0)
  {
    const int e = errno;
    ::close(fd);
    fail("cannot get exclusive access (" + errnoText(e) + ")");
  }
  fd_ = fd;
  termios t{};
  if (tcgetattr(fd_, &t) != 0)
  {
    const int e = errno;
    doClose();
    fail("cannot read the terminal settings (" + errnoText(e) + ")");
  }
  cfmakeraw(&t);
  t.c_cflag |= CLOCAL | CREAD;  // no modem control: a missing DCD must not block or hang up
  t.c_cflag &= ~(CSTOPB | PARENB | CRTSCTS);
  t.c_iflag &= ~(IXON | IXOFF | IXANY);
  t.c_cc[VMIN] = 0;
  t.c_cc[VTIME] = 0;
  cfsetispeed(&t, speedCode(baud));
  cfsetospeed(&t, speedCode(baud));
  if (tcsetattr(fd_, TCSANOW, &t) != 0)
  {
    const int e = errno;
    doClose();
    fail("cannot configure " + std::to_string(baud) + " baud 8N1 (" + errnoText(e) + ")");
  }
  baud_ = baud;
  flushInput();
}

void SerialPort::doClose()
{
  if (fd_ >= 0)
  {
    ioctl(fd_, TIOCNXCL);  // the exclusive flag may outlive the descriptor (a pty's slave does)
    ::close(fd_);
  }
  fd_ = -1;
}

void SerialPort::doSetBaud(int baud)
{
  if (fd_ < 0)
    fail("not open");
  if (!supportedBaud(baud))
    fail("unsupported baud rate " + std::to_string(baud));
  termios t{};
  if (tcgetattr(fd_, &t) != 0)
    fail("cannot read the terminal settings (" + errnoText(errno) + ")");
  cfsetispeed(&t, speedCode(baud));
  cfsetospeed(&t, speedCode(baud));
  // TCSADRAIN: what is already queued still goes out at the old rate.
  if (tcsetattr(fd_, TCSADRAIN, &t) != 0)
    fail("cannot switch to " + std::to_string(baud) + " baud (" + errnoText(errno) + ")");
  baud_ = baud;
}

std::size_t SerialPort::doRead(char* buffer, std::size_t size, double timeout_s)
{
  if (fd_ < 0)
    fail("not open");
  pollfd p{ fd_, POLLIN, 0 };
  const int r = poll(&p, 1, timeoutMs(timeout_s));
  if (r < 0)
  {
    if (errno == EINTR)
      return 0;
    fail("poll failed (" + errnoText(errno) + ")");
  }
  if (r == 0)
    return 0;
  if ((p.revents & POLLIN) == 0)
    fail((p.revents & POLLHUP) ? "hang-up (device unplugged or line closed)" : "line error");
  const ssize_t n = ::read(fd_, buffer, size);
  if (n > 0)
    return static_cast<std::size_t>(n);
  if (n < 0 && (errno == EAGAIN || errno == EINTR))
    return 0;
  // Readable but nothing to read is end of file, and EIO is how a tty reports a hang-up.
  if (n == 0 || errno == EIO)
    fail("hang-up (device unplugged or line closed)");
  fail("read failed (" + errnoText(errno) + ")");
}

void SerialPort::doWrite(const char* data, std::size_t size, double timeout_s)
{
  if (fd_ < 0)
    fail("not open");
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  std::size_t done = 0;
  while (done < size)
  {
    const ssize_t n = ::write(fd_, data + done, size - done);
    if (n > 0)
    {
      done += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno != EAGAIN && errno != EINTR)
      fail("write failed (" + errnoText(errno) + ")");
    const double left = std::chrono::duration<double>(end - std::chrono::steady_clock::now()).count();
    if (left <= 0.0)
      fail("write timed out (output buffer full)");
    pollfd p{ fd_, POLLOUT, 0 };
    if (poll(&p, 1, timeoutMs(left)) > 0 && (p.revents & (POLLHUP | POLLERR | POLLNVAL)))
      fail("hang-up while writing");
  }
}

void SerialPort::flushInput()
{
  if (fd_ >= 0)
    tcflush(fd_, TCIFLUSH);
}

std::optional<ModemLines> SerialPort::modemLines() const
{
  int bits = 0;
  // A pseudo-terminal has no modem lines: the ioctl fails (EINVAL, ENOTTY) and there is nothing to say.
  if (fd_ < 0 || ioctl(fd_, TIOCMGET, &bits) != 0)
    return std::nullopt;
  ModemLines m;
  m.dcd = bits & TIOCM_CAR;
  m.dsr = bits & TIOCM_DSR;
  m.cts = bits & TIOCM_CTS;
  m.ri = bits & TIOCM_RNG;
  m.dtr = bits & TIOCM_DTR;
  m.rts = bits & TIOCM_RTS;
  return m;
}

}  // namespace romeo
