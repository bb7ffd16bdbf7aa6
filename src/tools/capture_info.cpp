// `rosrun romeo capture_info FILE [--records]`: checks a line capture (docs/protocols.md, "Line captures")
// and prints what it holds; with --records, one line per record (offset, time since the first, kind,
// length, the payload's first bytes with non-printing ones escaped). A file that is not a capture, of
// another version or cut short: the reader's error (file and offset) on stderr, exit status 1.
#include <cstdio>
#include <cstring>
#include <string>

#include "romeo/core/line_capture.h"

namespace
{

std::string escaped(const std::string& data, std::size_t max)
{
  std::string out;
  for (std::size_t i = 0; i < data.size() && i < max; ++i)
  {
    const auto c = static_cast<unsigned char>(data[i]);
    char buf[8];
    if (c == '\r')
      out += "\\r";
    else if (c == '\n')
      out += "\\n";
    else if (c < 0x20 || c >= 0x7F || c == '\\')
    {
      std::snprintf(buf, sizeof(buf), "\\x%02X", c);
      out += buf;
    }
    else
      out.push_back(static_cast<char>(c));
  }
  if (data.size() > max)
    out += "...";
  return out;
}

const char* kindName(romeo::CaptureKind k)
{
  switch (k)
  {
    case romeo::CaptureKind::Opened:
      return "opened";
    case romeo::CaptureKind::Read:
      return "read";
    case romeo::CaptureKind::Idle:
      return "idle";
    case romeo::CaptureKind::Written:
      return "written";
    case romeo::CaptureKind::Baud:
      return "baud";
    case romeo::CaptureKind::Configured:
      return "configured";
    case romeo::CaptureKind::Closed:
      return "closed";
  }
  return "?";
}

}  // namespace

int main(int argc, char** argv)
{
  if (argc < 2 || argc > 3 || (argc == 3 && std::strcmp(argv[2], "--records") != 0))
  {
    std::fprintf(stderr, "usage: capture_info FILE [--records]\n");
    return 2;
  }
  const std::string path = argv[1];
  try
  {
    const romeo::CaptureSummary s = romeo::scanCapture(path);
    std::printf("%s: romeo line capture, version %u, %llu bytes\n", path.c_str(), s.header.version,
                static_cast<unsigned long long>(s.size));
    std::printf("source: %s\n", s.header.source.c_str());
    std::printf("records: %llu over %.3f s, %d line session(s)\n", static_cast<unsigned long long>(s.records),
                (s.last_ns - s.first_ns) * 1e-9, s.sessions);
    for (const auto& kv : s.count)
      std::printf("  %c %-10s %llu\n", static_cast<char>(kv.first), kindName(kv.first),
                  static_cast<unsigned long long>(kv.second));
    std::printf("bytes read from the device: %llu, written to it: %llu\n",
                static_cast<unsigned long long>(s.bytes_read), static_cast<unsigned long long>(s.bytes_written));
    if (argc == 3)
    {
      romeo::CaptureReader reader(path);
      std::int64_t t0 = 0;
      bool first = true;
      while (const auto r = reader.next())
      {
        if (first)
          t0 = r->time_ns;
        first = false;
        std::string shown = escaped(r->data, 48);
        if (r->kind == romeo::CaptureKind::Opened || r->kind == romeo::CaptureKind::Baud)
          shown = std::to_string(romeo::captureBaudOf(*r)) + " baud " + escaped(r->data.substr(4), 44);
        std::printf("%10llu %10.6f %c %5zu %s\n", static_cast<unsigned long long>(r->offset), (r->time_ns - t0) * 1e-9,
                    static_cast<char>(r->kind), r->data.size(), shown.c_str());
      }
    }
  }
  catch (const romeo::CaptureError& e)
  {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
  return 0;
}
