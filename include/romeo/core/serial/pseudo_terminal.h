// The device end of an emulated serial line: a pseudo-terminal whose slave side a driver opens as if
// it were /dev/ttyUSB0, and a stable symlink to it. POSIX, ROS-free.
#ifndef ROMEO_CORE_SERIAL_PSEUDO_TERMINAL_H
#define ROMEO_CORE_SERIAL_PSEUDO_TERMINAL_H

#include <string>

namespace romeo
{

/// One pseudo-terminal pair (posix_openpt). The master stays here, non-blocking; the slave is put in
/// raw 8N1 mode once (no echo, no CR/LF translation) and left closed for the host to open.
class PseudoTerminal
{
public:
  /// baud: the slave's initial nominal speed. Throws SerialError.
  explicit PseudoTerminal(int baud);
  ~PseudoTerminal();
  PseudoTerminal(const PseudoTerminal&) = delete;
  PseudoTerminal& operator=(const PseudoTerminal&) = delete;

  int master() const { return master_; }
  /// e.g. /dev/pts/3
  const std::string& slavePath() const { return slave_path_; }
  /// True while a host has the slave open (the master sees no hang-up).
  bool listening() const;
  /// The speed the host set on the slave (bit/s; the pair shares one termios); 0 if unknown.
  int hostBaud() const;

private:
  int master_ = -1;
  std::string slave_path_;
};

/// Points `link` at `target`, replacing an older symlink atomically. Throws SerialError if `link`
/// exists and is not a symlink (a real device or file is never replaced) or cannot be created.
void replaceSymlink(const std::string& link, const std::string& target);
/// Removes `link` if it is a symlink to `target` (someone else's link is left alone).
void removeSymlinkTo(const std::string& link, const std::string& target);

}  // namespace romeo

#endif  // ROMEO_CORE_SERIAL_PSEUDO_TERMINAL_H
