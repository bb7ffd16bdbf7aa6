// PGM (read natively) and PNG (libpng's simplified API, which needs no setjmp in our code).
#include <png.h>

#include <cctype>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <vector>

#include "map_input.h"

namespace romeo
{
namespace tools
{
namespace
{
class PgmParser
{
public:
  PgmParser(const std::string& bytes, const std::string& path) : b_(bytes), path_(path) {}

  GreyImage parse()
  {
    const bool ascii = b_[1] == '2';
    pos_ = 2;
    GreyImage img;
    img.width = static_cast<int>(headerNumber("width"));
    img.height = static_cast<int>(headerNumber("height"));
    const long maxval = headerNumber("maxval");
    if (img.width <= 0 || img.height <= 0)
      fail("zero image size");
    if (maxval <= 0 || maxval > 65535)
      fail("maxval must be 1..65535");
    const std::size_t count = static_cast<std::size_t>(img.width) * static_cast<std::size_t>(img.height);
    img.pixels.resize(count);
    if (!ascii)
      ++pos_;  // exactly one whitespace byte separates the header from binary samples
    const std::size_t bytes_per = maxval > 255 ? 2 : 1;
    if (!ascii && b_.size() < pos_ + count * bytes_per)
      fail("truncated pixel data");
    for (std::size_t i = 0; i < count; ++i)
    {
      long v;
      if (ascii)
        v = number("pixel data");
      else if (bytes_per == 1)
        v = static_cast<unsigned char>(b_[pos_ + i]);
      else
        v = (static_cast<unsigned char>(b_[pos_ + 2 * i]) << 8) | static_cast<unsigned char>(b_[pos_ + 2 * i + 1]);
      if (v > maxval)
        fail("pixel value above maxval");
      // Scale to 8 bits with rounding, so maxval 255 is the identity.
      img.pixels[i] = static_cast<std::uint8_t>((v * 255 + maxval / 2) / maxval);
    }
    return img;
  }

private:
  [[noreturn]] void fail(const std::string& why) const { throw InputError(path_ + ": bad PGM file (" + why + ")"); }

  void skipSpaceAndComments()
  {
    while (pos_ < b_.size())
    {
      if (b_[pos_] == '#')
        while (pos_ < b_.size() && b_[pos_] != '\n')
          ++pos_;
      else if (std::isspace(static_cast<unsigned char>(b_[pos_])))
        ++pos_;
      else
        break;
    }
  }

  long number(const char* what)
  {
    skipSpaceAndComments();
    if (pos_ >= b_.size() || !std::isdigit(static_cast<unsigned char>(b_[pos_])))
      fail(std::string("expected ") + what);
    long v = 0;
    while (pos_ < b_.size() && std::isdigit(static_cast<unsigned char>(b_[pos_])))
    {
      v = v * 10 + (b_[pos_++] - '0');
      if (v > std::numeric_limits<int>::max())
        fail(std::string(what) + " too large");
    }
    return v;
  }

  long headerNumber(const char* what)
  {
    const long v = number(what);
    if (pos_ >= b_.size() || !std::isspace(static_cast<unsigned char>(b_[pos_])))
      fail(std::string("expected whitespace after ") + what);
    return v;
  }

  const std::string& b_;
  const std::string& path_;
  std::size_t pos_ = 0;
};

GreyImage readPng(const std::string& bytes, const std::string& path)
{
  png_image png;
  std::memset(&png, 0, sizeof(png));
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&png, bytes.data(), bytes.size()))
    throw InputError(path + ": bad PNG file (" + png.message + ")");
  // RGBA, then average the colour channels ourselves (map_server does; libpng's own grey
  // conversion weights the channels).
  png.format = PNG_FORMAT_RGBA;
  std::vector<png_byte> rgba(PNG_IMAGE_SIZE(png));
  if (!png_image_finish_read(&png, nullptr, rgba.data(), 0, nullptr))
  {
    const std::string why = png.message;
    png_image_free(&png);
    throw InputError(path + ": bad PNG file (" + why + ")");
  }
  GreyImage img;
  img.width = static_cast<int>(png.width);
  img.height = static_cast<int>(png.height);
  img.pixels.resize(static_cast<std::size_t>(img.width) * img.height);
  for (std::size_t i = 0; i < img.pixels.size(); ++i)
  {
    const unsigned sum = rgba[4 * i] + rgba[4 * i + 1] + rgba[4 * i + 2];
    img.pixels[i] = static_cast<std::uint8_t>((sum + 1) / 3);
  }
  return img;
}
}  // namespace

GreyImage loadGreyImage(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw InputError(path + ": cannot open image (" + std::strerror(errno) + ")");
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad())
    throw InputError(path + ": cannot read image (" + std::strerror(errno) + ")");
  if (bytes.size() >= 2 && bytes[0] == 'P' && (bytes[1] == '2' || bytes[1] == '5'))
    return PgmParser(bytes, path).parse();
  static const unsigned char kPngSignature[8] = { 0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n' };
  if (bytes.size() >= 8 && std::memcmp(bytes.data(), kPngSignature, 8) == 0)
    return readPng(bytes, path);
  throw InputError(path + ": not a PGM (P2/P5) or PNG image");
}

}  // namespace tools
}  // namespace romeo
