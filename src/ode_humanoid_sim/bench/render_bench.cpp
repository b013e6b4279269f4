// Renderer timing: a miniature city of about 200 textured boxes seen from a walking stereo
// head, at 320x240 and 640x480. Prints ms per image (mean and median). Not a test.
//   devel/lib/ode_humanoid_sim/render_bench [frames]
#include <stdlib.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <random>
#include <string>
#include <vector>

#include "ode_humanoid_sim/renderer.h"

using namespace ode_humanoid_sim;
namespace fs = std::filesystem;

namespace {

std::string writeTexture(const fs::path& dir, const std::string& name, int seed, int cell) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> c(0, 255);
  cv::Mat t(256, 256, CV_8UC3);
  for (int y = 0; y < t.rows; y += cell)
    for (int x = 0; x < t.cols; x += cell)
      t(cv::Rect(x, y, cell, cell)).setTo(cv::Scalar(c(rng), c(rng), c(rng)));
  const std::string p = (dir / name).string();
  cv::imwrite(p, t);
  return p;
}

Scene city(const fs::path& dir) {
  std::vector<std::string> facades, logos;
  for (int i = 0; i < 4; ++i) facades.push_back(writeTexture(dir, "facade" + std::to_string(i) + ".png", i, 16));
  for (int i = 0; i < 6; ++i) logos.push_back(writeTexture(dir, "logo" + std::to_string(i) + ".png", 100 + i, 32));
  Scene s;
  const double P = 2.0, W = 0.8;
  SceneBox ground;
  ground.name = "ground";
  ground.size = {6 * P, 6 * P, 0.02};
  ground.pose.translation() = Eigen::Vector3d(1.5 * P, 1.5 * P, -0.01);
  ground.color = {0.25f, 0.35f, 0.2f};
  s.boxes.push_back(ground);
  for (int k = 0; k < 4; ++k) {  // streets and kerbs
    for (int axis = 0; axis < 2; ++axis) {
      SceneBox st;
      st.name = "street";
      st.size = axis == 0 ? Eigen::Vector3d(3 * P + W, W, 0.01) : Eigen::Vector3d(W, 3 * P + W, 0.01);
      st.pose.translation() = axis == 0 ? Eigen::Vector3d(1.5 * P, k * P, 0.005) : Eigen::Vector3d(k * P, 1.5 * P, 0.005);
      st.color = {0.3f, 0.3f, 0.3f};
      s.boxes.push_back(st);
      for (double side : {-1.0, 1.0}) {
        SceneBox kerb = st;
        kerb.name = "kerb";
        kerb.size(1 - axis) = 0.05;
        kerb.size.z() = 0.03;
        kerb.pose.translation()(1 - axis) += side * 0.5 * W;
        kerb.color = {0.6f, 0.6f, 0.6f};
        s.boxes.push_back(kerb);
      }
    }
  }
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {  // crossroads patches
      SceneBox x;
      x.name = "crossroads";
      x.size = {W, W, 0.012};
      x.pose.translation() = Eigen::Vector3d(i * P, j * P, 0.006);
      x.color = {0.9f, 0.6f, 0.1f};
      s.boxes.push_back(x);
    }
  int n = 0;
  for (int bx = -1; bx <= 3; ++bx)
    for (int by = -1; by <= 3; ++by, ++n) {  // one building of several parts per block
      const double foot = P - W - 0.3, h = 0.8 + 0.1 * (n % 4);
      const Eigen::Vector3d c((bx + 0.5) * P, (by + 0.5) * P, 0);
      SceneBox body;
      body.name = "building";
      body.size = {foot, foot, h};
      body.pose.translation() = c + Eigen::Vector3d(0, 0, h / 2);
      body.texture = facades[n % facades.size()];
      body.texture_tile = 0.3;
      s.boxes.push_back(body);
      SceneBox roof = body;
      roof.size = {foot + 0.05, foot + 0.05, 0.04};
      roof.pose.translation().z() = h + 0.02;
      roof.texture.clear();
      roof.color = {0.5f, 0.2f, 0.15f};
      s.boxes.push_back(roof);
      for (int side = 0; side < 4; ++side) {  // a sign or logo panel on every side
        const double a = side * M_PI / 2;
        SceneBox sign;
        sign.name = "sign";
        sign.size = {0.02, 0.5, 0.3};
        sign.pose = Eigen::Translation3d(c + Eigen::Vector3d(std::cos(a) * (foot / 2 + 0.01), std::sin(a) * (foot / 2 + 0.01), 0.5)) *
                    Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ());
        sign.texture = logos[(n + side) % logos.size()];
        s.boxes.push_back(sign);
      }
      SceneBox door = body;
      door.size = {foot + 0.02, 0.2, 0.3};
      door.pose.translation().z() = 0.15;
      door.texture.clear();
      door.color = {0.2f, 0.15f, 0.1f};
      s.boxes.push_back(door);
    }
  return s;
}

void bench(const Scene& scene, int width, int height, int frames) {
  const PinholeCamera cam = PinholeCamera::fromHorizontalFov(width, height, 60.0 * M_PI / 180.0);
  Renderer r(width, height);
  const auto t0 = std::chrono::steady_clock::now();
  r.setScene(scene);
  const double upload = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  std::vector<uint8_t> img(static_cast<std::size_t>(width) * height * 3);
  std::vector<double> ms;
  for (int f = -10; f < frames; ++f) {  // 10 warm-up frames
    // Walking north along street x = 0, looking ahead and slightly to the side; left and
    // right camera alternately.
    const double y = 0.2 + 5.6 * std::max(0, f) / frames, yaw = M_PI / 2 + 0.4 * std::sin(f * 0.05);
    const Eigen::Vector3d fwd(std::cos(yaw), std::sin(yaw), -0.1);
    const Eigen::Vector3d z = fwd.normalized(), x = z.cross(Eigen::Vector3d::UnitZ()).normalized();
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() << x, z.cross(x), z;
    pose.translation() = Eigen::Vector3d(0.1, y, 0.45) + (f % 2 ? 0.07 : 0.0) * x;
    const auto a = std::chrono::steady_clock::now();
    r.render(pose, cam, img.data());
    const double d = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - a).count();
    if (f >= 0) ms.push_back(d);
    if (f == frames / 2 && getenv("RENDER_BENCH_SAVE")) {
      cv::Mat rgb(height, width, CV_8UC3, img.data()), bgr;
      cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
      cv::imwrite(std::string(getenv("RENDER_BENCH_SAVE")) + "/bench_" + std::to_string(width) + ".png", bgr);
    }
  }
  double mean = 0;
  for (double d : ms) mean += d;
  mean /= ms.size();
  std::sort(ms.begin(), ms.end());
  std::printf("%dx%d: %zu boxes, %zu triangles: setScene %.1f ms; render mean %.2f ms, median %.2f ms, "
              "95th percentile %.2f ms per image (%d images)\n",
              width, height, r.boxCount(), r.triangleCount(), upload, mean, ms[ms.size() / 2],
              ms[ms.size() * 95 / 100], frames);
}

}  // namespace

int main(int argc, char** argv) {
  const int frames = argc > 1 ? std::max(10, atoi(argv[1])) : 300;
  std::string tmpl = (fs::temp_directory_path() / "render_bench_XXXXXX").string();
  if (!mkdtemp(tmpl.data())) return 1;
  const Scene scene = city(tmpl);
  bench(scene, 320, 240, frames);
  bench(scene, 640, 480, frames);
  fs::remove_all(tmpl);
  return 0;
}
