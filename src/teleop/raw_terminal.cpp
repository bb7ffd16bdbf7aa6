#include "raw_terminal.h"

#include <poll.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

namespace romeo
{

RawTerminal::RawTerminal(int fd) : fd_(fd)
{
  if (!isatty(fd) || tcgetattr(fd, &saved_) != 0)
    throw std::runtime_error("standard input is not a terminal (run the teleop in a terminal)");
  termios raw = saved_;
  // Output processing (OPOST) stays on, so "\n" still returns the carriage.
  raw.c_lflag &= ~static_cast<tcflag_t>(ICANON | ECHO | ISIG | IEXTEN);
  raw.c_iflag &= ~static_cast<tcflag_t>(IXON | ICRNL);
  raw.c_cc[VMIN] = 1;
  raw.c_cc[VTIME] = 0;
  if (tcsetattr(fd, TCSANOW, &raw) != 0)
    throw std::runtime_error(std::string("cannot set the terminal to raw mode: ") + std::strerror(errno));
}

RawTerminal::~RawTerminal()
{
  tcsetattr(fd_, TCSANOW, &saved_);
}

long RawTerminal::readSome(char* buf, std::size_t size, int timeout_ms)
{
  pollfd p{ fd_, POLLIN, 0 };
  const int ready = poll(&p, 1, timeout_ms);
  if (ready <= 0)
    return 0;  // timeout, or EINTR from a signal: the caller checks its stop flag
  if (p.revents & (POLLHUP | POLLERR | POLLNVAL) && !(p.revents & POLLIN))
    return -1;
  const ssize_t n = read(fd_, buf, size);
  if (n < 0)
    return errno == EINTR || errno == EAGAIN ? 0 : -1;
  return n == 0 ? -1 : static_cast<long>(n);
}

}  // namespace romeo
