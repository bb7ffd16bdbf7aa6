#include "romeo/core/devices/dsp3000/dsp3000.h"

#include <cmath>

#include "romeo/core/devices/ascii_fields.h"

namespace romeo
{
namespace dsp3000
{

Mode modeAfter(Command command, Mode current)
{
  switch (command)
  {
    case Command::Rate:
      return Mode::Rate;
    case Command::IncrementalAngle:
      return Mode::IncrementalAngle;
    case Command::IntegratedAngle:
      return Mode::IntegratedAngle;
    case Command::Zero:
      break;
  }
  return current;
}

std::string encodeLine(double value, bool valid)
{
  if (!std::isfinite(value))
  {
    value = 0.0;
    valid = false;
  }
  const std::string v = ascii::formatFixed(value, 6);
  std::string line;
  if (v.size() < 15)
    line.assign(15 - v.size(), ' ');
  line += v;
  line += valid ? "   1\r\n" : "   0\r\n";
  return line;
}

std::string encodeCommand(Command command)
{
  return std::string(3, static_cast<char>(command));
}

bool decodeLine(const std::string& line, Sample& sample)
{
  // Tokens separated by spaces (tabs tolerated): exactly a decimal and a one-digit flag.
  std::vector<std::string> tokens;
  std::string token;
  for (char c : line)
  {
    if (c == ' ' || c == '\t')
    {
      if (!token.empty())
        tokens.push_back(token);
      token.clear();
    }
    else
    {
      token += c;
    }
  }
  if (!token.empty())
    tokens.push_back(token);
  if (tokens.size() != 2 || (tokens[1] != "0" && tokens[1] != "1"))
    return false;
  double v = 0.0;
  if (!ascii::parseDecimal(tokens[0], v))
    return false;
  sample.value = v;
  sample.valid = (tokens[1] == "1");
  return true;
}

LineParser::LineParser(std::size_t max_length) : max_length_(max_length)
{
  line_.reserve(max_length_);
}

void LineParser::reset()
{
  line_.clear();
  skipping_ = false;
  last_cr_ = false;
}

std::vector<Sample> LineParser::feed(const char* data, std::size_t size)
{
  std::vector<Sample> out;
  for (std::size_t i = 0; i < size; ++i)
  {
    const char c = data[i];
    const auto u = static_cast<unsigned char>(c);
    const bool lf_after_cr = (c == '\n' && last_cr_);
    last_cr_ = (c == '\r');
    if (c == '\n' || c == '\r')
    {
      if (skipping_)
        skipping_ = false;  // the rejected line ends here; the next one is ours again
      else if (!line_.empty())
        endLine(out);
      else if (!lf_after_cr)
        ++stats_.empty_lines;  // CR LF is one terminator, not a line and an empty line
      line_.clear();
      continue;
    }
    if (skipping_)
      continue;
    if ((u < 0x20 && c != '\t') || u > 0x7E)
    {
      ++stats_.bad_character;
      line_.clear();
      skipping_ = true;
    }
    else if (line_.size() >= max_length_)
    {
      ++stats_.too_long;
      line_.clear();
      skipping_ = true;
    }
    else
    {
      line_ += c;
    }
  }
  return out;
}

void LineParser::endLine(std::vector<Sample>& out)
{
  Sample s;
  if (decodeLine(line_, s))
  {
    ++stats_.lines;
    out.push_back(s);
  }
  else
  {
    ++stats_.bad_syntax;
  }
}

std::vector<Command> CommandParser::feed(const char* data, std::size_t size)
{
  std::vector<Command> out;
  for (std::size_t i = 0; i < size; ++i)
  {
    const char c = data[i];
    if (c == 'R' || c == 'A' || c == 'P' || c == 'Z')
    {
      if (c != run_letter_)
      {
        run_letter_ = c;
        run_length_ = 0;
      }
      // Emit on the first letter of each group of three: no waiting for the rest, which may never
      // come if a byte was lost, and the repeats of a tripled command add nothing.
      if (run_length_ % 3 == 0)
      {
        out.push_back(static_cast<Command>(c));
        ++stats_.commands;
      }
      ++run_length_;
      continue;
    }
    // MRPT's CGyroKVHDSP3000 sends each letter as "R\n" with the string's NUL: separators, not noise.
    if (c != ' ' && c != '\r' && c != '\n' && c != '\0')
      ++stats_.garbage_bytes;
    run_letter_ = '\0';
    run_length_ = 0;
  }
  return out;
}

}  // namespace dsp3000
}  // namespace romeo
