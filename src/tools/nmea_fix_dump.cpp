// nmea_fix_dump: what romeo/NmeaGpsDriver makes of a receiver's NMEA capture, without ROS. Runs the
// core parser and fix combiner over a file (or stdin) and prints one line per fix, then the parser's
// and the combiner's counters. Lines starting with '#' are the capture's comments (GPSD's regression
// logs carry their header so) and are skipped unless --raw is given.
//
//   rosrun romeo nmea_fix_dump [--raw] capture.log
//
// Output, whitespace-separated, "nan" for a value the epoch does not have:
//   time_s lat_deg lon_deg alt_ellipsoid_m status quality covariance_source cov_east cov_north cov_up
// time_s: UTC seconds of day; alt_ellipsoid_m: GGA altitude + geoid separation; status: NavSatStatus
// (-1 no fix); covariance_source: 0 unknown, 1 HDOP, 2 GST; cov_*: the diagonal, m².
#include <cstdio>
#include <fstream>
#include <iostream>
#include <iterator>
#include <optional>
#include <string>

#include "romeo/core/nmea.h"
#include "romeo/core/nmea_fix.h"

namespace
{
void printValue(const std::optional<double>& v, const char* format)
{
  if (v)
    std::printf(format, *v);
  else
    std::printf(" nan");
}

void printFix(const romeo::nmea::Fix& f)
{
  printValue(f.time, "%.3f");
  printValue(f.latitude, " %.10f");
  printValue(f.longitude, " %.10f");
  printValue(f.altitude_ellipsoid, " %.4f");
  std::printf(" %d %d %d %.10g %.10g %.10g\n", f.status, f.quality, static_cast<int>(f.covariance_source),
              f.position_covariance[0], f.position_covariance[4], f.position_covariance[8]);
}

std::string withoutComments(std::istream& in)
{
  std::string out, line;
  while (std::getline(in, line))
    if (line.empty() || line[0] != '#')
      out += line + "\n";
  return out;
}
}  // namespace

int main(int argc, char** argv)
{
  bool raw = false;
  std::string path;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "--raw")
      raw = true;
    else if (a == "-h" || a == "--help" || !path.empty())
    {
      std::fprintf(stderr, "usage: nmea_fix_dump [--raw] [capture.log]   (stdin without a file)\n");
      return a == "-h" || a == "--help" ? 0 : 2;
    }
    else
      path = a;
  }
  std::ifstream file;
  if (!path.empty())
  {
    file.open(path, std::ios::binary);
    if (!file)
    {
      std::fprintf(stderr, "nmea_fix_dump: cannot open %s\n", path.c_str());
      return 1;
    }
  }
  std::istream& in = path.empty() ? std::cin : file;
  const std::string bytes = raw ? std::string(std::istreambuf_iterator<char>(in), {}) : withoutComments(in);

  romeo::nmea::Parser parser;
  romeo::nmea::FixCombiner combiner;
  for (const romeo::nmea::Sentence& s : parser.feed(bytes))
    for (const romeo::nmea::Fix& f : combiner.add(s))
      printFix(f);
  if (const auto f = combiner.flush())
    printFix(*f);

  const romeo::nmea::ParserStats p = parser.stats();
  const romeo::nmea::FixCombinerStats& c = combiner.stats();
  std::printf("# parser lines=%llu decoded=%llu ignored=%llu tolerated=%llu errors=%llu bad_checksum=%llu "
              "malformed_checksum=%llu too_long=%llu truncated=%llu bad_character=%llu bad_address=%llu "
              "bad_field_count=%llu bad_field=%llu garbage_bytes=%llu\n",
              static_cast<unsigned long long>(p.lines.lines), static_cast<unsigned long long>(p.decoded),
              static_cast<unsigned long long>(p.ignored), static_cast<unsigned long long>(p.tolerated),
              static_cast<unsigned long long>(p.errors()), static_cast<unsigned long long>(p.lines.bad_checksum),
              static_cast<unsigned long long>(p.lines.malformed_checksum),
              static_cast<unsigned long long>(p.lines.too_long), static_cast<unsigned long long>(p.lines.truncated),
              static_cast<unsigned long long>(p.lines.bad_character), static_cast<unsigned long long>(p.bad_address),
              static_cast<unsigned long long>(p.bad_field_count), static_cast<unsigned long long>(p.bad_field),
              static_cast<unsigned long long>(p.lines.garbage_bytes));
  std::printf("# combiner epochs=%llu fixes=%llu early=%llu late=%llu duplicates=%llu unplaced=%llu\n",
              static_cast<unsigned long long>(c.epochs), static_cast<unsigned long long>(c.fixes),
              static_cast<unsigned long long>(c.early), static_cast<unsigned long long>(c.late),
              static_cast<unsigned long long>(c.duplicates), static_cast<unsigned long long>(c.unplaced));
  return 0;
}
