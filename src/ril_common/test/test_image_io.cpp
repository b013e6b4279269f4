// The image files: PGMs written byte for byte here, PNGs cross-checked with another decoder
// and encoder (Python's OpenCV, /usr/bin/python3 with python3-opencv).
#include "ril_common/image_io.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "ril_common/input_error.h"
#include "temp_files.h"

namespace ril_common {
namespace {

namespace fs = std::filesystem;
using ril_common::InputError;

class ImageFiles : public testing::TempFiles {
 protected:
  // The message of the InputError that reading `path` throws.
  static std::string readError(const std::string& path) {
    try {
      readImage(path);
    } catch (const InputError& e) {
      EXPECT_EQ(e.source(), path);
      return e.what();
    }
    ADD_FAILURE() << "no InputError for " << path;
    return "";
  }
  // Runs a Python snippet (argv[1] = the test's folder); its stdout.
  std::string python(const std::string& code) const {
    const std::string script = write("check.py", code), out = (dir_ / "out.txt").string();
    const std::string cmd = "/usr/bin/python3 " + script + " " + dir_.string() + " > " + out;
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
    std::ifstream in(out);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }

};

TEST_F(ImageFiles, BinaryAndPlainPgmWithCommentsAndMaxval) {
  const Image8 p5 = readImage(write("a.pgm", "P5\n# made by hand\n3 2 # w h\n255\n" + std::string("\x00\x10\x80\xff\x01\xfe", 6)));
  ASSERT_EQ(p5.width, 3);
  ASSERT_EQ(p5.height, 2);
  ASSERT_EQ(p5.channels, 1);
  EXPECT_EQ(p5.pixels, (std::vector<uint8_t>{0x00, 0x10, 0x80, 0xff, 0x01, 0xfe}));
  // maxval 15: scaled to 0..255 (v 255 / 15 = 17 v); plain samples over several lines.
  const Image8 p2 = readImage(write("b.pgm", "P2\n2 2\n15\n0 15\n  7\n1\n"));
  EXPECT_EQ(p2.pixels, (std::vector<uint8_t>{0, 255, 119, 17}));
  // 16 bits, big-endian: 65535 -> 255, 257 -> 1, 32896 -> 128.
  const Image8 p16 = readImage(write("c.pgm", "P5 3 1 65535 " + std::string("\xff\xff\x01\x01\x80\x80", 6)));
  EXPECT_EQ(p16.pixels, (std::vector<uint8_t>{255, 1, 128}));
}

TEST_F(ImageFiles, MalformedPgmNamesTheFileAndWhatWasExpected) {
  struct Case {
    std::string bytes, expected;
  };
  const std::vector<Case> cases = {
      {"P5\n3 x\n255\n", "byte 5: expected the PGM header's height"},
      {"P53 2\n255\n", "byte 2: expected whitespace before the PGM header's width"},
      {"P5\n0 2\n255\n", "expected the PGM header's width (a positive integer), got '0"},
      {"P5\n2 2\n70000\n", "maxval (an integer in 1..65535)"},
      {"P5\n2 2\n255\n\x01\x02\x03", "the raster is truncated: 3 bytes, expected 4"},
      {"P5\n1 1\n100\n\xc8", "sample 0: 200 is above the maxval 100"},
      {"P5\n1 1\n255\n\x01junk", "byte 12: expected the end of the file after 1 samples, got 'junk'"},
      {"P2\n2 1\n255\n1 2x\n", "expected sample 1 of 2 (a decimal integer), got '2x"},
      {"P2\n2 1\n255\n1\n", "expected sample 1 of 2 (a decimal integer), got 'the end of the file'"},
      {"GIF89a..", "expected a PGM (starting 'P5' or 'P2') or a PNG image, the file starts with 'GIF89a..'"},
      {"\x89PNG\r\n\x1a\nrest", "not a readable PNG"},
  };
  for (const Case& c : cases) {
    const std::string path = write("bad.pgm", c.bytes);
    const std::string message = readError(path);
    EXPECT_EQ(message.rfind(path + ": ", 0), 0u) << message;
    EXPECT_NE(message.find(c.expected), std::string::npos) << message << "\nexpected: " << c.expected;
  }
  EXPECT_NE(readError((dir_ / "none.pgm").string()).find("cannot open the image"), std::string::npos);
}

TEST_F(ImageFiles, WrittenPgmReadsBack) {
  Image8 img(4, 3, 1);
  for (size_t i = 0; i < img.pixels.size(); ++i) img.pixels[i] = uint8_t(i * 20 + 3);
  const std::string path = (dir_ / "w.pgm").string();
  writePgm(path, img);
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  EXPECT_EQ(s.str(), "P5\n4 3\n255\n" + std::string(img.pixels.begin(), img.pixels.end()));
  EXPECT_EQ(readImage(path).pixels, img.pixels);
  EXPECT_THROW(writePgm(path, Image8(2, 2, 3)), InputError);
}

// writePng's file, decoded by OpenCV (Python): the same pixels, channel order as stated.
TEST_F(ImageFiles, WrittenPngDecodesElsewhere) {
  Image8 bgr(5, 3, 3);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 5; ++c) {
      uint8_t* px = bgr.row(r) + 3 * c;
      px[0] = uint8_t(10 * c), px[1] = uint8_t(50 * r), px[2] = uint8_t(200 + c + r);  // blue, green, red
    }
  writePng((dir_ / "bgr.png").string(), bgr, true);
  Image8 grey(2, 2, 1);
  grey.pixels = {0, 85, 170, 255};
  writePng((dir_ / "grey.png").string(), grey);
  const std::string out = python(
      "import sys, cv2\n"
      "d = sys.argv[1]\n"
      "a = cv2.imread(d + '/bgr.png', cv2.IMREAD_UNCHANGED)\n"  // OpenCV: BGR
      "print(a.shape, a[2, 4].tolist(), a[0, 0].tolist())\n"
      "g = cv2.imread(d + '/grey.png', cv2.IMREAD_UNCHANGED)\n"
      "print(g.shape, g.flatten().tolist())\n");
  EXPECT_EQ(out, "(3, 5, 3) [40, 100, 206] [0, 0, 200]\n(2, 2) [0, 85, 170, 255]\n");
}

// A PNG map image from another encoder: grey, RGB and grey + alpha keep their channels.
TEST_F(ImageFiles, PngFromElsewhereReads) {
  python(
      "import sys, cv2, numpy as np\n"
      "d = sys.argv[1]\n"
      "cv2.imwrite(d + '/g.png', np.array([[0, 254, 205]], np.uint8))\n"
      "cv2.imwrite(d + '/c.png', np.array([[[1, 2, 3], [250, 251, 252]]], np.uint8))\n");
  const Image8 g = readImage((dir_ / "g.png").string());
  EXPECT_EQ(g.channels, 1);
  EXPECT_EQ(g.pixels, (std::vector<uint8_t>{0, 254, 205}));
  const Image8 c = readImage((dir_ / "c.png").string());
  ASSERT_EQ(c.channels, 3);
  EXPECT_EQ(c.pixels, (std::vector<uint8_t>{3, 2, 1, 252, 251, 250}));  // RGB: OpenCV wrote BGR
}

}  // namespace
}  // namespace ril_common
