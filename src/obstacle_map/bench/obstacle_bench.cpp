// obstacle_bench: the obstacle model's stereo matcher and OctoMap insertion on the simulator's
// rendering of the miniature city. Not a test: prints figures (docs/benchmarks.md, "OctoMap").
//   obstacle_bench [--repetitions N] [--size WxH] [--quality-only]
//                  [--block PX] [--p1 N] [--p2 N] [--disparities N] [--min-texture X]
//                  [--discretize 0|1] [--stride PX]
// (default 3 repetitions, 320x240, StereoOptions' defaults)
// Frames: every obstacle of CITY.md from its street (1, 1.5, 2 m, level and looking down) and
// every landmark view of the anchoring tests (facades, crossroads: much ground), rendered by
// the simulator's renderer. Quality against the world's geometry (ray cast per pixel):
//   - OpenCV StereoSGBM with the obstacle model's options (StereoPoints), and
//   - OpenCV StereoBM with stereo_image_proc's defaults (what its disparity nodelet runs on
//     this pair: prefilter 9/31, window 15, 64 disparities, uniqueness 15, texture 10,
//     speckles 100/4).
// Speed: disparity, triangulation and insertion (OcTree from empty per frame) in one thread.
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

#include "city_views.h"
#include "obstacle_map/ground_markings.h"
#include "obstacle_map/obstacle_map.h"
#include "obstacle_map/stereo_points.h"

namespace la = landmark_anchoring;
namespace om = obstacle_map;
using Clock = std::chrono::steady_clock;

namespace {

double ms(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double, std::milli>(b - a).count(); }

double pct(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(q * (v.size() - 1) + 0.5))];
}

std::vector<Eigen::Isometry3d> benchViews() {
  std::vector<Eigen::Isometry3d> out;
  for (const ode_humanoid_sim::Obstacle& o : la::testing::city().obstacles()) {
    const Eigen::Vector3d c = o.bounds.center();
    // Along its street, from the west / south, facing it.
    const bool along_x = o.street.axis == 'y';
    for (double d : {1.0, 1.5, 2.0})
      for (double pitch : {0.0, 0.3}) {
        const double half = (along_x ? o.bounds.sizes().x() : o.bounds.sizes().y()) / 2;
        out.push_back(along_x ? la::testing::heading(c.x() - half - d, c.y(), 0.0, pitch)
                              : la::testing::heading(c.x(), c.y() - half - d, M_PI / 2, pitch));
      }
  }
  for (const la::testing::View& v : la::testing::cityViews()) out.push_back(v.pose);
  return out;
}

struct Quality {
  std::vector<double> abs_error, rel_error;
  size_t truth = 0, matched = 0, bad = 0, spurious = 0;
};

// Depth along the optical axis of each matched pixel against the geometry, for pixels whose
// true depth is within [min_depth, max_range].
void judge(const cv::Mat& disparity, const ril_common::StereoCamera& cam,
           const Eigen::Isometry3d& pose, const la::testing::Judge& j, double min_depth, double max_range, Quality* q) {
  for (int v = 0; v < cam.height; v += 2)
    for (int u = 0; u < cam.width; u += 2) {
      const la::testing::Hit h = j.cast(pose, cam, u, v);
      const Eigen::Vector3d ray((u - cam.cx) / cam.fx, (v - cam.cy) / cam.fy, 1.0);
      const double z_true = h.valid() ? h.range / ray.norm() : 1e9;
      const float d = disparity.at<float>(v, u);
      const bool has = d > 0;
      if (z_true < min_depth) continue;
      if (z_true > max_range) {
        if (has && cam.fx * cam.baseline / d < max_range - 0.5) ++q->spurious;  // near point where there is nothing near
        continue;
      }
      ++q->truth;
      if (!has) continue;
      ++q->matched;
      const double z = cam.fx * cam.baseline / d;
      const double e = std::abs(z - z_true);
      q->abs_error.push_back(e);
      q->rel_error.push_back(e / z_true);
      if (e > 0.1) ++q->bad;
    }
}

void printQuality(const char* name, const Quality& q, double ms_median) {
  std::printf("| %s | %.1f %% | %.1f | %.1f | %.2f %% | %.2f %% | %.2f %% | %.2f |\n", name, 100.0 * q.matched / q.truth,
              1000 * pct(q.abs_error, 0.5), 1000 * pct(q.abs_error, 0.9), 100 * pct(q.rel_error, 0.9),
              100.0 * q.bad / std::max<size_t>(1, q.matched), 100.0 * q.spurious / std::max<size_t>(1, q.truth), ms_median);
}

}  // namespace

int main(int argc, char** argv) {
  int reps = 3, width = 320, height = 240;
  bool quality_only = false;
  om::StereoOptions so;
  om::ObstacleMapOptions map_options;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const char* v = i + 1 < argc ? argv[i + 1] : "";
    if (a == "--quality-only") {
      quality_only = true;
      continue;
    }
    if (a == "--repetitions") reps = std::atoi(v);
    else if (a == "--size" && std::sscanf(v, "%dx%d", &width, &height) == 2) {
    } else if (a == "--block") so.block_size = std::atoi(v);
    else if (a == "--p1") so.p1 = std::atoi(v);
    else if (a == "--p2") so.p2 = std::atoi(v);
    else if (a == "--disparities") so.num_disparities = std::atoi(v);
    else if (a == "--min-texture") so.min_texture = std::atof(v);
    else if (a == "--discretize") map_options.discretize = std::atoi(v) != 0;
    else if (a == "--stride") so.stride = std::atoi(v);
    else {
      std::fprintf(stderr, "usage: %s [--repetitions N] [--size WxH] [--quality-only] [--block PX] [--p1 N] [--p2 N] "
                   "[--disparities N] [--min-texture X] [--discretize 0|1] [--stride PX]\n", argv[0]);
      return 2;
    }
    ++i;
  }
  cv::setNumThreads(1);
  const std::vector<Eigen::Isometry3d> views = benchViews();
  la::testing::CityCamera camera(width, height);
  const ril_common::StereoCamera cam = camera.stereo();
  const la::testing::Judge judge_world;
  const om::StereoPoints sgbm(so);
  cv::Ptr<cv::StereoBM> bm = cv::StereoBM::create(64, 15);
  bm->setPreFilterSize(9);
  bm->setPreFilterCap(31);
  bm->setUniquenessRatio(15);
  bm->setTextureThreshold(10);
  bm->setSpeckleWindowSize(100);
  bm->setSpeckleRange(4);
  const auto bmDisparity = [&](const cv::Mat& l, const cv::Mat& r) {
    cv::Mat gl, gr, fixed, out;
    cv::cvtColor(l, gl, cv::COLOR_RGB2GRAY);
    cv::cvtColor(r, gr, cv::COLOR_RGB2GRAY);
    bm->compute(gl, gr, fixed);
    fixed.convertTo(out, CV_32F, 1.0 / cv::StereoMatcher::DISP_SCALE);
    return out;
  };

  std::printf("%zu frames at %dx%d, %d repetitions, single thread; depths judged within %.1f .. %.1f m\n", views.size(),
              width, height, reps, sgbm.options().min_depth, map_options.max_range);
  Quality q_sgbm, q_bm;
  std::vector<double> t_sgbm, t_bm, t_points, t_insert, rate, t_insert2, rate2, t_project, t_markings;
  std::vector<double> npoints;
  for (const Eigen::Isometry3d& pose : views) {
    const la::StereoFrame f = camera.shoot(pose);
    cv::Mat d_sgbm, d_bm;
    for (int r = 0; r < reps; ++r) {
      const auto t0 = Clock::now();
      d_sgbm = sgbm.disparity(f.left, f.right);
      const auto t1 = Clock::now();
      d_bm = bmDisparity(f.left, f.right);
      const auto t2 = Clock::now();
      t_sgbm.push_back(ms(t0, t1));
      t_bm.push_back(ms(t1, t2));
      if (quality_only) continue;
      const octomap::Pointcloud pc = sgbm.points(d_sgbm, cam, pose);
      const auto t3 = Clock::now();
      om::ObstacleMap map(map_options);
      const octomap::point3d origin(pose.translation().x(), pose.translation().y(), pose.translation().z());
      map.insert(pc, origin);
      const auto t4 = Clock::now();
      map.insert(pc, origin);  // the same frame again into a tree that holds it (a robot standing)
      const auto t5 = Clock::now();
      map.project();
      const auto t6 = Clock::now();
      om::GroundMarkings markings;
      markings.insert(f.left, d_sgbm, cam, pose);
      markings.grid();
      t_markings.push_back(ms(t6, Clock::now()));
      t_points.push_back(ms(t2, t3));
      t_insert.push_back(ms(t3, t4));
      t_insert2.push_back(ms(t4, t5));
      t_project.push_back(ms(t5, t6));
      npoints.push_back(pc.size());
      if (pc.size() > 0) {
        rate.push_back(pc.size() / (ms(t3, t4) / 1000));
        rate2.push_back(pc.size() / (ms(t4, t5) / 1000));
      }
    }
    judge(d_sgbm, cam, pose, judge_world, sgbm.options().min_depth, map_options.max_range, &q_sgbm);
    judge(d_bm, cam, pose, judge_world, sgbm.options().min_depth, map_options.max_range, &q_bm);
  }
  std::printf("\nDepth quality (every 2nd pixel of every 2nd row; bad: error > 0.1 m; spurious: a point nearer than"
              " %.1f m where the nearest surface is beyond %.1f m, per judged pixel)\n",
              map_options.max_range - 0.5, map_options.max_range);
  std::printf("| matcher | matched | median error mm | p90 error mm | p90 relative | bad | spurious | median ms |\n"
              "|---|---|---|---|---|---|---|---|\n");
  printQuality("StereoSGBM (StereoPoints)", q_sgbm, pct(t_sgbm, 0.5));
  printQuality("StereoBM (stereo_image_proc defaults)", q_bm, pct(t_bm, 0.5));
  if (quality_only) return 0;
  std::printf("\nPipeline per frame (resolution %.2f m, max range %.1f m, discretize %d, stride %d): median points %.0f\n",
              map_options.resolution, map_options.max_range, map_options.discretize, so.stride, pct(npoints, 0.5));
  std::printf("| stage | median ms | p90 ms | max ms |\n|---|---|---|---|\n");
  const std::vector<std::pair<const char*, std::vector<double>*>> rows = {
      {"disparity (SGBM)", &t_sgbm},    {"triangulation + transform", &t_points}, {"insertion, empty tree", &t_insert},
      {"insertion, same frame again", &t_insert2}, {"projection to the grid", &t_project},
      {"ground markings (kerb lines) and their grid", &t_markings}};
  for (const auto& [name, v] : rows) std::printf("| %s | %.2f | %.2f | %.2f |\n", name, pct(*v, 0.5), pct(*v, 0.9), pct(*v, 1.0));
  std::printf("\nInsertion rate: median %.0f points/s into an empty tree (p10 %.0f), %.0f points/s again\n", pct(rate, 0.5),
              pct(rate, 0.1), pct(rate2, 0.5));
  return 0;
}
