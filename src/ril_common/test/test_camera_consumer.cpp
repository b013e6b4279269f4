// The camera consumer's translation of sim_node's stereo messages (no roscore).
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "ril_common/ros/camera_consumer.h"

namespace ril_common {
namespace {

sensor_msgs::CameraInfo info(double fx, double tx, unsigned width = 320, unsigned height = 240) {
  sensor_msgs::CameraInfo c;
  c.width = width, c.height = height;
  c.K = {fx, 0, 159.5, 0, fx, 119.5, 0, 0, 1};
  c.P = {fx, 0, 159.5, tx, 0, fx, 119.5, 0, 0, 0, 1, 0};
  return c;
}

TEST(CameraConsumer, ARectifiedPairAsCameraInfoDescribesIt) {
  const StereoCamera c = cameraFromInfo(info(277.0, 0), info(277.0, -277.0 * 0.06));
  ASSERT_TRUE(c.valid());
  EXPECT_EQ(c.width, 320);
  EXPECT_EQ(c.height, 240);
  EXPECT_DOUBLE_EQ(c.fx, 277.0);
  EXPECT_DOUBLE_EQ(c.cy, 119.5);
  EXPECT_NEAR(c.baseline, 0.06, 1e-12);
  EXPECT_NEAR(c.disparityAt(2.0), 277.0 * 0.06 / 2.0, 1e-12);
  // Not a pair: images of other sizes, or no baseline.
  EXPECT_FALSE(cameraFromInfo(info(277.0, 0), info(277.0, -16.6, 640, 480)).valid());
  EXPECT_FALSE(cameraFromInfo(info(277.0, 0), info(277.0, 0)).valid());
}

sensor_msgs::Image image(const std::string& encoding, unsigned channels) {
  sensor_msgs::Image m;
  m.width = 4, m.height = 2, m.encoding = encoding, m.step = 4 * channels;
  m.data.assign(m.step * m.height, 0);
  for (size_t i = 0; i < m.data.size(); ++i) m.data[i] = static_cast<uint8_t>(i);
  return m;
}

TEST(CameraConsumer, ImagesAreRgbOrMonoAndNeverReadBeyondTheirData) {
  const sensor_msgs::Image rgb = image("rgb8", 3), bgr = image("bgr8", 3), mono = image("mono8", 1);
  const cv::Mat a = imageOf(rgb), b = imageOf(bgr), m = imageOf(mono);
  EXPECT_EQ(a.data, rgb.data.data());  // shares the message's data
  EXPECT_EQ(a.type(), CV_8UC3);
  EXPECT_EQ(m.type(), CV_8UC1);
  // bgr8 comes back as RGB: the first pixel's bytes (0, 1, 2) reversed.
  EXPECT_EQ(b.at<cv::Vec3b>(0, 0), cv::Vec3b(2, 1, 0));
  EXPECT_EQ(b.at<cv::Vec3b>(1, 3), cv::Vec3b(23, 22, 21));
  const auto error = [](const sensor_msgs::Image& msg) {
    try {
      imageOf(msg);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  sensor_msgs::Image shorter = rgb;
  shorter.data.pop_back();
  EXPECT_NE(error(shorter).find("holds 23 bytes"), std::string::npos) << error(shorter);
  sensor_msgs::Image narrow = rgb;
  narrow.step = 8;  // fewer bytes a row than 4 RGB pixels
  EXPECT_NE(error(narrow).find("step 8"), std::string::npos) << error(narrow);
  EXPECT_NE(error(image("16UC1", 2)).find("'16UC1'"), std::string::npos);
}

TEST(CameraConsumer, AStereoPairIsItsImagesAndACameraThatDescribesThem) {
  const sensor_msgs::CameraInfo l = info(277.0, 0, 4, 2), r = info(277.0, -16.6, 4, 2);
  const StereoPair p = stereoPairOf(image("rgb8", 3), image("bgr8", 3), l, r);
  EXPECT_EQ(p.left.size(), cv::Size(4, 2));
  EXPECT_NEAR(p.camera.baseline, 16.6 / 277.0, 1e-12);
  const auto error = [&](const sensor_msgs::CameraInfo& li, const sensor_msgs::CameraInfo& ri) {
    try {
      stereoPairOf(image("rgb8", 3), image("rgb8", 3), li, ri);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  // Infos of other images, or of no pair.
  EXPECT_NE(error(info(277.0, 0), info(277.0, -16.6)).find("does not describe"), std::string::npos);
  EXPECT_NE(error(l, info(277.0, 0, 4, 2)).find("does not describe"), std::string::npos);
}

}  // namespace
}  // namespace ril_common
