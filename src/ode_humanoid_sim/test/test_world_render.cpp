// The city as the cameras see it: every landmark's identifying facade appears in the image
// exactly where the projection of its 3-D corners says, showing its own texture.
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "ode_humanoid_sim/renderer.h"
#include "ode_humanoid_sim/world_model.h"

namespace ode_humanoid_sim {
namespace {

// Normalised cross-correlation of two equally sized grey images.
double correlation(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat result;
  cv::matchTemplate(a, b, result, cv::TM_CCOEFF_NORMED);
  return result.at<float>(0, 0);
}

TEST(WorldRender, EveryFacadeIsWhereItsCornersProject) {
  const WorldModel world = WorldModel::fromSdfFile(CITY_WORLD);
  const PinholeCamera camera = PinholeCamera::fromHorizontalFov(320, 240, 60 * M_PI / 180);
  Renderer renderer(camera.width, camera.height);
  renderer.setScene(world.scene());
  int checked = 0;
  for (const Landmark& l : world.landmarks()) {
    if (!l.has_facade || l.facade_texture.empty()) continue;
    // A viewer facing the facade squarely from far enough to see all of it. A lot lying on
    // the ground (Parking) shows its top face, texture north up; a wall its outward face,
    // texture upright.
    const SceneBox* box = nullptr;
    for (const SceneBox& b : world.scene().boxes)
      if (b.name == l.facade_visual) box = &b;
    ASSERT_NE(box, nullptr) << l.name;
    const bool flat = box->size.z() < 0.01;
    const Eigen::Vector3d n = flat ? Eigen::Vector3d(box->pose.linear().col(2)) : l.facade_normal;
    const Eigen::Vector3d up = flat ? Eigen::Vector3d(box->pose.linear().col(1)) : Eigen::Vector3d::UnitZ();
    const Eigen::Vector2d size = flat ? Eigen::Vector2d(box->size.x(), box->size.y()) : l.facade_size;
    const Eigen::Vector3d centre = flat ? Eigen::Vector3d(box->pose * Eigen::Vector3d(0, 0, box->size.z() / 2))
                                        : l.facade_centre;
    const Eigen::Vector3d right = up.cross(n);
    const double distance = 0.6 * std::max(size.x(), size.y() * 4.0 / 3.0) / std::tan(M_PI / 6) + 0.05;
    Eigen::Isometry3d eye = Eigen::Isometry3d::Identity();
    eye.linear().col(0) = right;
    eye.linear().col(1) = -up;
    eye.linear().col(2) = -n;
    eye.translation() = centre + distance * n;
    cv::Mat rgb(camera.height, camera.width, CV_8UC3);
    renderer.render(eye, camera, rgb.data);

    // The facade's corners, projected: top-left, top-right, bottom-right, bottom-left.
    const double w = size.x() / 2, h = size.y() / 2;
    std::vector<cv::Point2f> corners;
    for (const auto& [a, b] : {std::pair{-w, h}, std::pair{w, h}, std::pair{w, -h}, std::pair{-w, -h}}) {
      const Eigen::Vector2d uv = camera.project(eye.inverse() * (centre + a * right + b * up));
      corners.emplace_back(static_cast<float>(uv.x()), static_cast<float>(uv.y()));
    }
    // Unwarp what is inside them to the texture's size and compare with the texture.
    cv::Mat texture = cv::imread(l.facade_texture, cv::IMREAD_GRAYSCALE);
    ASSERT_FALSE(texture.empty()) << l.facade_texture;
    const float tw = static_cast<float>(texture.cols), th = static_cast<float>(texture.rows);
    // Pixel centres: the texture's corners are at -0.5 and size - 0.5.
    const std::vector<cv::Point2f> target = {{-0.5f, -0.5f}, {tw - 0.5f, -0.5f}, {tw - 0.5f, th - 0.5f}, {-0.5f, th - 0.5f}};
    cv::Mat gray, unwarped;
    cv::cvtColor(rgb, gray, cv::COLOR_RGB2GRAY);
    cv::warpPerspective(gray, unwarped, cv::getPerspectiveTransform(corners, target), texture.size());
    const double ncc = correlation(unwarped, texture);
    EXPECT_GT(ncc, 0.8) << l.name << ": the facade is not where its corners project (NCC " << ncc << ")";
    // Shifted by a tenth of the facade, the match must get clearly worse: the test can fail.
    std::vector<cv::Point2f> shifted = corners;
    for (cv::Point2f& c : shifted) c.x += 0.1f * (corners[1].x - corners[0].x);
    cv::warpPerspective(gray, unwarped, cv::getPerspectiveTransform(shifted, target), texture.size());
    EXPECT_LT(correlation(unwarped, texture), ncc - 0.1) << l.name;
    ++checked;
  }
  EXPECT_EQ(checked, 8);  // the definite landmarks of CITY.md
}

}  // namespace
}  // namespace ode_humanoid_sim
