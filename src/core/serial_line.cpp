#include "romeo/core/serial_line.h"

#include "romeo/core/line_capture.h"

namespace romeo
{

std::string describeModemLines(const std::optional<ModemLines>& m)
{
  if (!m)
    return "n/a";
  auto on = [](bool b) { return b ? " on" : " off"; };
  return std::string("DCD") + on(m->dcd) + ", DSR" + on(m->dsr) + ", CTS" + on(m->cts) + ", RI" + on(m->ri) +
         ", DTR" + on(m->dtr) + ", RTS" + on(m->rts);
}

void SerialLine::open(const std::string& path, int baud)
{
  if (isOpen())
    close("reopened");
  doOpen(path, baud);
  data_since_timeout_ = false;
  if (capture_)
    capture_->record(CaptureKind::Opened, captureBaudPayload(this->baud()) + this->path());
}

void SerialLine::close(const std::string& reason)
{
  if (!isOpen())
    return;
  doClose();
  if (capture_)
    capture_->record(CaptureKind::Closed, reason);
}

void SerialLine::setBaud(int baud)
{
  doSetBaud(baud);
  if (capture_)
    capture_->record(CaptureKind::Baud, captureBaudPayload(baud));
}

std::size_t SerialLine::read(char* buffer, std::size_t size, double timeout_s)
{
  const std::size_t n = doRead(buffer, size, timeout_s);
  if (n > 0)
  {
    bytes_read_ += n;
    data_since_timeout_ = true;
    if (capture_)
      capture_->record(CaptureKind::Read, buffer, n);
  }
  else if (data_since_timeout_)
  {
    // Only the first timeout of a silence: it is where a parser abandons a message in progress.
    data_since_timeout_ = false;
    if (capture_)
      capture_->record(CaptureKind::Idle, nullptr, 0);
  }
  return n;
}

void SerialLine::write(const char* data, std::size_t size, double timeout_s)
{
  doWrite(data, size, timeout_s);
  bytes_written_ += size;
  if (capture_)
    capture_->record(CaptureKind::Written, data, size);
}

void SerialLine::configured()
{
  doConfigured();
  if (capture_)
    capture_->record(CaptureKind::Configured, nullptr, 0);
}

}  // namespace romeo
