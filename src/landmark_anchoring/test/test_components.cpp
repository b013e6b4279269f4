// The recognisers' connected components: OpenCV's labels, statistics and centroids.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "../src/core/recognition/context.h"

namespace landmark_anchoring::recognition {
namespace {

TEST(Components, TheSameAsOpenCVsConnectedComponentsWithStats) {
  cv::RNG rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    cv::Mat mask = cv::Mat::zeros(240, 320, CV_8UC1);
    for (int k = 0; k < 25; ++k)
      cv::ellipse(mask, cv::Point(rng.uniform(0, 320), rng.uniform(0, 240)), cv::Size(rng.uniform(1, 30), rng.uniform(1, 20)),
                  rng.uniform(0, 180), 0, 360, 255, rng.uniform(0, 2) ? cv::FILLED : 1);
    cv::Mat labels, stats, centroids, cv_labels, cv_stats, cv_centroids;
    const int n = connectedComponentsWithStats(mask, &labels, &stats, &centroids);
    ASSERT_EQ(n, cv::connectedComponentsWithStats(mask, cv_labels, cv_stats, cv_centroids, 8, CV_32S));
    ASSERT_GT(n, 5);
    EXPECT_EQ(cv::countNonZero(labels != cv_labels), 0);
    for (int c = 1; c < n; ++c) {
      for (int k = 0; k < cv::CC_STAT_MAX; ++k) EXPECT_EQ(stats.at<int>(c, k), cv_stats.at<int>(c, k)) << c << " " << k;
      EXPECT_NEAR(centroids.at<double>(c, 0), cv_centroids.at<double>(c, 0), 1e-9);
      EXPECT_NEAR(centroids.at<double>(c, 1), cv_centroids.at<double>(c, 1), 1e-9);
    }
  }
}

}  // namespace
}  // namespace landmark_anchoring::recognition
