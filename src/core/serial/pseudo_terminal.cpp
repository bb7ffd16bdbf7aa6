#include "romeo/core/serial/pseudo_terminal.h"

#include <fcntl.h>
#include <poll.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <vector>

#include "romeo/core/serial/serial_port.h"

namespace romeo
{
namespace
{
std::string errnoText()
{
  return std::strerror(errno);
}
}  // namespace

PseudoTerminal::PseudoTerminal(int baud)
{
  master_ = posix_openpt(O_RDWR | O_NOCTTY | O_NONBLOCK);
  if (master_ < 0)
    throw SerialError("cannot create a pseudo-terminal (" + errnoText() + ")");
  fcntl(master_, F_SETFD, FD_CLOEXEC);
  char name[128];
  if (grantpt(master_) != 0 || unlockpt(master_) != 0 || ptsname_r(master_, name, sizeof(name)) != 0)
  {
    const std::string why = errnoText();
    ::close(master_);
    throw SerialError("cannot unlock the pseudo-terminal (" + why + ")");
  }
  slave_path_ = name;
  // A fresh slave echoes and translates line ends until someone makes it raw: do it now, so bytes
  // written before the host opens it are neither echoed back to us nor altered. Opening and
  // closing it also puts the master in the hung-up state that listening() relies on.
  SerialPort slave;
  try
  {
    slave.open(slave_path_, baud);
  }
  catch (const SerialError&)
  {
    ::close(master_);
    throw;
  }
}

PseudoTerminal::~PseudoTerminal()
{
  if (master_ >= 0)
    ::close(master_);
}

bool PseudoTerminal::listening() const
{
  pollfd p{ master_, POLLOUT, 0 };
  return poll(&p, 1, 0) >= 0 && (p.revents & (POLLHUP | POLLERR | POLLNVAL)) == 0;
}

int PseudoTerminal::hostBaud() const
{
  return terminalBaud(master_);
}

void replaceSymlink(const std::string& link, const std::string& target)
{
  struct stat st{};
  if (lstat(link.c_str(), &st) == 0 && !S_ISLNK(st.st_mode))
    throw SerialError("'" + link + "' exists and is not a symlink: not replacing it");
  // symlink() to a temporary name, then rename() over the old link: a driver never sees no link.
  const std::string tmp = link + ".tmp" + std::to_string(getpid());
  unlink(tmp.c_str());
  if (symlink(target.c_str(), tmp.c_str()) != 0)
    throw SerialError("cannot create symlink '" + link + "' (" + errnoText() + ")");
  if (rename(tmp.c_str(), link.c_str()) != 0)
  {
    const std::string why = errnoText();
    unlink(tmp.c_str());
    throw SerialError("cannot create symlink '" + link + "' (" + why + ")");
  }
}

void removeSymlinkTo(const std::string& link, const std::string& target)
{
  std::vector<char> buf(target.size() + 2);
  const ssize_t n = readlink(link.c_str(), buf.data(), buf.size());
  if (n >= 0 && std::string(buf.data(), static_cast<std::size_t>(n)) == target)
    unlink(link.c_str());
}

}  // namespace romeo
