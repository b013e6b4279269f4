#include "ril_common/image_io.h"

#include <png.h>

#include <cctype>
#include <cmath>
#include <fstream>
#include <iterator>

#include "ril_common/input_error.h"

namespace ril_common {

using ril_common::InputError;

namespace {

constexpr size_t kMaxPixels = size_t(1) << 28;  // a corrupt header must not allocate gigabytes

std::string printable(const std::string& bytes, size_t from, size_t n) {
  std::string out;
  for (size_t i = from; i < bytes.size() && i < from + n; ++i)
    out += std::isprint(static_cast<unsigned char>(bytes[i])) ? bytes[i] : '?';
  return out;
}

// Netpbm's PGM (netpbm.sourceforge.net/doc/pgm.html): "P5" or "P2", whitespace, width,
// whitespace, height, whitespace, maxval, one whitespace character, the raster; '#' starts a
// comment up to the end of its line anywhere before the maxval's end.
class PgmReader {
 public:
  PgmReader(const std::string& path, const std::string& bytes) : path_(path), b_(bytes) {}

  Image8 read() {
    const bool plain = b_[1] == '2';
    pos_ = 2;
    const long width = header("width (a positive integer)", 1, 1 << 30);
    const long height = header("height (a positive integer)", 1, 1 << 30);
    if (size_t(width) * size_t(height) > kMaxPixels)
      throw InputError(path_, "PGM header: " + std::to_string(width) + " x " + std::to_string(height) +
                                  " pixels is too large (expected at most 2^28)");
    const long maxval = header("maxval (an integer in 1..65535)", 1, 65535);
    Image8 image(int(width), int(height), 1);
    const auto scale = [&](long v, size_t sample) {
      if (v > maxval)
        throw InputError(path_, "sample " + std::to_string(sample) + ": " + std::to_string(v) +
                                    " is above the maxval " + std::to_string(maxval));
      return uint8_t(maxval == 255 ? v : std::lround(double(v) * 255.0 / double(maxval)));
    };
    const size_t n = image.pixels.size();
    if (plain) {
      for (size_t i = 0; i < n; ++i) image.pixels[i] = scale(sample(i, n), i);
      skipSpace(false);
    } else {
      if (pos_ >= b_.size() || !std::isspace(static_cast<unsigned char>(b_[pos_])))
        throw InputError(path_, "byte " + std::to_string(pos_) + ": expected one whitespace character after the maxval");
      ++pos_;
      const size_t bytes_per = maxval < 256 ? 1 : 2;
      if (b_.size() - pos_ < n * bytes_per)
        throw InputError(path_, "the raster is truncated: " + std::to_string(b_.size() - pos_) + " bytes, expected " +
                                    std::to_string(n * bytes_per) + " (" + std::to_string(width) + " x " +
                                    std::to_string(height) + " samples of " + std::to_string(bytes_per) + " byte(s))");
      const auto* raster = reinterpret_cast<const unsigned char*>(b_.data() + pos_);
      for (size_t i = 0; i < n; ++i)
        image.pixels[i] = scale(bytes_per == 1 ? raster[i] : (raster[2 * i] << 8 | raster[2 * i + 1]), i);
      pos_ += n * bytes_per;
      skipSpace(false);  // a trailing newline is harmless (map_server reads such files)
    }
    if (pos_ < b_.size())
      throw InputError(path_, "byte " + std::to_string(pos_) + ": expected the end of the file after " +
                                  std::to_string(n) + " samples, got '" + printable(b_, pos_, 8) + "'");
    return image;
  }

 private:
  void skipSpace(bool comments) {
    while (pos_ < b_.size()) {
      const char c = b_[pos_];
      if (comments && c == '#') {
        while (pos_ < b_.size() && b_[pos_] != '\n' && b_[pos_] != '\r') ++pos_;
      } else if (std::isspace(static_cast<unsigned char>(c))) {
        ++pos_;
      } else {
        break;
      }
    }
  }
  // A decimal number at pos_ (after whitespace), in [lo, hi].
  long number(const std::string& what, long lo, long hi, bool comments) {
    const size_t before = pos_;
    skipSpace(comments);
    if (before == 2 && pos_ == before)  // the magic number and the width
      throw InputError(path_, "byte " + std::to_string(pos_) + ": expected whitespace before " + what);
    const size_t start = pos_;
    long v = 0;
    while (pos_ < b_.size() && std::isdigit(static_cast<unsigned char>(b_[pos_])) && v <= hi) v = v * 10 + (b_[pos_++] - '0');
    const bool ended = pos_ >= b_.size() || std::isspace(static_cast<unsigned char>(b_[pos_])) || (comments && b_[pos_] == '#');
    if (pos_ == start || !ended || v < lo || v > hi)
      throw InputError(path_, "byte " + std::to_string(start) + ": expected " + what + ", got '" +
                                  (start < b_.size() ? printable(b_, start, 8) : std::string("the end of the file")) + "'");
    return v;
  }
  long header(const std::string& what, long lo, long hi) { return number("the PGM header's " + what, lo, hi, true); }
  long sample(size_t i, size_t n) {
    return number("sample " + std::to_string(i) + " of " + std::to_string(n) + " (a decimal integer)", 0, 65535, false);
  }

  const std::string& path_;
  const std::string& b_;
  size_t pos_ = 0;
};

Image8 readPng(const std::string& path, const std::string& bytes) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&png, bytes.data(), bytes.size()))
    throw InputError(path, std::string("not a readable PNG: ") + png.message);
  // 8 bits per channel, the file's grey/colour and alpha kept (a palette expanded).
  png.format &= PNG_FORMAT_FLAG_ALPHA | PNG_FORMAT_FLAG_COLOR;
  if (size_t(png.width) * png.height > kMaxPixels) {
    png_image_free(&png);
    throw InputError(path, "PNG of " + std::to_string(png.width) + " x " + std::to_string(png.height) +
                               " pixels is too large (expected at most 2^28)");
  }
  Image8 image(int(png.width), int(png.height), int(PNG_IMAGE_PIXEL_CHANNELS(png.format)));
  if (!png_image_finish_read(&png, nullptr, image.pixels.data(), 0, nullptr))
    throw InputError(path, std::string("not a readable PNG: ") + png.message);
  return image;
}

}  // namespace

Image8 readImage(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot open the image");
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.size() >= 2 && bytes[0] == 'P' && (bytes[1] == '5' || bytes[1] == '2')) return PgmReader(path, bytes).read();
  if (bytes.size() >= 8 && bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0) return readPng(path, bytes);
  throw InputError(path, "expected a PGM (starting 'P5' or 'P2') or a PNG image, the file starts with '" +
                             printable(bytes, 0, 8) + "'");
}

void writePgm(const std::string& path, const Image8& image) {
  if (image.channels != 1 || image.width <= 0 || image.height <= 0 ||
      image.pixels.size() != size_t(image.width) * image.height)
    throw InputError(path, "cannot write a PGM: expected a non-empty 1-channel image");
  std::ofstream out(path, std::ios::binary);
  out << "P5\n" << image.width << ' ' << image.height << "\n255\n";
  out.write(reinterpret_cast<const char*>(image.pixels.data()), std::streamsize(image.pixels.size()));
  if (!out) throw InputError(path, "cannot write the image");
}

void writePng(const std::string& path, const Image8& image, bool bgr) {
  static const png_uint_32 kFormats[5] = {0, PNG_FORMAT_GRAY, PNG_FORMAT_GA, PNG_FORMAT_RGB, PNG_FORMAT_RGBA};
  if (image.channels < 1 || image.channels > 4 || image.width <= 0 || image.height <= 0 ||
      image.pixels.size() != size_t(image.width) * image.height * image.channels)
    throw InputError(path, "cannot write a PNG: expected a non-empty image of 1-4 channels");
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  png.width = png_uint_32(image.width);
  png.height = png_uint_32(image.height);
  png.format = kFormats[image.channels] | (bgr && image.channels >= 3 ? PNG_FORMAT_FLAG_BGR : 0);
  if (!png_image_write_to_file(&png, path.c_str(), 0, image.pixels.data(), 0, nullptr)) {
    const std::string message = png.message;
    png_image_free(&png);
    throw InputError(path, "cannot write the PNG: " + message);
  }
}

}  // namespace ril_common
