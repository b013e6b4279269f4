// Offscreen renderer: the images obey the pinhole model of camera_info, stereo pairs give the
// right depth, Lambert lighting, upright textures, determinism. Every expectation comes from
// geometry or the formulas of renderer.h, not from earlier renders.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "ode_humanoid_sim/renderer.h"
#include "srgb_expected.h"

namespace ode_humanoid_sim {
namespace {

namespace fs = std::filesystem;

// A temporary directory for the textures and images of this test program (removed at exit
// unless RENDER_TEST_KEEP is set).
class TempDir : public ::testing::Environment {
 public:
  static const fs::path& path() { return path_; }
  void SetUp() override {
    std::string tmpl = (fs::temp_directory_path() / "render_test_XXXXXX").string();
    ASSERT_NE(mkdtemp(tmpl.data()), nullptr);
    path_ = tmpl;
  }
  void TearDown() override {
    if (getenv("RENDER_TEST_KEEP"))
      std::printf("render_test: images kept in %s\n", path_.c_str());
    else
      fs::remove_all(path_);
  }

 private:
  static fs::path path_;
};
fs::path TempDir::path_;
const auto* const kTempDir = ::testing::AddGlobalTestEnvironment(new TempDir);

std::string save(const cv::Mat& bgr, const std::string& name) {
  const std::string p = (TempDir::path() / name).string();
  EXPECT_TRUE(cv::imwrite(p, bgr)) << p;
  return p;
}

// An RGB8 image as the renderer writes it.
struct Image {
  int width, height;
  std::vector<uint8_t> rgb;
  Image(int w, int h) : width(w), height(h), rgb(static_cast<std::size_t>(w) * h * 3) {}
  const uint8_t* at(int col, int row) const { return &rgb[(static_cast<std::size_t>(row) * width + col) * 3]; }
  cv::Mat bgr() const {
    cv::Mat m;
    cv::cvtColor(cv::Mat(height, width, CV_8UC3, const_cast<uint8_t*>(rgb.data())), m, cv::COLOR_RGB2BGR);
    return m;
  }
  cv::Mat grey() const {
    cv::Mat m;
    cv::cvtColor(cv::Mat(height, width, CV_8UC3, const_cast<uint8_t*>(rgb.data())), m, cv::COLOR_RGB2GRAY);
    return m;
  }
};

Image render(Renderer& r, const Eigen::Isometry3d& pose, const PinholeCamera& cam) {
  Image img(cam.width, cam.height);
  r.render(pose, cam, img.rgb.data());
  return img;
}

// The optical frame (z forward, x right, y down) of a camera at `eye` looking along
// `forward`, with world `up` pointing up in the image.
Eigen::Isometry3d opticalPose(const Eigen::Vector3d& eye, const Eigen::Vector3d& forward,
                              const Eigen::Vector3d& up = Eigen::Vector3d::UnitZ()) {
  const Eigen::Vector3d z = forward.normalized();
  const Eigen::Vector3d x = z.cross(up).normalized();
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear().col(0) = x;
  t.linear().col(1) = y;
  t.linear().col(2) = z;
  t.translation() = eye;
  return t;
}

using testing::linearOf;
using testing::srgb;

// A scene lit by a uniform ambient light of 1 only, so that a box shows its colour as is.
Scene flatLitScene(const Eigen::Vector3f& sky = Eigen::Vector3f::Zero()) {
  Scene s;
  s.ambient = Eigen::Vector3f::Ones();
  s.sun_color = Eigen::Vector3f::Zero();
  s.sky_color = sky;
  return s;
}

// ---------------------------------------------------------------------------------------
// Camera model

TEST(PinholeCamera, FromHorizontalFovCentresThePrincipalPoint) {
  const PinholeCamera c = PinholeCamera::fromHorizontalFov(320, 240, M_PI / 3);
  EXPECT_NEAR(c.fx, 160.0 / std::tan(M_PI / 6), 1e-9);
  EXPECT_DOUBLE_EQ(c.fy, c.fx);
  EXPECT_DOUBLE_EQ(c.cx, 159.5);
  EXPECT_DOUBLE_EQ(c.cy, 119.5);
  // The left edge of column 0 and the right edge of the last column are hfov apart.
  EXPECT_NEAR(std::atan((c.width - 0.5 - c.cx) / c.fx) - std::atan((-0.5 - c.cx) / c.fx), M_PI / 3, 1e-12);
  EXPECT_THROW(PinholeCamera::fromHorizontalFov(0, 240, 1.0), std::invalid_argument);
}

// A camera at an arbitrary pose with an off-centre principal point and fx != fy.
PinholeCamera oddCamera() {
  PinholeCamera c;
  c.width = 320;
  c.height = 240;
  c.fx = 301.7;
  c.fy = 288.2;
  c.cx = 171.3;
  c.cy = 112.6;
  return c;
}
Eigen::Isometry3d oddPose() {
  return opticalPose({1.0, 2.0, 0.5}, {std::cos(0.5), std::sin(0.5), -0.15});
}

// (a) A small bright box appears where u = fx X/Z + cx, v = fy Y/Z + cy puts it.
TEST(Renderer, SmallBoxAppearsAtItsPinholeProjection) {
  const PinholeCamera cam = oddCamera();
  const Eigen::Isometry3d pose = oddPose();
  Renderer r(cam.width, cam.height);
  const double side = 0.03, thin = 0.002;
  const std::vector<Eigen::Vector3d> in_optical = {
      {0.0, 0.0, 1.0}, {0.3, -0.2, 1.5}, {-0.5, 0.3, 2.0}, {0.4, 0.35, 1.3}, {-0.9, -0.6, 2.5}};
  for (const Eigen::Vector3d& p : in_optical) {
    Scene scene = flatLitScene();
    SceneBox box;
    box.name = "dot";
    box.pose = pose * Eigen::Translation3d(p);  // axes along the optical frame's
    box.size = {side, side, thin};
    box.color = Eigen::Vector3f::Ones();
    scene.boxes.push_back(box);
    r.setScene(scene);
    const Image img = render(r, pose, cam);
    double sum = 0, su = 0, sv = 0;
    for (int row = 0; row < img.height; ++row)
      for (int col = 0; col < img.width; ++col)
        if (img.at(col, row)[0] > 128) sum += 1, su += col, sv += row;
    ASSERT_GT(sum, 4) << "box at " << p.transpose() << " not seen";
    const Eigen::Vector2d expected = cam.project(p - Eigen::Vector3d(0, 0, thin / 2));  // front face
    EXPECT_NEAR(su / sum, expected.x(), 1.0) << "box at " << p.transpose();
    EXPECT_NEAR(sv / sum, expected.y(), 1.0) << "box at " << p.transpose();
  }
}

// (a) Stricter: the edges of a fronto-parallel plate fall between pixel centres exactly as
// OpenCV's model says (pixel (i, j) shows the point that projects to (i, j)): this catches
// any half-pixel offset between GL's and OpenCV's conventions.
TEST(Renderer, PlateEdgesFallBetweenTheRightPixelCentres) {
  const PinholeCamera cam = oddCamera();
  const Eigen::Isometry3d pose = oddPose();
  const double z = 2.0;
  const double u0 = 100.25, u1 = 200.75, v0 = 50.75, v1 = 150.25;  // away from ties
  const Eigen::Vector3d a((u0 - cam.cx) * z / cam.fx, (v0 - cam.cy) * z / cam.fy, z);
  const Eigen::Vector3d b((u1 - cam.cx) * z / cam.fx, (v1 - cam.cy) * z / cam.fy, z);
  Scene scene = flatLitScene();
  SceneBox plate;
  plate.name = "plate";
  const double thin = 0.01;
  plate.pose = pose * Eigen::Translation3d(0.5 * (a + b) + Eigen::Vector3d(0, 0, thin / 2));
  plate.size = {b.x() - a.x(), b.y() - a.y(), thin};
  plate.color = Eigen::Vector3f::Ones();
  scene.boxes.push_back(plate);
  Renderer r(cam.width, cam.height);
  r.setScene(scene);
  const Image img = render(r, pose, cam);
  for (int row = 0; row < img.height; ++row) {
    for (int col = 0; col < img.width; ++col) {
      const bool inside = col > u0 && col < u1 && row > v0 && row < v1;
      ASSERT_EQ(img.at(col, row)[0] > 128, inside) << "pixel column " << col << ", row " << row;
    }
  }
}

// ---------------------------------------------------------------------------------------
// (b) Stereo: depth from OpenCV's SGBM on the rendered pair, with the camera_info P of the
// right camera, is the true distance.

TEST(Renderer, StereoPairGivesTheTrueDepthOfARandomDotPlate) {
  // A random-dot texture: 32 x 32 random grey cells of 4 x 4 texels, slightly blurred (at
  // every distance below a cell covers about 7 pixels).
  std::mt19937 rng(42);
  std::uniform_int_distribution<int> grey(0, 255);
  cv::Mat cells(32, 32, CV_8UC1);
  for (int i = 0; i < cells.rows; ++i)
    for (int j = 0; j < cells.cols; ++j) cells.at<uint8_t>(i, j) = static_cast<uint8_t>(grey(rng));
  cv::Mat dots;
  cv::resize(cells, dots, cv::Size(128, 128), 0, 0, cv::INTER_NEAREST);
  cv::GaussianBlur(dots, dots, cv::Size(0, 0), 1.0);
  const std::string texture = save(dots, "random_dots.png");

  const PinholeCamera cam = PinholeCamera::fromHorizontalFov(320, 240, 60.0 * M_PI / 180.0);
  const double baseline = 0.07;
  // The left camera at 0.45 m above the origin looking along world +x; the right camera's
  // optical frame is `baseline` along the left's x axis (so P = [fx 0 cx -fx b; ...]).
  const Eigen::Isometry3d left = opticalPose({0, 0, 0.45}, Eigen::Vector3d::UnitX());
  const Eigen::Isometry3d right = left * Eigen::Translation3d(baseline, 0, 0);

  // 0.5 m gives d = fx b / Z ~ 39 px: 64 disparities. Light smoothing penalties: with the
  // usual 8 and 32 * block^2 SGBM's sub-pixel disparities lock onto whole pixels (measured:
  // about 0.3 px off at 3 to 4 m, the same on images shifted with cv::warpAffine, so a matter of
  // the matcher, not of the images).
  const int num_disparities = 64, block = 5;
  cv::Ptr<cv::StereoSGBM> sgbm = cv::StereoSGBM::create(0, num_disparities, block, 8, 32, 1, 0, 10, 0,
                                                        0, cv::StereoSGBM::MODE_SGBM);
  Renderer r(cam.width, cam.height);
  for (double distance : {0.5, 1.0, 2.0, 4.0}) {
    Scene scene;
    SceneBox plate;
    plate.name = "plate";
    const double thin = 0.02;
    // Fronto-parallel, its front face `distance` ahead of the left camera, covering about
    // the same part of the image at every distance.
    plate.pose = left * Eigen::Translation3d(0.0, 0.0, distance + thin / 2);
    plate.size = {0.8 * distance, 0.6 * distance, thin};
    plate.texture = texture;
    scene.boxes.push_back(plate);
    r.setScene(scene);
    const Image l = render(r, left, cam), rr = render(r, right, cam);
    const std::string tag = std::to_string(static_cast<int>(distance * 1000)) + "mm";
    save(l.bgr(), "stereo_left_" + tag + ".png");
    save(rr.bgr(), "stereo_right_" + tag + ".png");
    cv::Mat disparity16;
    sgbm->compute(l.grey(), rr.grey(), disparity16);
    // The central 31 x 31 pixels of the left image.
    std::vector<double> d;
    const int cu = static_cast<int>(std::lround(cam.cx)), cv_ = static_cast<int>(std::lround(cam.cy));
    for (int row = cv_ - 15; row <= cv_ + 15; ++row)
      for (int col = cu - 15; col <= cu + 15; ++col) {
        const int16_t v = disparity16.at<int16_t>(row, col);
        if (v > 0) d.push_back(v / 16.0);
      }
    ASSERT_GT(d.size(), 31u * 31u / 2) << "few valid disparities at " << distance << " m";
    // The mean of the middle half (SGBM's own output is quantised to 1/16 px).
    std::sort(d.begin(), d.end());
    double sum = 0;
    for (std::size_t i = d.size() / 4; i < d.size() - d.size() / 4; ++i) sum += d[i];
    const double disparity = sum / (d.size() - 2 * (d.size() / 4));
    const double depth = cam.fx * baseline / disparity;
    const double error = (depth - distance) / distance;
    std::printf("stereo: true %.2f m, SGBM %.4f m, error %+.2f %%\n", distance, depth, 100 * error);
    EXPECT_LT(std::abs(error), 0.03) << "at " << distance << " m: " << depth << " m";
  }
}

// ---------------------------------------------------------------------------------------
// (c) Lighting: Lambert with ambient, textures modulated by the light, sky as background.

TEST(Renderer, FaceTowardsTheSunIsBrighterThanFaceAwayAndBothFollowLambert) {
  Scene scene;  // default lighting: sun from +x, +y, above
  const Eigen::Vector3d to_sun = -scene.sun_direction.normalized();
  SceneBox cube;
  cube.name = "cube";
  cube.size = {1, 1, 1};
  cube.color = {0.5f, 0.5f, 0.5f};
  cube.pose.translation() = Eigen::Vector3d(0, 0, 0.5);
  scene.boxes.push_back(cube);
  SceneBox textured = cube;  // the same, textured with a uniform sRGB grey of 128
  textured.name = "textured";
  textured.pose.translation() = Eigen::Vector3d(0, 10, 0.5);
  textured.texture = save(cv::Mat(8, 8, CV_8UC3, cv::Scalar(128, 128, 128)), "grey128.png");
  scene.boxes.push_back(textured);

  const PinholeCamera cam = PinholeCamera::fromHorizontalFov(160, 120, 1.0);
  Renderer r(cam.width, cam.height);
  r.setScene(scene);
  const auto centre = [&](const Eigen::Vector3d& eye, const Eigen::Vector3d& target) {
    const Image img = render(r, opticalPose(eye, target - eye), cam);
    return static_cast<double>(img.at(cam.width / 2, cam.height / 2)[1]);
  };
  const Eigen::Vector3d c(0, 0, 0.5);
  const double towards = centre(c + Eigen::Vector3d(3, 0, 0), c);   // +x face, lit
  const double away = centre(c + Eigen::Vector3d(-3, 0, 0), c);     // -x face, ambient only
  EXPECT_GT(towards, away + 20);
  const double ambient = scene.ambient.y(), sun = scene.sun_color.y();
  EXPECT_NEAR(towards, srgb(0.5 * (ambient + sun * to_sun.x())), 1.5);
  EXPECT_NEAR(away, srgb(0.5 * ambient), 1.5);
  // The top face, seen from above.
  const double top = centre(c + Eigen::Vector3d(0.01, 0, 3), c);
  EXPECT_NEAR(top, srgb(0.5 * (ambient + sun * to_sun.z())), 1.5);
  EXPECT_GT(top, towards);

  // Texture times light.
  const Eigen::Vector3d t(0, 10, 0.5);
  const double tex = linearOf(128);
  EXPECT_NEAR(centre(t + Eigen::Vector3d(3, 0, 0), t), srgb(tex * (ambient + sun * to_sun.x())), 1.5);
  EXPECT_NEAR(centre(t + Eigen::Vector3d(-3, 0, 0), t), srgb(tex * ambient), 1.5);

  // Nothing in view: the sky colour.
  const Image sky = render(r, opticalPose({0, 0, 5}, {1, 0, 0.3}), cam);
  for (int ch = 0; ch < 3; ++ch) EXPECT_NEAR(sky.at(10, 10)[ch], srgb(scene.sky_color(ch)), 1.0);
}

// ---------------------------------------------------------------------------------------
// (d) Texture orientation

// An asymmetric texture: quadrants red (top left), green (top right), blue (bottom left),
// white (bottom right), and a black letter F in the red quadrant.
std::string quadrantTexture() {
  cv::Mat t(64, 64, CV_8UC3);
  t(cv::Rect(0, 0, 32, 32)).setTo(cv::Scalar(0, 0, 255));
  t(cv::Rect(32, 0, 32, 32)).setTo(cv::Scalar(0, 255, 0));
  t(cv::Rect(0, 32, 32, 32)).setTo(cv::Scalar(255, 0, 0));
  t(cv::Rect(32, 32, 32, 32)).setTo(cv::Scalar(255, 255, 255));
  cv::putText(t, "F", cv::Point(8, 26), cv::FONT_HERSHEY_SIMPLEX, 0.8, cv::Scalar(0, 0, 0), 2);
  return save(t, "quadrants.png");
}

enum class Quadrant { kRed, kGreen, kBlue, kWhite, kOther };
Quadrant classify(const uint8_t* rgb) {
  const bool r = rgb[0] > 128, g = rgb[1] > 128, b = rgb[2] > 128;
  if (r && !g && !b) return Quadrant::kRed;
  if (!r && g && !b) return Quadrant::kGreen;
  if (!r && !g && b) return Quadrant::kBlue;
  if (r && g && b) return Quadrant::kWhite;
  return Quadrant::kOther;
}

// The pixel showing a world point (which must be in view).
const uint8_t* pixelOf(const Image& img, const PinholeCamera& cam, const Eigen::Isometry3d& pose,
                       const Eigen::Vector3d& world) {
  const Eigen::Vector2d uv = cam.project(pose.inverse() * world);
  const int col = static_cast<int>(std::lround(uv.x())), row = static_cast<int>(std::lround(uv.y()));
  EXPECT_TRUE(col >= 0 && col < img.width && row >= 0 && row < img.height);
  return img.at(std::clamp(col, 0, img.width - 1), std::clamp(row, 0, img.height - 1));
}

TEST(Renderer, TexturesOnFacadesAreUprightAndNotMirrored) {
  const std::string texture = quadrantTexture();
  Scene scene = flatLitScene();
  SceneBox building;
  building.name = "building";
  building.size = {2.0, 1.5, 1.2};
  building.pose = Eigen::Translation3d(3, -1, 0.6) * Eigen::AngleAxisd(0.6, Eigen::Vector3d::UnitZ());
  building.texture = texture;
  scene.boxes.push_back(building);
  const PinholeCamera cam = PinholeCamera::fromHorizontalFov(320, 240, 70.0 * M_PI / 180.0);
  Renderer r(cam.width, cam.height);
  r.setScene(scene);
  const Eigen::Matrix3d axes = building.pose.linear();
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  // The four facades, each seen from the street in front of it, upright.
  for (int k = 0; k < 2; ++k) {
    for (double sign : {1.0, -1.0}) {
      const Eigen::Vector3d normal = sign * axes.col(k);
      const double depth_half = 0.5 * building.size(k), width = building.size(1 - k),
                   height = building.size.z();
      const Eigen::Vector3d face = building.pose.translation() + depth_half * normal;
      const Eigen::Isometry3d pose = opticalPose(face + 2.5 * normal, -normal);
      const Eigen::Vector3d viewer_right = pose.linear().col(0);
      const Image img = render(r, pose, cam);
      save(img.bgr(), "facade_" + std::to_string(k) + (sign > 0 ? "p" : "m") + ".png");
      const auto at = [&](double right, double upward) {
        return classify(pixelOf(img, cam, pose, face + right * width * viewer_right + upward * height * up));
      };
      const std::string which = "facade along box axis " + std::to_string(k) + (sign > 0 ? "+" : "-");
      EXPECT_EQ(at(-0.1, 0.25), Quadrant::kRed) << which << ": top left";  // right of the F
      EXPECT_EQ(at(0.25, 0.25), Quadrant::kGreen) << which << ": top right";
      EXPECT_EQ(at(-0.25, -0.25), Quadrant::kBlue) << which << ": bottom left";
      EXPECT_EQ(at(0.25, -0.25), Quadrant::kWhite) << which << ": bottom right";
    }
  }
}

// The letter F itself: its vertical stroke is on the left, its arms point right, the top
// arm is at the top. Seen on a facade facing the camera, compared with the texture file.
TEST(Renderer, LetterOnAFacadeReadsLikeTheTextureFile) {
  const std::string texture = quadrantTexture();
  Scene scene = flatLitScene();
  SceneBox wall;
  wall.name = "wall";
  wall.size = {0.1, 1.0, 1.0};  // facade facing -x (towards the camera) is 1 m x 1 m
  wall.pose.translation() = Eigen::Vector3d(2.05, 0, 0.5);
  wall.texture = texture;
  scene.boxes.push_back(wall);
  PinholeCamera cam = PinholeCamera::fromHorizontalFov(256, 256, 2 * std::atan(0.5 / 2.0));
  // At 2 m, the 1 m facade fills the image exactly: column i shows texture column i / 4.
  Renderer r(cam.width, cam.height);
  r.setScene(scene);
  const Image img = render(r, opticalPose({0, 0, 0.5}, Eigen::Vector3d::UnitX()), cam);
  save(img.bgr(), "letter.png");
  cv::Mat expected = cv::imread(texture, cv::IMREAD_COLOR), shown;
  cv::resize(img.bgr(), shown, expected.size(), 0, 0, cv::INTER_AREA);
  cv::Mat diff;
  cv::absdiff(shown, expected, diff);
  // Mirrored or upside down, most of the image would differ; the filtering of the
  // rendering only touches the edges.
  const double mean = cv::mean(diff)[0] + cv::mean(diff)[1] + cv::mean(diff)[2];
  EXPECT_LT(mean / 3, 12.0);
  cv::Mat flipped;
  cv::flip(expected, flipped, 1);
  cv::absdiff(shown, flipped, diff);
  EXPECT_GT((cv::mean(diff)[0] + cv::mean(diff)[1] + cv::mean(diff)[2]) / 3, 60.0);
}

TEST(Renderer, TiledTextureRepeatsUprightFromTheBottomLeftCorner) {
  const std::string texture = quadrantTexture();
  Scene scene = flatLitScene();
  SceneBox wall;
  wall.name = "wall";
  wall.size = {0.1, 2.0, 1.0};
  wall.pose.translation() = Eigen::Vector3d(3.05, 0, 0.5);  // facade x = 3, facing -x
  wall.texture = texture;
  wall.texture_tile = 0.5;
  scene.boxes.push_back(wall);
  const PinholeCamera cam = PinholeCamera::fromHorizontalFov(320, 240, 70.0 * M_PI / 180.0);
  const Eigen::Isometry3d pose = opticalPose({0.6, 0, 0.5}, Eigen::Vector3d::UnitX());
  Renderer r(cam.width, cam.height);
  r.setScene(scene);
  const Image img = render(r, pose, cam);
  save(img.bgr(), "tiled.png");
  // Seen from -x, the facade's left edge is at y = +1 and its bottom at z = 0; the copies
  // are 0.5 m x 0.5 m.
  for (int copy_r = 0; copy_r < 4; ++copy_r) {
    for (int copy_u = 0; copy_u < 2; ++copy_u) {
      const auto at = [&](double right, double upward) {
        const double y = 1.0 - 0.5 * copy_r - right, z = 0.5 * copy_u + upward;
        return classify(pixelOf(img, cam, pose, {3.0, y, z}));
      };
      const std::string which = "copy " + std::to_string(copy_r) + "," + std::to_string(copy_u);
      EXPECT_EQ(at(0.2, 0.375), Quadrant::kRed) << which;
      EXPECT_EQ(at(0.375, 0.375), Quadrant::kGreen) << which;
      EXPECT_EQ(at(0.125, 0.125), Quadrant::kBlue) << which;
      EXPECT_EQ(at(0.375, 0.125), Quadrant::kWhite) << which;
    }
  }
}

// ---------------------------------------------------------------------------------------
// (e) Determinism, and the renderer's contract

Scene smallCity(const std::string& facade, const std::string& logo) {
  Scene s;
  SceneBox ground;
  ground.name = "ground";
  ground.size = {20, 20, 0.02};
  ground.pose.translation() = Eigen::Vector3d(3, 3, -0.01);
  ground.color = {0.3f, 0.3f, 0.32f};
  s.boxes.push_back(ground);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      SceneBox b;
      b.name = "b" + std::to_string(i) + std::to_string(j);
      b.size = {1.1, 1.1, 0.8 + 0.1 * ((i + j) % 3)};
      b.pose = Eigen::Translation3d(2.0 * i + 1.0, 2.0 * j + 1.0, 0.5 * b.size.z()) *
               Eigen::AngleAxisd(0.1 * i, Eigen::Vector3d::UnitZ());
      b.texture = (i + j) % 2 ? facade : logo;
      b.texture_tile = (i + j) % 2 ? 0.4 : 0.0;
      b.color = {0.8f, 0.2f, 0.1f};
      s.boxes.push_back(b);
    }
  return s;
}

TEST(Renderer, SameSceneTwiceGivesIdenticalBytes) {
  const std::string logo = quadrantTexture();
  cv::Mat facade(64, 64, CV_8UC4, cv::Scalar(180, 180, 200, 255));
  cv::rectangle(facade, cv::Rect(12, 12, 40, 40), cv::Scalar(80, 60, 40, 0), cv::FILLED);  // transparent
  const std::string facade_path = save(facade, "facade_rgba.png");
  const Scene scene = smallCity(facade_path, logo);
  const PinholeCamera cam = PinholeCamera::fromHorizontalFov(320, 240, 60.0 * M_PI / 180.0);
  const Eigen::Isometry3d a = opticalPose({0.0, 0.0, 0.45}, {1, 0.8, -0.05});
  const Eigen::Isometry3d b = opticalPose({4.0, 0.0, 0.45}, {0, 1, 0});
  Renderer r(cam.width, cam.height);
  r.setScene(scene);
  const Image first = render(r, a, cam);
  const Image other = render(r, b, cam);
  const Image second = render(r, a, cam);
  EXPECT_TRUE(first.rgb == second.rgb);
  EXPECT_FALSE(first.rgb == other.rgb);
  Renderer r2(cam.width, cam.height);  // a second context, the scene uploaded again
  r2.setScene(scene);
  EXPECT_TRUE(render(r2, a, cam).rgb == first.rgb);
  r.setScene(scene);  // uploading again changes nothing
  EXPECT_TRUE(render(r, a, cam).rgb == first.rgb);
  save(first.bgr(), "city.png");
  // Not trivially identical: buildings, ground and sky all show.
  std::set<int> colours;
  for (std::size_t i = 0; i < first.rgb.size(); i += 3 * 97)
    colours.insert(first.rgb[i] << 16 | first.rgb[i + 1] << 8 | first.rgb[i + 2]);
  EXPECT_GT(colours.size(), 20u);
  EXPECT_EQ(r.boxCount(), scene.boxes.size());
  EXPECT_EQ(r.triangleCount(), 12 * scene.boxes.size());
}

TEST(Renderer, TransparentTexelsShowTheBoxColour) {
  cv::Mat t(16, 16, CV_8UC4, cv::Scalar(0, 255, 0, 0));  // green, fully transparent
  t(cv::Rect(0, 0, 16, 8)).setTo(cv::Scalar(255, 0, 0, 255));  // opaque blue top half
  Scene scene = flatLitScene();
  SceneBox wall;
  wall.name = "wall";
  wall.size = {0.1, 1.0, 1.0};
  wall.pose.translation() = Eigen::Vector3d(2.05, 0, 0.5);
  wall.texture = save(t, "half_transparent.png");
  wall.color = {1.0f, 0.0f, 0.0f};
  scene.boxes.push_back(wall);
  const PinholeCamera cam = PinholeCamera::fromHorizontalFov(64, 64, 0.4);
  Renderer r(cam.width, cam.height);
  r.setScene(scene);
  const Image img = render(r, opticalPose({0, 0, 0.5}, Eigen::Vector3d::UnitX()), cam);
  EXPECT_EQ(classify(img.at(32, 16)), Quadrant::kBlue);
  EXPECT_EQ(classify(img.at(32, 48)), Quadrant::kRed);  // the box colour through alpha 0
}

TEST(Renderer, RejectsAWrongCameraSizeAndAnUnreadableTexture) {
  Renderer r(64, 48);
  Scene scene;
  SceneBox box;
  box.name = "broken";
  box.texture = (TempDir::path() / "no_such.png").string();
  scene.boxes.push_back(box);
  try {
    r.setScene(scene);
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("broken"), std::string::npos) << e.what();
  }
  std::vector<uint8_t> out(64 * 48 * 3);
  EXPECT_THROW(r.render(Eigen::Isometry3d::Identity(), PinholeCamera::fromHorizontalFov(32, 24, 1.0),
                        out.data()),
               std::invalid_argument);
  EXPECT_NO_THROW(r.render(Eigen::Isometry3d::Identity(), PinholeCamera::fromHorizontalFov(64, 48, 1.0),
                           out.data()));
}

}  // namespace
}  // namespace ode_humanoid_sim
