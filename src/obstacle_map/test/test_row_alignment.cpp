// Online row alignment: a synthetic pair with a known turn of the right camera, and the simulator's rendering
// of a street with the right camera pitched or rolled by a milliradian (what sim_node's
// ~stereo_rotation_error draws): the fitted misalignment is the camera's, and after alignment
// SGBM's points above the flat road are fewer than half the misaligned rig's.
#include <gtest/gtest.h>

#include <cmath>

#include <opencv2/imgproc.hpp>

#include "city_views.h"
#include "obstacle_map/row_alignment.h"
#include "obstacle_map/stereo_points.h"

namespace la = landmark_anchoring;
namespace om = obstacle_map;

namespace {

cv::Mat grey(const cv::Mat& rgb) {
  cv::Mat g;
  cv::cvtColor(rgb, g, cv::COLOR_RGB2GRAY);
  return g;
}

// What a right camera turned by `turn` off the left one's orientation, 12 px of disparity
// aside, sees of a textured scene: right pixel u' shows left pixel K turn K^-1 u' + (12, 0).
cv::Mat turnedView(const cv::Mat& left, const ril_common::StereoCamera& c, const Eigen::Matrix3d& turn) {
  const Eigen::Matrix3d k = (Eigen::Matrix3d() << c.fx, 0, c.cx, 0, c.fy, c.cy, 0, 0, 1).finished();
  const Eigen::Matrix3d shift = (Eigen::Matrix3d() << 1, 0, 12, 0, 1, 0, 0, 0, 1).finished();
  const Eigen::Matrix3d m = shift * k * turn * k.inverse();
  cv::Matx33d to_left;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) to_left(i, j) = m(i, j);
  cv::Mat right;
  // Bilinear: OpenCV's bicubic warp moves a tenth of a pixel by up to a third more.
  cv::warpPerspective(left, right, to_left, left.size(), cv::INTER_LINEAR | cv::WARP_INVERSE_MAP, cv::BORDER_REFLECT);
  return right;
}

ril_common::StereoCamera camera320() {
  ril_common::StereoCamera c;
  c.width = 320, c.height = 240, c.fx = c.fy = 160.0 / std::tan(M_PI / 6), c.cx = 159.5, c.cy = 119.5, c.baseline = 0.07;
  return c;
}

// Views along the street y = 0 from the robot's eye height, pitched down as its head is.
std::vector<Eigen::Isometry3d> streetViews() {
  std::vector<Eigen::Isometry3d> views;
  for (double x : {0.4, 0.8, 1.2})
    for (double yaw : {0.0, 0.3, -0.3}) views.push_back(la::testing::heading(x, 0.0, yaw, 0.25));
  return views;
}

// SGBM's points 5-70 cm above the road (|y| < 0.3 m, within 3 m of the eyes): the street has
// nothing standing on it there.
size_t pointsAboveTheRoad(la::testing::CityCamera* camera, bool align) {
  const om::StereoPoints stereo;
  om::RowAlignmentOptions every_view;
  every_view.every = 1;  // nine views, each measured
  om::RowAlignment rows(every_view);
  size_t above = 0;
  for (const Eigen::Isometry3d& pose : streetViews()) {
    const la::StereoFrame f = camera->shoot(pose);
    const cv::Mat l = grey(f.left), r = grey(f.right);
    if (align) rows.observe(l, r, f.camera);
    const cv::Mat d = stereo.disparity(l, align ? rows.align(r, f.camera) : r);
    const Eigen::Vector3d o = pose.translation();
    for (const octomap::point3d& p : stereo.points(d, f.camera, pose))
      above += std::abs(p.y()) < 0.3 && p.z() > 0.05 && p.z() < 0.7 && (p - octomap::point3d(o.x(), o.y(), o.z())).norm() < 3.0;
  }
  return above;
}

// A blurred random texture (grey, 320 x 240): corners everywhere.
cv::Mat texture(uint64_t seed) {
  cv::Mat noise(240, 320, CV_32F), out;
  cv::RNG(seed).fill(noise, cv::RNG::UNIFORM, 0, 255);
  cv::GaussianBlur(noise, noise, cv::Size(0, 0), 1.5);
  cv::normalize(noise, noise, 20, 235, cv::NORM_MINMAX);
  noise.convertTo(out, CV_8U);
  return out;
}

Eigen::Isometry3d turned(const Eigen::Vector3d& axis, double angle) {
  Eigen::Isometry3d e = Eigen::Isometry3d::Identity();
  e.linear() = Eigen::AngleAxisd(angle, axis).toRotationMatrix();
  return e;
}

}  // namespace

TEST(RowAlignment, ASyntheticPairsTurnIsMeasuredAndUndone) {
  const cv::Mat left = texture(4);
  const ril_common::StereoCamera cam = camera320();
  for (const auto& [pitch, roll] : {std::pair{2e-3, 0.0}, {0.0, -1.5e-3}, {-1e-3, 1e-3}, {0.0, 0.0}}) {
    const Eigen::Matrix3d turn =
        (Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitX()) * Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitZ())).toRotationMatrix();
    const cv::Mat right = turnedView(left, cam, turn);
    om::RowAlignment rows;
    const om::RowMisalignment m = rows.observe(left, right, cam);
    ASSERT_GE(m.tracks, 100) << pitch << " " << roll;
    EXPECT_NEAR(m.pitch, pitch, 1e-4) << roll;
    EXPECT_NEAR(m.roll, roll, 1e-4) << pitch;
    // Turned back, the right image's rows are the left's.
    const om::RowMisalignment after = om::RowAlignment().measure(left, rows.align(right, cam), cam);
    EXPECT_NEAR(after.pitch, 0.0, 1e-4);
    EXPECT_NEAR(after.roll, 0.0, 1e-4);
    if (pitch == 0 && roll == 0) {
      EXPECT_FALSE(rows.aligns(cam));
      EXPECT_EQ(cv::norm(rows.align(right, cam), right, cv::NORM_INF), 0.0) << "aligned: as it came";
    } else {
      EXPECT_TRUE(rows.aligns(cam));
    }
  }
  const cv::Mat flat(240, 320, CV_8UC1, cv::Scalar(90));
  EXPECT_EQ(om::RowAlignment().measure(flat, flat, cam).tracks, 0) << "nothing to track, nothing fitted";
  EXPECT_THROW(om::RowAlignment().measure(flat, cv::Mat(240, 320, CV_8UC3), cam), std::invalid_argument);
  om::RowAlignmentOptions bad;
  bad.window = 0;
  EXPECT_THROW(om::RowAlignment{bad}, std::invalid_argument);
  bad = om::RowAlignmentOptions{};
  bad.every = 0;
  EXPECT_THROW(om::RowAlignment{bad}, std::invalid_argument);
}

TEST(RowAlignment, EveryNthPairIsMeasured) {
  const cv::Mat left = texture(7);
  const ril_common::StereoCamera cam = camera320();
  const auto pitched = [&](double pitch) {
    return turnedView(left, cam, Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitX()).toRotationMatrix());
  };
  om::RowAlignmentOptions o;
  o.every = 3;
  o.window = 1;  // the estimate is the last fit
  om::RowAlignment rows(o);
  EXPECT_NEAR(rows.observe(left, pitched(2e-3), cam).pitch, 2e-3, 1e-4) << "the first pair is measured";
  EXPECT_NEAR(rows.observe(left, pitched(-1e-3), cam).pitch, 2e-3, 1e-4) << "the second is not";
  EXPECT_NEAR(rows.observe(left, pitched(-1e-3), cam).pitch, 2e-3, 1e-4) << "nor the third";
  EXPECT_NEAR(rows.observe(left, pitched(-1e-3), cam).pitch, -1e-3, 1e-4) << "the fourth is";
}

TEST(RowAlignment, ThePitchAndRollOfTheRightCameraOnTheCity) {
  la::testing::CityCamera camera;
  ode_humanoid_sim::ImageEffectOptions noise;
  noise.pixel_noise = 2.0;
  camera.setEffects(noise, 1);
  const double theta = 1e-3;
  const Eigen::Isometry3d view = streetViews().front();
  camera.setRightError(turned(Eigen::Vector3d::UnitX(), theta));
  la::StereoFrame f = camera.shoot(view);
  om::RowMisalignment m = om::RowAlignment().measure(grey(f.left), grey(f.right), f.camera);
  ASSERT_GE(m.tracks, 30);
  EXPECT_NEAR(m.pitch, theta, 2e-4);
  EXPECT_NEAR(m.roll, 0.0, 2e-4);
  camera.setRightError(turned(Eigen::Vector3d::UnitZ(), theta));
  f = camera.shoot(view);
  m = om::RowAlignment().measure(grey(f.left), grey(f.right), f.camera);
  ASSERT_GE(m.tracks, 30);
  EXPECT_NEAR(m.pitch, 0.0, 2e-4);
  EXPECT_NEAR(m.roll, theta, 2e-4);
}

TEST(RowAlignment, AlignedAPitchedRigsStreetIsFlatAgain) {
  la::testing::CityCamera camera;
  ode_humanoid_sim::ImageEffectOptions noise;
  noise.pixel_noise = 2.0;
  camera.setEffects(noise, 1);
  const size_t calibrated = pointsAboveTheRoad(&camera, false);
  camera.setRightError(turned(Eigen::Vector3d::UnitX(), 1e-3));
  const size_t pitched = pointsAboveTheRoad(&camera, false), aligned = pointsAboveTheRoad(&camera, true);
  std::printf("points above the road: calibrated %zu, pitched 1e-3 rad %zu, aligned %zu\n", calibrated, pitched, aligned);
  // Measured: 1705, 7741, 2891 (the rest: the right image resampled, its noise smoothed).
  EXPECT_GT(pitched, 3 * calibrated) << "the pitch's phantom points (the reason for aligning)";
  EXPECT_LT(aligned, pitched / 2);
  EXPECT_LT(aligned, 5 * calibrated / 2);
}
