// The image files of the planner (ROS-free): map_server's map images (binary P5 and plain P2
// PGM, and PNG through libpng) and the PNGs the tools draw. Its own small reader and writer
// instead of OpenCV's imgcodecs, which alone makes a process ~46 MB resident (GDAL, HDF5,
// poppler, ... it links; docs/benchmarks.md, "Footstep planner").
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace ril_common {

// 8 bits per channel, rows from the top of the picture, channels interleaved: 1 grey,
// 2 grey + alpha, 3 colour (RGB, or BGR for writePng(..., bgr = true)), 4 colour + alpha.
struct Image8 {
  int width = 0, height = 0, channels = 0;
  std::vector<uint8_t> pixels;  // height rows of width * channels bytes

  Image8() = default;
  Image8(int w, int h, int c) : width(w), height(h), channels(c), pixels(size_t(w) * h * c) {}
  uint8_t* row(int r) { return pixels.data() + size_t(r) * width * channels; }
  const uint8_t* row(int r) const { return pixels.data() + size_t(r) * width * channels; }
};

// Reads a PGM (P5 or P2, maxval 1..65535, '#' comments in the header; samples scaled to
// 0..255 as round(v 255 / maxval)) or a PNG (any colour type and depth; palette expanded,
// 16 bits reduced to 8 by libpng). Throws ril_common::InputError naming the file and
// what was expected where (the byte offset of a PGM's fault).
Image8 readImage(const std::string& path);

// Writes a binary PGM (P5, maxval 255) of a 1-channel image.
void writePgm(const std::string& path, const Image8& image);
// Writes a PNG with libpng (1-4 channels; bgr: the 3 or 4 channels are in OpenCV's order).
void writePng(const std::string& path, const Image8& image, bool bgr = false);

}  // namespace ril_common
