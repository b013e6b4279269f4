// Stereo localisation on synthetic rectified pairs: a textured plane seen by both cameras,
// the right image made by resampling the left one at the plane's exact disparity.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <Eigen/Eigenvalues>
#include <random>

#include "landmark_anchoring/stereo.h"

namespace landmark_anchoring {
namespace {

StereoCamera camera320() {
  StereoCamera c;
  c.width = 320;
  c.height = 240;
  c.fx = c.fy = 160.0 / std::tan(M_PI / 6);
  c.cx = 159.5;
  c.cy = 119.5;
  c.baseline = 0.07;
  return c;
}

// A smooth random texture (blurred noise), big enough to be resampled.
cv::Mat texture(int w, int h, unsigned seed) {
  cv::Mat noise(h, w, CV_32F);
  cv::RNG rng(seed);
  rng.fill(noise, cv::RNG::UNIFORM, 0, 255);
  cv::GaussianBlur(noise, noise, cv::Size(0, 0), 1.2);
  cv::normalize(noise, noise, 20, 235, cv::NORM_MINMAX);
  return noise;
}

// Left and right images of the plane n . X = offset (left optical frame) painted with `tex`
// by its coordinates (X, Y) on the plane (tex pixel = 400 per m, centred).
void planePair(const StereoCamera& cam, const Eigen::Vector3d& n, double offset, const cv::Mat& tex, cv::Mat* left,
               cv::Mat* right) {
  auto paint = [&](double shift_x, cv::Mat* out) {
    cv::Mat mx(cam.height, cam.width, CV_32F), my(cam.height, cam.width, CV_32F);
    for (int v = 0; v < cam.height; ++v)
      for (int u = 0; u < cam.width; ++u) {
        // Ray of the camera at (shift_x, 0, 0) through (u, v).
        const Eigen::Vector3d o(shift_x, 0, 0), r = cam.ray(u, v);
        const double t = (offset - n.dot(o)) / n.dot(r);
        const Eigen::Vector3d x = o + t * r;
        mx.at<float>(v, u) = static_cast<float>(x.x() * 400 + tex.cols / 2.0);
        my.at<float>(v, u) = static_cast<float>(x.y() * 400 + tex.rows / 2.0);
      }
    cv::Mat f;
    cv::remap(tex, f, mx, my, cv::INTER_CUBIC, cv::BORDER_REFLECT);
    f.convertTo(*out, CV_8U);
  };
  paint(0.0, left);
  paint(cam.baseline, right);
}

TEST(Stereo, PointMatchesFindTheDisparityToATenthOfAPixel) {
  const StereoCamera cam = camera320();
  const cv::Mat tex = texture(1600, 1200, 1);
  cv::Mat l, r;
  const double depth = 1.5;  // fronto-parallel: d = fx b / Z everywhere
  planePair(cam, Eigen::Vector3d(0, 0, 1), depth, tex, &l, &r);
  StereoMatcher m;
  m.setImages(l, r, cam);
  int n = 0;
  for (int v = 30; v < 210; v += 20)
    for (int u = 60; u < 300; u += 20) {
      double d, score;
      if (!m.match(u, v, &d, &score)) continue;
      EXPECT_NEAR(d, cam.disparityAt(depth), 0.1) << u << "," << v;
      EXPECT_GT(score, 0.85);
      ++n;
    }
  EXPECT_GT(n, 80);
  double d;
  EXPECT_FALSE(m.match(2, 100, &d));  // too close to the border
}

// Near the left border the right image holds only the smaller disparities: asked for a complete
// range, the matcher declines there instead of returning the best of the part it can see.
TEST(Stereo, ACompleteRangeIsSearchedOnlyWhereTheRightImageHoldsIt) {
  const StereoCamera cam = camera320();
  const cv::Mat tex = texture(1600, 1200, 2);
  cv::Mat l, r;
  const double depth = 1.5;
  planePair(cam, Eigen::Vector3d(0, 0, 1), depth, tex, &l, &r);
  StereoMatcher m;
  m.setImages(l, r, cam);
  const int pr = m.options().patch_radius;
  const double d_true = cam.disparityAt(depth), d_lo = d_true - 3, d_hi = d_true + 3;
  const int first_complete = static_cast<int>(std::ceil(d_hi)) + 1 + pr;  // u - r reaches the range's top
  double d;
  for (int v = 40; v < 200; v += 20) {
    for (int u = pr + 1; u < first_complete; ++u) EXPECT_FALSE(m.match(u, v, &d, nullptr, d_lo, d_hi, true)) << u;
    for (int u = first_complete; u < first_complete + 40; u += 5) {
      ASSERT_TRUE(m.match(u, v, &d, nullptr, d_lo, d_hi, true)) << u << "," << v;
      EXPECT_NEAR(d, d_true, 0.2);  // one window: a tenth of a pixel and its spread
    }
  }
  // A region entirely in that band gets no plane; one beside it gets the wall's.
  const PlaneSearch complete{false, true};
  cv::Mat band(240, 320, CV_8UC1, cv::Scalar(0));
  band.colRange(0, 20).setTo(255);
  EXPECT_FALSE(m.fitPlane(band, {}, complete).valid);
  cv::Mat beside(240, 320, CV_8UC1, cv::Scalar(0));
  beside.colRange(120, 180).setTo(255);
  const DisparityPlane p = m.fitPlane(beside, {}, complete);
  ASSERT_TRUE(p.valid);
  EXPECT_NEAR(p.at(150, 120), d_true, 0.15);
}

TEST(Stereo, PlaneOfASlantedWallAndThePointOfAPixel) {
  const StereoCamera cam = camera320();
  const cv::Mat tex = texture(2400, 1600, 2);
  // A wall turned 50 degrees, 1.2 m ahead on the optical axis.
  const double a = 50 * M_PI / 180;
  const Eigen::Vector3d n(std::sin(a), 0, std::cos(a));
  const double offset = n.z() * 1.2;
  cv::Mat l, r;
  planePair(cam, n, offset, tex, &l, &r);
  StereoMatcher m;
  m.setImages(l, r, cam);
  const cv::Rect roi(40, 40, 240, 160);
  const DisparityPlane p = m.fitPlane(cv::Mat(roi.size(), CV_8UC1, cv::Scalar(255)), roi);
  ASSERT_TRUE(p.valid);
  EXPECT_GT(p.points, 40);
  EXPECT_LT(p.residual, 0.2);
  // The plane's normal (towards the camera) is the wall's.
  EXPECT_GT(p.normal(cam).dot(-n), 0.995);
  for (const auto& [u, v] : {std::pair{80.0, 60.0}, std::pair{160.0, 120.0}, std::pair{250.0, 180.0}}) {
    const StereoPoint sp = m.locate(p, u, v);
    ASSERT_TRUE(sp.valid);
    Eigen::Vector3d truth;
    ASSERT_TRUE(intersectRay(cam, u, v, n, offset, &truth));
    const double err = (sp.position - truth).norm();
    EXPECT_LT(err, 0.01 * truth.norm()) << u << "," << v << ": " << sp.position.transpose() << " vs " << truth.transpose();
    // The covariance covers the error and is a real covariance.
    EXPECT_LT(err, 4 * std::sqrt(sp.covariance.trace()));
    EXPECT_GT(sp.covariance.determinant(), 0);
    // Depth is the least certain direction: along the ray.
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(sp.covariance);
    EXPECT_GT(std::abs(es.eigenvectors().col(2).dot(truth.normalized())), 0.9);
  }
}

TEST(Stereo, AThinStripOfGroundFarAheadIsLocatedWithoutBias) {
  // The ground 3-4 m ahead of eyes 0.53 m high, pitched down 0.2 rad, its texture's contrast
  // fading with distance (as a renderer's mipmaps do): a square window there matches at the
  // disparity of its nearer, sharper rows, and a strip ten rows high gives points that all see
  // the same pixels (with square windows alone: 0.7-1.0 % off here; aligned: under 0.1 %).
  const StereoCamera cam = camera320();
  const double h = 0.534, pitch = 0.2;
  const Eigen::Vector3d up(0, -std::cos(pitch), -std::sin(pitch)), ahead(0, -std::sin(pitch), std::cos(pitch));
  const cv::Mat tex = texture(600, 600, 3);  // 100 texels per m: no finer than the pixels there
  auto paint = [&](double shift_x, cv::Mat* out) {
    cv::Mat mx(cam.height, cam.width, CV_32F), my(cam.height, cam.width, CV_32F), contrast(cam.height, cam.width, CV_32F);
    for (int v = 0; v < cam.height; ++v)
      for (int u = 0; u < cam.width; ++u) {
        const Eigen::Vector3d o(shift_x, 0, 0), r = cam.ray(u, v);
        const double t = (-h - up.dot(o)) / up.dot(r);
        const Eigen::Vector3d x = o + t * r;
        const double d = ahead.dot(x);
        mx.at<float>(v, u) = static_cast<float>(x.x() * 100 + tex.cols / 2.0);
        my.at<float>(v, u) = static_cast<float>(d * 100);
        contrast.at<float>(v, u) = t > 0 ? static_cast<float>(std::exp(-std::max(0.0, d - 1.0) / 1.5)) : 0.0f;
      }
    cv::Mat f;
    cv::remap(tex, f, mx, my, cv::INTER_LINEAR, cv::BORDER_REFLECT);
    f = 128 + (f - 128).mul(contrast);
    f.convertTo(*out, CV_8U);
  };
  cv::Mat l, r;
  paint(0.0, &l);
  paint(cam.baseline, &r);
  StereoMatcher m;
  m.setImages(l, r, cam);
  const cv::Rect strip(110, 102, 100, 10);  // the ground 3.3-3.8 m ahead
  const DisparityPlane p = m.fitPlane(cv::Mat(strip.size(), CV_8UC1, cv::Scalar(255)), strip);
  ASSERT_TRUE(p.valid);
  for (const auto& [u, v] : {std::pair{160.0, 106.0}, std::pair{120.0, 103.0}, std::pair{200.0, 110.0}}) {
    const StereoPoint sp = m.locate(p, u, v);
    ASSERT_TRUE(sp.valid);
    Eigen::Vector3d truth;
    ASSERT_TRUE(intersectRay(cam, u, v, -up, h, &truth));
    EXPECT_LT((sp.position - truth).norm(), 0.003 * truth.norm()) << u << "," << v << ": " << sp.position.transpose()
                                                                   << " vs " << truth.transpose();
  }
}

TEST(Stereo, ARegionsDisparityIsWhereMatchTemplateFindsItsBestMatch) {
  // The fronto-parallel wall at 1.5 m (7.9 px): regionDisparity against OpenCV's normalised
  // correlation of the region's box along its rows (cv::matchTemplate, TM_CCOEFF_NORMED).
  const StereoCamera cam = camera320();
  cv::Mat left, right;
  planePair(cam, Eigen::Vector3d(0, 0, 1), 1.5, texture(1600, 1200, 9), &left, &right);
  StereoMatcher m;
  m.setImages(left, right, cam);
  for (const cv::Rect roi : {cv::Rect(120, 90, 40, 30), cv::Rect(150, 60, 90, 120), cv::Rect(200, 200, 12, 12)}) {
    const int d_max = std::min(static_cast<int>(std::ceil(cam.disparityAt(m.options().min_depth))), roi.x);
    const int d_min = std::max(0, static_cast<int>(std::floor(cam.disparityAt(m.options().max_depth))));
    cv::Mat result;
    cv::matchTemplate(right(cv::Rect(roi.x - d_max, roi.y, roi.width + d_max - d_min, roi.height)), left(roi), result,
                      cv::TM_CCOEFF_NORMED);
    cv::Point best;
    cv::minMaxLoc(result, nullptr, nullptr, nullptr, &best);
    const float s0 = result.at<float>(0, best.x - 1), s1 = result.at<float>(0, best.x), s2 = result.at<float>(0, best.x + 1);
    const double expected = d_max - (best.x + 0.5 * (s0 - s2) / (s0 - 2 * s1 + s2));
    double d;
    ASSERT_TRUE(m.regionDisparity(roi, &d)) << roi;
    EXPECT_NEAR(d, expected, 1e-3) << roi;
    EXPECT_NEAR(d, cam.disparityAt(1.5), 0.1) << roi;
  }
}

TEST(Stereo, FlatRegionGivesNoPlane) {
  const StereoCamera cam = camera320();
  const cv::Mat flat(240, 320, CV_8UC1, cv::Scalar(128));
  StereoMatcher m;
  m.setImages(flat, flat, cam);
  EXPECT_FALSE(m.fitPlane(cv::Mat(240, 320, CV_8UC1, cv::Scalar(255))).valid);
  double d;
  EXPECT_FALSE(m.match(160, 120, &d));
}

TEST(Stereo, TriangulationAndItsUncertainty) {
  const StereoCamera cam = camera320();
  const StereoPoint p = triangulate(cam, cam.cx + 50, cam.cy - 20, cam.disparityAt(2.0), 0.5, 0.1);
  ASSERT_TRUE(p.valid);
  EXPECT_NEAR(p.position.z(), 2.0, 1e-12);
  EXPECT_NEAR(p.position.x(), 50 * 2.0 / cam.fx, 1e-12);
  EXPECT_NEAR(p.position.y(), -20 * 2.0 / cam.fy, 1e-12);
  // sigma_Z = Z^2 sigma_d / (fx b)
  EXPECT_NEAR(std::sqrt(p.covariance(2, 2)), 4.0 * 0.1 / (cam.fx * cam.baseline), 1e-9);
  EXPECT_FALSE(triangulate(cam, 10, 10, 0.0, 0.5, 0.1).valid);
  Eigen::Vector3d x;
  EXPECT_TRUE(intersectRay(cam, cam.cx, cam.cy, Eigen::Vector3d(0, 0, 1), 3.0, &x));
  EXPECT_NEAR(x.z(), 3.0, 1e-12);
  EXPECT_FALSE(intersectRay(cam, cam.cx, cam.cy, Eigen::Vector3d(0, 0, 1), -3.0, &x));  // behind
}

}  // namespace
}  // namespace landmark_anchoring
