// The camera's effects on the renderer's picture: a run's light drawn within its ranges and
// shown by the renderer as its shading model says, the exposure and the pixel noise.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "ode_humanoid_sim/camera_effects.h"
#include "ode_humanoid_sim/renderer.h"
#include "srgb_expected.h"

namespace ode_humanoid_sim {
namespace {

using testing::linearOf;
using testing::srgb;

double elevationDeg(const Scene& s) { return std::asin(-s.sun_direction.normalized().z()) * 180 / M_PI; }

TEST(RunLight, OffKeepsTheWorldsLightOnDrawsWithinTheRangesFromTheSeed) {
  const Scene world;
  LightOptions o;
  EXPECT_EQ(withRunLight(world, o, 3).sun_direction, world.sun_direction) << "off";
  o.enabled = true;
  for (unsigned seed = 1; seed <= 50; ++seed) {
    const Scene s = withRunLight(world, o, seed);
    EXPECT_GE(elevationDeg(s), o.sun_elevation_min - 1e-9);
    EXPECT_LE(elevationDeg(s), o.sun_elevation_max + 1e-9);
    const double sun = s.sun_color.x() / world.sun_color.x(), ambient = s.ambient.x() / world.ambient.x();
    EXPECT_GE(sun, o.sun_scale_min - 1e-6);
    EXPECT_LE(sun, o.sun_scale_max + 1e-6);
    EXPECT_GE(ambient, o.ambient_scale_min - 1e-6);
    EXPECT_LE(ambient, o.ambient_scale_max + 1e-6);
  }
  EXPECT_EQ(withRunLight(world, o, 7).sun_direction, withRunLight(world, o, 7).sun_direction);
  EXPECT_NE(withRunLight(world, o, 7).sun_direction, withRunLight(world, o, 8).sun_direction);
}

// A grey cube's top seen from above shows 0.5 (ambient + sun sin(elevation)) under each run's
// light: five runs, five brightnesses the renderer draws as its shading model says.
TEST(RunLight, TheRendererShowsEachRunsLight) {
  Scene world;
  SceneBox cube;
  cube.name = "cube";
  cube.color = {0.5f, 0.5f, 0.5f};
  cube.pose.translation() = Eigen::Vector3d(0, 0, 0.5);
  world.boxes.push_back(cube);
  const PinholeCamera cam = PinholeCamera::fromHorizontalFov(64, 48, 0.5);
  Renderer r(cam.width, cam.height);
  Eigen::Isometry3d down = Eigen::Isometry3d::Identity();  // optical z down, x east, y south
  down.linear() << 1, 0, 0, 0, -1, 0, 0, 0, -1;
  down.translation() = Eigen::Vector3d(0, 0, 3);
  LightOptions o;
  o.enabled = true;
  std::vector<double> seen;
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const Scene s = withRunLight(world, o, seed);
    r.setScene(s);
    std::vector<uint8_t> rgb(cam.width * cam.height * 3);
    r.render(down, cam, rgb.data());
    const double g = rgb[(cam.height / 2 * cam.width + cam.width / 2) * 3 + 1];
    const double sin_elevation = -s.sun_direction.normalized().z();
    EXPECT_NEAR(g, srgb(0.5 * (s.ambient.y() + s.sun_color.y() * sin_elevation)), 1.5) << "seed " << seed;
    seen.push_back(g);
  }
  EXPECT_GT(*std::max_element(seen.begin(), seen.end()) - *std::min_element(seen.begin(), seen.end()), 10.0)
      << "the runs' lights differ visibly";
}

TEST(ImageEffects, ExposureScalesTheLinearImageAndNoiseHasItsSigma) {
  std::vector<uint8_t> flat(200000, 128);
  ImageEffects none;
  std::vector<uint8_t> same = flat;
  none.apply(same.data(), same.size());
  EXPECT_EQ(same, flat) << "off: the image as rendered";

  ImageEffectOptions o;
  o.exposure_min = 0.8;
  o.exposure_max = 1.25;
  ImageEffects exposed(o, 5);
  EXPECT_GE(exposed.exposure(), 0.8);
  EXPECT_LE(exposed.exposure(), 1.25);
  std::vector<uint8_t> e = flat;
  exposed.apply(e.data(), e.size());
  EXPECT_NEAR(e[0], srgb(exposed.exposure() * linearOf(128)), 0.51);

  o = ImageEffectOptions{};
  o.pixel_noise = 2.0;
  ImageEffects noisy(o, 9), again(o, 9);
  std::vector<uint8_t> n = flat, m = flat;
  noisy.apply(n.data(), n.size());
  again.apply(m.data(), m.size());
  EXPECT_EQ(n, m) << "the same seed, the same noise";
  double sum = 0, sq = 0;
  for (uint8_t v : n) sum += v, sq += (v - 128.0) * (v - 128.0);
  EXPECT_NEAR(sum / n.size(), 128.0, 0.05);
  EXPECT_NEAR(std::sqrt(sq / n.size()), std::sqrt(4.0 + 1.0 / 12), 0.05);  // rounding adds 1/12
  // Whole grey levels, round(2 z): P(0) = P(|z| < 0.25), P(|level| >= 5) = P(|z| >= 2.25).
  int zero = 0, far = 0;
  for (uint8_t v : n) zero += v == 128, far += std::abs(v - 128) >= 5;
  EXPECT_NEAR(zero / double(n.size()), std::erf(0.25 / std::sqrt(2.0)), 0.005);
  EXPECT_NEAR(far / double(n.size()), std::erfc(2.25 / std::sqrt(2.0)), 0.002);
  std::vector<uint8_t> next = flat;
  noisy.apply(next.data(), next.size());
  EXPECT_NE(next, n) << "every frame its own noise";
}

TEST(ImageEffects, RestartGivesTheSameExposureAndFramesAgain) {
  ImageEffectOptions o;
  o.pixel_noise = 2.0;
  o.exposure_min = 0.8;
  o.exposure_max = 1.25;
  ImageEffects fx(o, 3);
  const double exposure = fx.exposure();
  const std::vector<uint8_t> flat(5000, 100);
  std::vector<uint8_t> first = flat, second = flat;
  fx.apply(first.data(), first.size());
  fx.apply(second.data(), second.size());
  fx.restart();
  EXPECT_EQ(fx.exposure(), exposure);
  std::vector<uint8_t> again = flat, again2 = flat;
  fx.apply(again.data(), again.size());
  fx.apply(again2.data(), again2.size());
  EXPECT_EQ(again, first);
  EXPECT_EQ(again2, second);
}

TEST(CameraEffectOptions, RefusesBadRangesNamingThem) {
  LightOptions l;
  l.sun_elevation_min = 80;
  l.sun_elevation_max = 30;
  EXPECT_THROW(checkOptions(l), std::invalid_argument);
  l = LightOptions{};
  l.sun_elevation_max = 120;
  EXPECT_THROW(checkOptions(l), std::invalid_argument);
  ImageEffectOptions e;
  e.pixel_noise = -1;
  try {
    checkOptions(e);
    FAIL() << "no error";
  } catch (const std::invalid_argument& x) {
    EXPECT_NE(std::string(x.what()).find("pixel_noise"), std::string::npos);
  }
  e = ImageEffectOptions{};
  e.exposure_min = 0;
  EXPECT_THROW(checkOptions(e), std::invalid_argument);
}

// The rig's error: none by default; else drawn once per seed (the same seed, the same error),
// each rotation axis and the baseline with their sigma (over 2000 seeds within 10 %).
TEST(StereoRigError, NoneByDefaultElseDrawnFromTheSeedWithItsSigmas) {
  EXPECT_TRUE(stereoRigError({}, 7).isApprox(Eigen::Isometry3d::Identity()));
  StereoRigErrorOptions o;
  o.rotation_sigma = 1e-3;
  o.baseline_sigma = 2e-3;
  EXPECT_TRUE(stereoRigError(o, 7).isApprox(stereoRigError(o, 7)));
  EXPECT_FALSE(stereoRigError(o, 7).isApprox(stereoRigError(o, 8)));
  double rot_sq = 0, base_sq = 0;
  const int n = 2000;
  for (int seed = 1; seed <= n; ++seed) {
    const Eigen::Isometry3d e = stereoRigError(o, seed);
    const Eigen::AngleAxisd r(e.linear());
    rot_sq += (r.angle() * r.axis()).squaredNorm() / 3;
    base_sq += e.translation().x() * e.translation().x();
    EXPECT_EQ(e.translation().y(), 0.0);
    EXPECT_EQ(e.translation().z(), 0.0);
  }
  EXPECT_NEAR(std::sqrt(rot_sq / n), 1e-3, 1e-4);
  EXPECT_NEAR(std::sqrt(base_sq / n), 2e-3, 2e-4);
  o.rotation_sigma = -1;
  EXPECT_THROW(stereoRigError(o, 1), std::invalid_argument);
}

}  // namespace
}  // namespace ode_humanoid_sim
