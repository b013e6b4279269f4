// plan_footsteps: plans footsteps offline on a map_server map (PGM/PNG + YAML) and reports the
// search's figures; optionally a PNG of map, body path and feet, and a JSON of the plan.
//
//   plan_footsteps --map MAP.yaml --start x,y,yaw --goal x,y,yaw [--footsteps SET.yaml]
//                  [--budget S] [--png OUT.png] [--json OUT.json]
//
// Start and goal are body poses (the mid-point of the soles and their heading, m and rad, in
// the map's frame); the start stance has the soles side by side at +-foot/separation / 2.
// Prints (and --json writes) the status, its reason, the limit that stopped the search short of
// epsilon 1 (none, time_budget, max_expansions, max_states) and the epsilon reached.
// Exit codes: 0 solved, 1 any other planner status (printed with its reason), 2 bad arguments
// or input files.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <exception>
#include <functional>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include "footstep_planner/footstep_search.h"
#include "ril_common/grid_map.h"
#include "ril_common/image_io.h"
#include "ril_common/input_error.h"

namespace fp = footstep_planner;
using ril_common::Foot;
using ril_common::Pose2;

namespace {

const char* kUsage =
    "usage: plan_footsteps --map MAP.yaml --start x,y,yaw --goal x,y,yaw\n"
    "                      [--footsteps SET.yaml] [--budget SECONDS] [--png OUT.png] [--json OUT.json]\n"
    "  --map        map_server map (YAML naming a PGM/PNG image)\n"
    "  --start      body pose at the start (m, m, rad): the soles stand at +-foot/separation/2\n"
    "  --goal       body pose to reach (m, m, rad)\n"
    "  --footsteps  footstep set and planner options (humanoid_navigation format; default\n"
    "               " FOOTSTEP_DEFAULT_SET ")\n"
    "  --budget     time budget of the search (s; default: the set's allocated_time)\n"
    "  --png        draws map, body path and feet (left red, right blue)\n"
    "  --json       writes the request, the figures and the steps\n"
    "exit codes: 0 solved, 1 not solved (status and reason printed), 2 bad arguments or files\n";

struct Arguments {
  std::string map, footsteps = FOOTSTEP_DEFAULT_SET, png, json;
  Pose2 start, goal;
  double budget = -1;
};

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

double parseNumber(const std::string& text, const std::string& option) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v))
    throw UsageError(option + ": expected a number, got '" + text + "'");
  return v;
}

Pose2 parsePose(const std::string& text, const std::string& option) {
  std::vector<double> v;
  std::stringstream in(text);
  for (std::string part; std::getline(in, part, ',');) v.push_back(parseNumber(part, option));
  if (v.size() != 3 || text.back() == ',') throw UsageError(option + ": expected x,y,yaw (m, m, rad), got '" + text + "'");
  return {v[0], v[1], v[2]};
}

Arguments parseArguments(int argc, char** argv) {
  Arguments a;
  bool have_start = false, have_goal = false;
  for (int i = 1; i < argc; ++i) {
    const std::string opt = argv[i];
    if (opt == "-h" || opt == "--help") throw UsageError("");
    if (i + 1 >= argc) throw UsageError(opt.rfind("--", 0) == 0 ? opt + ": missing its value" : "unexpected argument '" + opt + "'");
    const std::string value = argv[++i];
    if (opt == "--map") a.map = value;
    else if (opt == "--start") a.start = parsePose(value, opt), have_start = true;
    else if (opt == "--goal") a.goal = parsePose(value, opt), have_goal = true;
    else if (opt == "--footsteps") a.footsteps = value;
    else if (opt == "--budget") {
      a.budget = parseNumber(value, opt);
      if (a.budget <= 0) throw UsageError("--budget: expected a positive number of seconds");
    } else if (opt == "--png") a.png = value;
    else if (opt == "--json") a.json = value;
    else throw UsageError("unknown option '" + opt + "'");
  }
  if (a.map.empty()) throw UsageError("--map is required");
  if (!have_start) throw UsageError("--start is required");
  if (!have_goal) throw UsageError("--goal is required");
  return a;
}

// A "Vm...:  N kB" figure of this process from /proc/self/status, in MB (0 if absent).
double procStatusMb(const std::string& key) {
  std::ifstream in("/proc/self/status");
  for (std::string line; std::getline(in, line);)
    if (line.rfind(key + ":", 0) == 0) return std::atof(line.c_str() + key.size() + 1) / 1024.0;
  return 0.0;
}

// Resident memory: of the whole process at its peak (what /usr/bin/time -v reports), before
// plan() (libraries, map, distance map), and at the peak during plan(): the high-water mark is
// reset before planning (Linux clear_refs 5).
struct Memory {
  double process_peak = 0, before_plan = 0, plan_peak = 0;
};

template <typename F>
Memory measureMemory(F&& plan) {
  Memory m;
  const double peak_before = procStatusMb("VmHWM");
  m.before_plan = procStatusMb("VmRSS");
  std::ofstream("/proc/self/clear_refs") << "5";
  plan();
  m.plan_peak = procStatusMb("VmHWM");
  m.process_peak = std::max(peak_before, m.plan_peak);
  return m;
}

// The sole rectangle of `foot` at sole pose p (origin shift mirrored for the right foot).
cv::RotatedRect footRectangle(const fp::FootstepPlannerOptions& o, Foot foot, const Pose2& p,
                              const std::function<cv::Point2f(double, double)>& pixel, double px_per_m) {
  const double shift_y = foot == Foot::kLeft ? o.origin_shift_y : -o.origin_shift_y;
  const Pose2 c = ril_common::compose(p, {o.origin_shift_x, shift_y, 0.0});
  return cv::RotatedRect(pixel(c.x, c.y), cv::Size2f(o.foot_size_x * px_per_m, o.foot_size_y * px_per_m),
                         float(-p.yaw * 180.0 / M_PI));  // image y points down
}

void drawPlan(const std::string& path, const ril_common::OccupancyGrid& grid, const fp::FootstepPlannerOptions& o,
              const fp::PlanRequest& request, const fp::PlanResult& result) {
  const int scale = std::max(1, 800 / std::max(grid.width, grid.height));
  cv::Mat img(grid.height, grid.width, CV_8UC3);
  for (int iy = 0; iy < grid.height; ++iy) {
    for (int ix = 0; ix < grid.width; ++ix) {
      const int8_t v = grid.at(ix, iy);
      const uint8_t g = ril_common::OccupancyGrid::isObstacle(v) ? 0 : v < 0 ? 205 : uint8_t(254 - 2 * v);
      img.at<cv::Vec3b>(grid.height - 1 - iy, ix) = {g, g, g};
    }
  }
  if (scale > 1) cv::resize(img, img, cv::Size(), scale, scale, cv::INTER_NEAREST);
  const double px_per_m = scale / grid.resolution;
  const auto pixel = [&](double x, double y) {
    return cv::Point2f(float((x - grid.origin_x) * px_per_m), float(img.rows - (y - grid.origin_y) * px_per_m));
  };
  const cv::Scalar kLeft(40, 40, 220), kRight(220, 90, 30), kPath(40, 170, 40), kGoal(0, 160, 230);
  const auto drawFoot = [&](Foot foot, const Pose2& p, int thickness) {
    cv::Point2f c[4];
    footRectangle(o, foot, p, pixel, px_per_m).points(c);
    const std::vector<cv::Point> poly(c, c + 4);
    cv::polylines(img, poly, true, foot == Foot::kLeft ? kLeft : kRight, thickness, cv::LINE_AA);
  };
  for (size_t k = 1; k < result.body_path.size(); ++k)
    cv::line(img, pixel(result.body_path[k - 1].x, result.body_path[k - 1].y),
             pixel(result.body_path[k].x, result.body_path[k].y), kPath, 2, cv::LINE_AA);
  drawFoot(Foot::kLeft, request.left, 2);
  drawFoot(Foot::kRight, request.right, 2);
  for (const fp::Footstep& s : result.steps) drawFoot(s.foot, s.target, 1);
  const cv::Point2f g = pixel(request.goal.x, request.goal.y);
  cv::circle(img, g, 5, kGoal, 2, cv::LINE_AA);
  cv::line(img, g, g + cv::Point2f(float(15 * std::cos(request.goal.yaw)), float(-15 * std::sin(request.goal.yaw))),
           kGoal, 2, cv::LINE_AA);
  ril_common::Image8 png(img.cols, img.rows, 3);
  std::copy(img.datastart, img.dataend, png.pixels.begin());  // continuous, BGR
  ril_common::writePng(path, png, /*bgr=*/true);
}

nlohmann::json poseJson(const Pose2& p) { return {p.x, p.y, p.yaw}; }

void writeJson(const std::string& path, const Arguments& a, const fp::FootstepPlannerOptions& o,
               const fp::PlanRequest& request, const fp::PlanResult& r, const Memory& memory, double cpu_time) {
  nlohmann::json j;
  j["map"] = a.map;
  j["footsteps_file"] = a.footsteps;
  j["start"] = poseJson(a.start);
  j["goal"] = poseJson(a.goal);
  j["start_left"] = poseJson(request.left);
  j["start_right"] = poseJson(request.right);
  j["foot"] = {{"size", {o.foot_size_x, o.foot_size_y}}, {"origin_shift", {o.origin_shift_x, o.origin_shift_y}},
               {"separation", o.foot_separation}};
  j["status"] = fp::toString(r.status);
  j["reason"] = r.reason;
  j["limit"] = fp::toString(r.limit);
  j["time_to_first"] = r.time_to_first;
  j["time_total"] = r.time_total;
  j["cpu_time"] = cpu_time;  // s of CPU time of plan() (the process's)
  j["expansions"] = r.expansions;
  j["solutions"] = r.solutions;
  j["cost"] = r.cost;
  j["lattice_cost"] = r.lattice_cost;
  j["epsilon"] = r.epsilon;
  j["peak_memory_mb"] = memory.process_peak;
  j["memory_before_plan_mb"] = memory.before_plan;
  j["memory_plan_peak_mb"] = memory.plan_peak;
  j["lattice"] = {{"cell_size", r.cell_size}, {"num_angle_bins", r.num_angle_bins}, {"max_states", r.max_states},
                  {"refine", r.refine}};
  j["iterations"] = nlohmann::json::array();
  for (const fp::PlanResult::Iteration& it : r.iterations)
    j["iterations"].push_back({{"time", it.time}, {"epsilon", it.epsilon}, {"cost", it.cost},
                               {"expansions", it.expansions}, {"states", it.states}});
  j["steps"] = nlohmann::json::array();
  for (const fp::Footstep& s : r.steps)
    j["steps"].push_back({{"foot", ril_common::toString(s.foot)}, {"pose", poseJson(s.target)}, {"duration", s.duration}});
  j["body_path"] = nlohmann::json::array();
  for (const Pose2& p : r.body_path) j["body_path"].push_back(poseJson(p));
  std::ofstream out(path);
  out << j.dump(1) << "\n";
  if (!out) throw ril_common::InputError(path, "cannot write the JSON");
}

}  // namespace

int main(int argc, char** argv) {
  Arguments a;
  try {
    a = parseArguments(argc, argv);
  } catch (const UsageError& e) {
    if (*e.what()) std::cerr << "plan_footsteps: " << e.what() << "\n";
    std::cerr << kUsage;
    return *e.what() ? 2 : 0;
  }
  ril_common::OccupancyGrid grid;
  fp::FootstepPlannerOptions options;
  try {
    grid = ril_common::loadMapServerMap(a.map);
    options = fp::loadFootstepPlannerOptions(a.footsteps);
  } catch (const std::exception& e) {
    std::cerr << "plan_footsteps: " << e.what() << "\n";
    return 2;
  }

  fp::PlanRequest request;
  request.left = ril_common::compose(a.start, {0.0, options.foot_separation / 2, 0.0});
  request.right = ril_common::compose(a.start, {0.0, -options.foot_separation / 2, 0.0});
  request.goal = a.goal;
  request.time_budget = a.budget;
  const ril_common::DistanceMap map(grid);
  fp::FootstepPlanner planner(options);
  planner.prepareFor(grid.resolution);  // a coarse map's lattice, as the planner's own, outside the plan's time
  fp::PlanResult r;
  // CPU time of plan() too: on a shared machine the wall time counts the other processes' turns.
  timespec cpu0{}, cpu1{};
  const Memory memory = measureMemory([&] {
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &cpu0);
    r = planner.plan(map, request);
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &cpu1);
  });
  const double cpu_time = double(cpu1.tv_sec - cpu0.tv_sec) + 1e-9 * double(cpu1.tv_nsec - cpu0.tv_nsec);

  std::cout << "map:             " << a.map << " (" << grid.width << " x " << grid.height << " cells of "
            << grid.resolution << " m)\n"
            << "lattice:         " << r.cell_size << " m x " << r.num_angle_bins << " bins, max_states " << r.max_states
            << (r.refine ? ", refined" : "") << "\n"
            << "status:          " << fp::toString(r.status) << "\n";
  if (!r.reason.empty()) std::cout << "reason:          " << r.reason << "\n";
  std::cout << "limit:           " << fp::toString(r.limit) << " (epsilon reached " << r.epsilon << ")\n";
  std::cout << "time_to_first:   " << r.time_to_first * 1e3 << " ms\n"
            << "time_total:      " << r.time_total * 1e3 << " ms (CPU time " << cpu_time * 1e3 << " ms)\n"
            << "expansions:      " << r.expansions << "\n"
            << "solutions:       " << r.solutions << "\n"
            << "steps:           " << r.steps.size() << "\n"
            << "cost:            " << r.cost << " (the search's plan before its refinement: " << r.lattice_cost << ")\n"
            << "epsilon:         " << r.epsilon << "\n"
            << "peak_memory:     " << memory.process_peak << " MB (process; before planning "
            << memory.before_plan << " MB, peak while planning " << memory.plan_peak << " MB)\n";
  try {
    if (!a.png.empty()) drawPlan(a.png, grid, options, request, r);
    if (!a.json.empty()) writeJson(a.json, a, options, request, r, memory, cpu_time);
  } catch (const std::exception& e) {
    std::cerr << "plan_footsteps: " << e.what() << "\n";
    return 2;
  }
  return r.status == fp::PlanStatus::kSolved ? 0 : 1;
}
