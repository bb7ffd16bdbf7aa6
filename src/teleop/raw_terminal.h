// The terminal in the mode a keyboard teleop needs: bytes as they are typed (no line buffering), no
// echo, and Ctrl+C / Ctrl+Z delivered as bytes rather than signals; restored on destruction.
#ifndef ROMEO_TELEOP_RAW_TERMINAL_H
#define ROMEO_TELEOP_RAW_TERMINAL_H

#include <termios.h>

#include <cstddef>

namespace romeo
{

/// RAII raw mode on a terminal file descriptor (not copyable).
class RawTerminal
{
public:
  /// Switches fd to raw input; throws std::runtime_error if fd is not a terminal.
  explicit RawTerminal(int fd);
  /// Restores the settings found at construction.
  ~RawTerminal();
  RawTerminal(const RawTerminal&) = delete;
  RawTerminal& operator=(const RawTerminal&) = delete;

  /// Waits up to timeout_ms for input and reads what is there into buf; returns the byte count
  /// (0 on timeout or on a signal), or -1 at end of input (the terminal went away).
  long readSome(char* buf, std::size_t size, int timeout_ms);

private:
  int fd_;
  termios saved_;
};

}  // namespace romeo

#endif  // ROMEO_TELEOP_RAW_TERMINAL_H
