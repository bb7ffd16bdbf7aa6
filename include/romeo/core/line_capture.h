// Line captures: a serial line's raw traffic with timestamps, written by a driver on the vehicle (or in
// hil.launch) and replayed later through the same driver (ReplayLine), as velodyne does with pcap files.
// The format (docs/protocols.md, "Line captures"), all integers little-endian:
//   header  magic 89 52 4C 43 0D 0A 1A 0A ("\x89RLC\r\n\x1a\n"), u16 version (1), u16 n, n bytes of
//           source text (who recorded what, e.g. "romeo1/gps_driver port=/dev/ttyUSB1 baud=38400")
//   record  i64 time (ns since the Unix epoch, the recorder's system clock), u8 kind, u32 length,
//           length bytes of payload; kinds: 'O' opened (u32 baud, then the port's path), 'R' bytes read
//           from the device, 'I' a read that timed out after data (empty), 'W' bytes written to it,
//           'B' line speed changed (u32 baud), 'S' start-up done (empty), 'C' closed (the reason, text).
// A reader rejects a file that is not a capture, of another version, or cut short, naming the file and
// the byte offset. ROS-free.
#ifndef ROMEO_CORE_LINE_CAPTURE_H
#define ROMEO_CORE_LINE_CAPTURE_H

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <ctime>
#include <map>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>

namespace romeo
{

/// A capture file that cannot be created, written or read, or is not a valid capture; what() names the
/// file and, for a bad file, the byte offset.
class CaptureError : public std::runtime_error
{
public:
  explicit CaptureError(const std::string& what) : std::runtime_error(what) {}
};

/// What a record says happened on the line.
enum class CaptureKind : std::uint8_t
{
  Opened = 'O',      ///< the port was opened: u32 baud, then its path
  Read = 'R',        ///< bytes the host read from the device, as one read() returned them
  Idle = 'I',        ///< the first read that timed out after data: a parser's idle() ran here
  Written = 'W',     ///< bytes the host wrote to the device
  Baud = 'B',        ///< the host changed the line speed: u32 baud
  Configured = 'S',  ///< the device's start-up is done; streaming follows
  Closed = 'C',      ///< the port was closed: the reason
};

/// True for the kinds version 1 defines.
bool knownCaptureKind(std::uint8_t kind);

constexpr char kCaptureMagic[8] = { '\x89', 'R', 'L', 'C', '\r', '\n', '\x1a', '\n' };
constexpr std::uint16_t kCaptureVersion = 1;
constexpr std::size_t kCaptureHeaderFixed = 12;  ///< magic, version, source length
constexpr std::size_t kCaptureRecordHeader = 13;  ///< time, kind, length
/// Longest payload a reader accepts (a larger length field is a corrupt file, not a read).
constexpr std::uint32_t kCaptureMaxPayload = 16u << 20;

/// One record.
struct CaptureRecord
{
  std::int64_t time_ns = 0;  ///< ns since the Unix epoch
  CaptureKind kind = CaptureKind::Read;
  std::string data;          ///< the payload
  std::uint64_t offset = 0;  ///< of the record's first byte in the file
};

/// The u32 little-endian payload of an Opened or Baud record.
std::string captureBaudPayload(int baud);
/// The baud of an Opened or Baud record (its first four bytes).
int captureBaudOf(const CaptureRecord& record);

/// Appends records to a new capture file. Thread-safe; every record goes to the file in one write(2),
/// so a crash loses at most the record being written.
class CaptureWriter
{
public:
  /// Creates path (never replacing an existing file) and writes the header. Throws CaptureError.
  CaptureWriter(const std::string& path, const std::string& source);
  ~CaptureWriter();
  CaptureWriter(const CaptureWriter&) = delete;
  CaptureWriter& operator=(const CaptureWriter&) = delete;

  /// Records an event now (system clock). Never throws: a failed write (disk full) stops the capture
  /// and is reported by error().
  void record(CaptureKind kind, const char* data, std::size_t size);
  void record(CaptureKind kind, const std::string& data) { record(kind, data.data(), data.size()); }
  /// The same with an explicit time (ns since the Unix epoch), for tests and tools.
  void record(std::int64_t time_ns, CaptureKind kind, const char* data, std::size_t size);

  const std::string& path() const { return path_; }
  std::uint64_t records() const;
  std::uint64_t bytes() const;  ///< file size so far
  /// Empty while the capture works; otherwise why it stopped ("capture '/x': write failed (No space left...)").
  std::string error() const;

private:
  std::string path_;
  int fd_ = -1;
  mutable std::mutex mutex_;
  std::uint64_t records_ = 0, bytes_ = 0;
  std::string error_;
};

/// The header of a capture.
struct CaptureHeader
{
  std::uint16_t version = 0;
  std::string source;
  std::uint64_t size = 0;  ///< bytes, where the first record starts
};

/// Reads a capture record by record. Every error names the file and the offset.
class CaptureReader
{
public:
  /// Opens path and reads the header; records are read up to `limit` bytes of the file (a file
  /// still being written is read as it was). Throws CaptureError.
  explicit CaptureReader(const std::string& path, std::uint64_t limit = UINT64_MAX);
  ~CaptureReader();
  CaptureReader(const CaptureReader&) = delete;
  CaptureReader& operator=(const CaptureReader&) = delete;

  const CaptureHeader& header() const { return header_; }
  /// The next record, or nullopt at the end. Throws CaptureError for a record cut short or invalid.
  std::optional<CaptureRecord> next();
  /// Offset of the next record.
  std::uint64_t offset() const { return offset_; }
  const std::string& path() const { return path_; }

private:
  [[noreturn]] void fail(std::uint64_t offset, const std::string& what) const;
  /// Reads exactly n bytes or returns fewer at the end.
  std::size_t readSome(char* buffer, std::size_t n);

  std::string path_;
  std::FILE* file_ = nullptr;
  std::uint64_t size_ = 0, offset_ = 0;
  std::uint64_t records_ = 0;
  CaptureHeader header_;
};

/// A whole capture, read and checked.
struct CaptureSummary
{
  CaptureHeader header;
  std::uint64_t size = 0;                        ///< file bytes
  std::uint64_t records = 0;
  std::map<CaptureKind, std::uint64_t> count;    ///< records per kind
  std::uint64_t bytes_read = 0, bytes_written = 0;  ///< payload bytes of R and W records
  std::int64_t first_ns = 0, last_ns = 0;        ///< times of the first and last records
  int sessions = 0;                              ///< Opened records
};

/// Reads every record of path; throws CaptureError (file and offset) at the first problem.
CaptureSummary scanCapture(const std::string& path);

/// A capture path with strftime conversions (%Y%m%d-%H%M%S) expanded for local time t, so a driver
/// restarted with the same parameter starts a new file rather than refusing to replace the old one.
std::string expandCapturePath(const std::string& pattern, std::time_t t);

}  // namespace romeo

#endif  // ROMEO_CORE_LINE_CAPTURE_H
