#include "romeo/core/line_capture.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/uio.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <vector>

namespace romeo
{
namespace
{

void putU16(std::string& s, std::uint16_t v)
{
  s.push_back(static_cast<char>(v & 0xFF));
  s.push_back(static_cast<char>(v >> 8));
}

void putU32(std::string& s, std::uint32_t v)
{
  for (int i = 0; i < 4; ++i)
    s.push_back(static_cast<char>((v >> (8 * i)) & 0xFF));
}

void putI64(std::string& s, std::int64_t v)
{
  const auto u = static_cast<std::uint64_t>(v);
  for (int i = 0; i < 8; ++i)
    s.push_back(static_cast<char>((u >> (8 * i)) & 0xFF));
}

std::uint64_t getLE(const char* p, int bytes)
{
  std::uint64_t v = 0;
  for (int i = bytes - 1; i >= 0; --i)
    v = (v << 8) | static_cast<std::uint8_t>(p[i]);
  return v;
}

std::string quoted(const std::string& path)
{
  return "capture '" + path + "'";
}

std::string hex(std::uint8_t b)
{
  char buf[8];
  std::snprintf(buf, sizeof(buf), "0x%02X", b);
  return buf;
}

std::int64_t nowNs()
{
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

}  // namespace

bool knownCaptureKind(std::uint8_t kind)
{
  switch (static_cast<CaptureKind>(kind))
  {
    case CaptureKind::Opened:
    case CaptureKind::Read:
    case CaptureKind::Idle:
    case CaptureKind::Written:
    case CaptureKind::Baud:
    case CaptureKind::Configured:
    case CaptureKind::Closed:
      return true;
  }
  return false;
}

std::string captureBaudPayload(int baud)
{
  std::string s;
  putU32(s, static_cast<std::uint32_t>(baud));
  return s;
}

int captureBaudOf(const CaptureRecord& r)
{
  return r.data.size() >= 4 ? static_cast<int>(getLE(r.data.data(), 4)) : 0;
}

// --- writer ---

CaptureWriter::CaptureWriter(const std::string& path, const std::string& source) : path_(path)
{
  // O_EXCL: a capture is evidence; an earlier one is never overwritten.
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd_ < 0)
  {
    const int e = errno;
    throw CaptureError(quoted(path) + ": cannot create (" + std::strerror(e) + ")" +
                       (e == EEXIST ? "; an existing capture is never replaced: remove it, or use %Y%m%d-%H%M%S "
                                      "in the name" :
                                      ""));
  }
  std::string h(kCaptureMagic, sizeof(kCaptureMagic));
  putU16(h, kCaptureVersion);
  const std::string src = source.substr(0, 0xFFFF);
  putU16(h, static_cast<std::uint16_t>(src.size()));
  h += src;
  if (::write(fd_, h.data(), h.size()) != static_cast<ssize_t>(h.size()))
  {
    const int e = errno;
    ::close(fd_);
    fd_ = -1;
    throw CaptureError(quoted(path) + ": cannot write the header (" + std::strerror(e) + ")");
  }
  bytes_ = h.size();
}

CaptureWriter::~CaptureWriter()
{
  if (fd_ >= 0)
    ::close(fd_);
}

void CaptureWriter::record(CaptureKind kind, const char* data, std::size_t size)
{
  record(nowNs(), kind, data, size);
}

void CaptureWriter::record(std::int64_t time_ns, CaptureKind kind, const char* data, std::size_t size)
{
  std::lock_guard<std::mutex> lock(mutex_);
  if (fd_ < 0 || !error_.empty())
    return;
  if (size > kCaptureMaxPayload)
    size = kCaptureMaxPayload;  // a read is never that long; cut rather than write an unreadable file
  std::string head;
  putI64(head, time_ns);
  head.push_back(static_cast<char>(kind));
  putU32(head, static_cast<std::uint32_t>(size));
  iovec v[2] = { { const_cast<char*>(head.data()), head.size() }, { const_cast<char*>(data), size } };
  const ssize_t want = static_cast<ssize_t>(head.size() + size);
  ssize_t n;
  do
    n = ::writev(fd_, v, size > 0 ? 2 : 1);
  while (n < 0 && errno == EINTR);
  if (n != want)
  {
    error_ = quoted(path_) + ": write failed (" + (n < 0 ? std::strerror(errno) : "short write") +
             "); recording stopped after " + std::to_string(records_) + " records";
    return;
  }
  ++records_;
  bytes_ += static_cast<std::uint64_t>(n);
}

std::uint64_t CaptureWriter::records() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return records_;
}

std::uint64_t CaptureWriter::bytes() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return bytes_;
}

std::string CaptureWriter::error() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return error_;
}

// --- reader ---

CaptureReader::CaptureReader(const std::string& path, std::uint64_t limit) : path_(path)
{
  file_ = std::fopen(path.c_str(), "rb");
  if (!file_)
    throw CaptureError(quoted(path) + ": cannot open (" + std::strerror(errno) + ")");
  struct stat st{};
  if (fstat(fileno(file_), &st) != 0 || !S_ISREG(st.st_mode))
  {
    std::fclose(file_);
    file_ = nullptr;
    throw CaptureError(quoted(path) + ": not a regular file");
  }
  size_ = std::min<std::uint64_t>(static_cast<std::uint64_t>(st.st_size), limit);
  char fixed[kCaptureHeaderFixed];
  const std::size_t got = readSome(fixed, sizeof(fixed));
  if (got == 0)
    fail(0, "not a romeo line capture (empty file)");
  if (got < sizeof(kCaptureMagic) || std::memcmp(fixed, kCaptureMagic, sizeof(kCaptureMagic)) != 0)
    fail(0, "not a romeo line capture (no \\x89RLC\\r\\n\\x1a\\n magic)");
  if (got < kCaptureHeaderFixed)
    fail(got, "truncated in the header (it needs 12 bytes, the file has " + std::to_string(got) + ")");
  header_.version = static_cast<std::uint16_t>(getLE(fixed + 8, 2));
  if (header_.version != kCaptureVersion)
    fail(8, "version " + std::to_string(header_.version) + " is not supported (this build reads version " +
                std::to_string(kCaptureVersion) + ")");
  const std::size_t n = static_cast<std::size_t>(getLE(fixed + 10, 2));
  header_.source.resize(n);
  if (readSome(&header_.source[0], n) < n)
    fail(kCaptureHeaderFixed, "truncated in the header's source text (" + std::to_string(n) + " bytes announced, " +
                                  std::to_string(size_ - kCaptureHeaderFixed) + " left)");
  header_.size = kCaptureHeaderFixed + n;
}

CaptureReader::~CaptureReader()
{
  if (file_)
    std::fclose(file_);
}

void CaptureReader::fail(std::uint64_t offset, const std::string& what) const
{
  throw CaptureError(quoted(path_) + " at offset " + std::to_string(offset) + ": " + what);
}

std::size_t CaptureReader::readSome(char* buffer, std::size_t n)
{
  const std::uint64_t left = size_ - offset_;
  const std::size_t want = static_cast<std::size_t>(std::min<std::uint64_t>(n, left));
  const std::size_t got = want > 0 ? std::fread(buffer, 1, want, file_) : 0;
  offset_ += got;
  return got;
}

std::optional<CaptureRecord> CaptureReader::next()
{
  if (offset_ >= size_)
    return std::nullopt;
  const std::uint64_t start = offset_;
  // Messages are built only on failure: next() runs once per record of a replay.
  auto index = [&] { return "record " + std::to_string(records_ + 1); };
  auto keep = [&] {
    return " (the " + std::to_string(records_) + " records before it are complete; `truncate -s " +
           std::to_string(start) + " '" + path_ + "'` keeps them)";
  };
  char head[kCaptureRecordHeader];
  const std::size_t got = readSome(head, sizeof(head));
  if (got < sizeof(head))
    fail(start, "truncated: " + index() + " needs " + std::to_string(kCaptureRecordHeader) + " header bytes, " +
                    std::to_string(got) + " are left" + keep());
  CaptureRecord r;
  r.offset = start;
  r.time_ns = static_cast<std::int64_t>(getLE(head, 8));
  const auto kind = static_cast<std::uint8_t>(head[8]);
  if (!knownCaptureKind(kind))
    fail(start, index() + " has unknown kind " + hex(kind) + " (corrupt, or not a capture)");
  r.kind = static_cast<CaptureKind>(kind);
  const std::uint64_t length = getLE(head + 9, 4);
  if (length > kCaptureMaxPayload)
    fail(start, index() + " claims " + std::to_string(length) + " payload bytes (more than 16 MiB: corrupt)");
  r.data.resize(static_cast<std::size_t>(length));
  const std::size_t body = length > 0 ? readSome(&r.data[0], r.data.size()) : 0;
  if (body < length)
    fail(start, "truncated: " + index() + " needs " + std::to_string(kCaptureRecordHeader) + " + " +
                    std::to_string(length) + " bytes, " + std::to_string(got + body) + " are left" + keep());
  if ((r.kind == CaptureKind::Opened || r.kind == CaptureKind::Baud) && length < 4)
    fail(start, index() + " ('" + std::string(1, static_cast<char>(kind)) + "') has " + std::to_string(length) +
                    " payload bytes; it needs 4 (the baud)");
  ++records_;
  return r;
}

CaptureSummary scanCapture(const std::string& path)
{
  CaptureReader reader(path);
  CaptureSummary s;
  s.header = reader.header();
  bool first = true;
  while (const std::optional<CaptureRecord> r = reader.next())
  {
    ++s.records;
    ++s.count[r->kind];
    if (r->kind == CaptureKind::Read)
      s.bytes_read += r->data.size();
    else if (r->kind == CaptureKind::Written)
      s.bytes_written += r->data.size();
    else if (r->kind == CaptureKind::Opened)
      ++s.sessions;
    if (first)
      s.first_ns = r->time_ns;
    first = false;
    s.last_ns = r->time_ns;
  }
  s.size = reader.offset();
  return s;
}

std::string expandCapturePath(const std::string& pattern, std::time_t t)
{
  if (pattern.find('%') == std::string::npos)
    return pattern;
  std::tm tm{};
  localtime_r(&t, &tm);
  std::vector<char> buf(pattern.size() * 4 + 64);
  const std::size_t n = std::strftime(buf.data(), buf.size(), pattern.c_str(), &tm);
  return n > 0 ? std::string(buf.data(), n) : pattern;
}

}  // namespace romeo
