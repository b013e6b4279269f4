#include "footstep_planner/footstep_set.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "ril_common/input_error.h"

namespace footstep_planner {

using ril_common::InputError;
using ril_common::Pose2;

namespace {

// The node at a slash-separated key, nested or flat ("a/b/c", "a: {b/c: }", ...) as rosparam
// accepts both; an undefined node if there is none.
YAML::Node lookup(const YAML::Node& node, const std::string& key) {
  if (!node.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
  if (const YAML::Node direct = node[key]) return direct;
  for (size_t slash = key.find('/'); slash != std::string::npos; slash = key.find('/', slash + 1)) {
    if (const YAML::Node head = node[key.substr(0, slash)]) {
      const YAML::Node rest = lookup(head, key.substr(slash + 1));
      if (rest) return rest;
    }
  }
  return YAML::Node(YAML::NodeType::Undefined);
}

class Reader {
 public:
  Reader(std::string path, YAML::Node root) : path_(std::move(path)), root_(std::move(root)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw InputError(path_, "'" + key + "' " + what);
  }
  bool has(const std::string& key) const { return bool(lookup(root_, key)); }

  template <typename T>
  void get(const std::string& key, T* out) const {
    const YAML::Node n = lookup(root_, key);
    if (!n) return;  // keep the default
    try {
      *out = n.as<T>();
    } catch (const YAML::Exception&) {
      fail(key, std::string("is not ") + description<T>() + " (line " + std::to_string(n.Mark().line + 1) + ")");
    }
    if constexpr (std::is_floating_point_v<T>)
      if (!std::isfinite(*out)) fail(key, "is not finite");
  }
  void positive(const std::string& key, double* out) const {
    get(key, out);
    if (!(*out > 0)) fail(key, "must be > 0");
  }
  std::vector<double> list(const std::string& key) const {
    std::vector<double> v;
    const YAML::Node n = lookup(root_, key);
    if (!n) return v;
    if (!n.IsSequence()) fail(key, "is not a list of numbers");
    for (size_t i = 0; i < n.size(); ++i) {
      try {
        v.push_back(n[i].as<double>());
      } catch (const YAML::Exception&) {
        fail(key, "entry " + std::to_string(i) + " is not a number");
      }
      if (!std::isfinite(v.back())) fail(key, "entry " + std::to_string(i) + " is not finite");
    }
    return v;
  }
  const std::string& path() const { return path_; }

 private:
  template <typename T>
  static const char* description() {
    if constexpr (std::is_same_v<T, bool>) return "true or false";
    if constexpr (std::is_integral_v<T>) return "an integer";
    if constexpr (std::is_floating_point_v<T>) return "a number";
    return "a string";
  }
  std::string path_;
  YAML::Node root_;
};

std::string str(const StepDisplacement& d) {
  std::ostringstream s;
  s << "(" << d.x << ", " << d.y << ", " << d.theta << ")";
  return s.str();
}

bool insidePolygon(const std::vector<double>& px, const std::vector<double>& py, double x, double y) {
  // Even-odd rule, with points on the outline (within 1e-9 m) counted inside.
  bool inside = false;
  for (size_t i = 0, j = px.size() - 1; i < px.size(); j = i++) {
    const double ex = px[j] - px[i], ey = py[j] - py[i];
    const double len2 = ex * ex + ey * ey;
    const double t = len2 > 0 ? std::clamp(((x - px[i]) * ex + (y - py[i]) * ey) / len2, 0.0, 1.0) : 0.0;
    if (std::hypot(x - px[i] - t * ex, y - py[i] - t * ey) < 1e-9) return true;
    if ((py[i] > y) != (py[j] > y) && x < px[i] + (y - py[i]) * ex / ey) inside = !inside;
  }
  return inside;
}

}  // namespace

bool FootstepPlannerOptions::withinBounds(const StepDisplacement& d) const {
  constexpr double kEps = 1e-9;
  if (d.x > max_step.x + kEps || d.x < max_inverse_step.x - kEps) return false;
  if (d.y > max_step.y + kEps || d.y < max_inverse_step.y - kEps) return false;
  if (d.theta > max_step.theta + kEps || d.theta < max_inverse_step.theta - kEps) return false;
  if (!step_range_x.empty() && !insidePolygon(step_range_x, step_range_y, d.x, d.y)) return false;
  if (min_separation >= 0 && feetGap(*this, ril_common::compose({}, {d.x, d.y, d.theta}), Pose2{}) <
                                 min_separation - kEps)
    return false;
  return true;
}

StepDisplacement FootstepPlannerOptions::stepAsLeft(const Pose2& stance, const Pose2& swing_sole,
                                                   ril_common::Foot swing) {
  const Pose2 rel = ril_common::relative(stance, swing_sole);
  return swing == ril_common::Foot::kLeft ? StepDisplacement{rel.x, rel.y, rel.yaw}
                                                : StepDisplacement{rel.x, -rel.y, -rel.yaw};
}

FootstepPlannerOptions FootstepPlannerOptions::forMap(double resolution) const {
  FootstepPlannerOptions o = *this;
  // A map of exactly coarse_maps/resolution counts as coarse (its float resolution may be a
  // hair below the double in the file).
  if (!(coarse_maps.resolution > 0 && resolution >= coarse_maps.resolution * (1 - 1e-6))) return o;
  o.cell_size = coarse_maps.cell_size > 0 ? coarse_maps.cell_size : resolution;
  if (coarse_maps.num_angle_bins > 0) o.num_angle_bins = coarse_maps.num_angle_bins;
  if (coarse_maps.max_states > 0) o.max_states = coarse_maps.max_states;
  if (coarse_maps.refine >= 0) o.refine = coarse_maps.refine == 1;
  o.coarse_maps = CoarseMaps{};
  return o;
}

double FootstepPlannerOptions::stepCost(const Pose2& stance, const Pose2& target) const {
  return std::hypot(target.x - stance.x, target.y - stance.y) + step_cost +
         diff_angle_cost * std::abs(ril_common::wrapAngle(target.yaw - stance.yaw));
}

double feetGap(const FootstepPlannerOptions& o, const Pose2& left, const Pose2& right) {
  // footGap's outline is centred foot_front_offset ahead of the pose: give it the rectangle
  // centres instead, with no offset.
  ril_common::StepLimits box;
  box.foot_length = o.foot_size_x;
  box.foot_width = o.foot_size_y;
  box.foot_front_offset = 0;
  return ril_common::footGap(box, ril_common::compose(left, {o.origin_shift_x, o.origin_shift_y, 0}),
                                   ril_common::compose(right, {o.origin_shift_x, -o.origin_shift_y, 0}));
}

FootstepPlannerOptions loadFootstepPlannerOptions(const std::string& yaml_path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(yaml_path);
  } catch (const YAML::BadFile&) {
    throw InputError(yaml_path, "cannot read the file");
  } catch (const YAML::Exception& e) {
    throw InputError(yaml_path, "line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  if (!root.IsMap()) throw InputError(yaml_path, "expected a map of footstep planner keys");
  const Reader r(yaml_path, root);
  FootstepPlannerOptions o;

  const std::vector<double> xs = r.list("footsteps/x"), ys = r.list("footsteps/y"), ts = r.list("footsteps/theta");
  if (xs.empty()) r.fail("footsteps/x", "is missing or empty: the footstep set is required");
  if (ys.size() != xs.size()) r.fail("footsteps/y", "must have as many entries as footsteps/x");
  if (ts.size() != xs.size()) r.fail("footsteps/theta", "must have as many entries as footsteps/x");
  for (size_t i = 0; i < xs.size(); ++i) o.footsteps.push_back({xs[i], ys[i], ts[i]});

  r.positive("foot/size/x", &o.foot_size_x);
  r.positive("foot/size/y", &o.foot_size_y);
  r.positive("foot/separation", &o.foot_separation);
  r.get("foot/origin_shift/x", &o.origin_shift_x);
  r.get("foot/origin_shift/y", &o.origin_shift_y);
  r.get("foot/max/step/x", &o.max_step.x);
  r.get("foot/max/step/y", &o.max_step.y);
  r.get("foot/max/step/theta", &o.max_step.theta);
  r.get("foot/max/inverse/step/x", &o.max_inverse_step.x);
  r.get("foot/max/inverse/step/y", &o.max_inverse_step.y);
  r.get("foot/max/inverse/step/theta", &o.max_inverse_step.theta);
  r.get("foot/min_separation", &o.min_separation);
  o.step_range_x = r.list("step_range/x");
  o.step_range_y = r.list("step_range/y");
  if (o.step_range_x.size() != o.step_range_y.size())
    r.fail("step_range/y", "must have as many entries as step_range/x");
  if (!o.step_range_x.empty() && o.step_range_x.size() < 3) r.fail("step_range/x", "needs 3 or more corners");
  r.get("step_cost", &o.step_cost);
  r.get("diff_angle_cost", &o.diff_angle_cost);
  if (o.step_cost < 0) r.fail("step_cost", "must be >= 0");
  if (o.diff_angle_cost < 0) r.fail("diff_angle_cost", "must be >= 0");

  r.get("accuracy/collision_check", &o.collision_check);
  if (o.collision_check < 0 || o.collision_check > 2) r.fail("accuracy/collision_check", "must be 0, 1 or 2");
  r.positive("accuracy/cell_size", &o.cell_size);
  r.get("accuracy/num_angle_bins", &o.num_angle_bins);
  if (o.num_angle_bins < 4 || o.num_angle_bins > 4096) r.fail("accuracy/num_angle_bins", "must be in [4, 4096]");

  r.get("initial_epsilon", &o.initial_epsilon);
  if (!(o.initial_epsilon >= 1)) r.fail("initial_epsilon", "must be >= 1");
  r.positive("search/epsilon_decrease", &o.epsilon_decrease);
  r.positive("allocated_time", &o.allocated_time);
  r.get("search_until_first_solution", &o.search_until_first_solution);
  r.get("search/max_states", &o.max_states);
  if (o.max_states < 1000) r.fail("search/max_states", "must be >= 1000");
  r.get("search/max_expansions", &o.max_expansions);
  if (o.max_expansions < 0) r.fail("search/max_expansions", "must be >= 0 (0: unlimited)");
  r.get("search/max_expansions_retry", &o.max_expansions_retry);
  if (!(o.max_expansions_retry >= 1)) r.fail("search/max_expansions_retry", "must be >= 1 (1: no retry)");
  r.positive("search/heuristic_cell_size", &o.heuristic_cell_size);
  r.get("search/heuristic", &o.use_heuristic);
  r.get("search/refine", &o.refine);
  r.get("coarse_maps/resolution", &o.coarse_maps.resolution);
  if (o.coarse_maps.resolution < 0) r.fail("coarse_maps/resolution", "must be >= 0 (0: none)");
  r.get("coarse_maps/cell_size", &o.coarse_maps.cell_size);
  if (o.coarse_maps.cell_size < 0) r.fail("coarse_maps/cell_size", "must be >= 0 (0: the map's cell)");
  r.get("coarse_maps/num_angle_bins", &o.coarse_maps.num_angle_bins);
  if (o.coarse_maps.num_angle_bins != 0 && (o.coarse_maps.num_angle_bins < 4 || o.coarse_maps.num_angle_bins > 4096))
    r.fail("coarse_maps/num_angle_bins", "must be 0 (accuracy/num_angle_bins) or in [4, 4096]");
  r.get("coarse_maps/max_states", &o.coarse_maps.max_states);
  if (o.coarse_maps.max_states != 0 && o.coarse_maps.max_states < 1000)
    r.fail("coarse_maps/max_states", "must be 0 (search/max_states) or >= 1000");
  if (r.has("coarse_maps/refine")) {
    bool refine = false;
    r.get("coarse_maps/refine", &refine);
    o.coarse_maps.refine = refine ? 1 : 0;
  }
  r.get("goal/tolerance/xy", &o.goal_tolerance_xy);
  r.get("goal/tolerance/yaw", &o.goal_tolerance_yaw);
  if (o.goal_tolerance_xy < 0) r.fail("goal/tolerance/xy", "must be >= 0");
  if (o.goal_tolerance_yaw < 0) r.fail("goal/tolerance/yaw", "must be >= 0");

  if (r.has("body_path/time"))
    r.fail("body_path/time", "is no longer read: RRT-Connect is bounded by body_path/iterations (deterministic)");
  r.get("body_path/iterations", &o.body_path_iterations);
  if (o.body_path_iterations < 1) r.fail("body_path/iterations", "must be >= 1");
  r.get("body_path/seed", &o.body_path_seed);
  r.get("body_path/clearance", &o.body_path_clearance);
  if (o.body_path_clearance < 0) r.fail("body_path/clearance", "must be >= 0");

  r.positive("duration/nominal", &o.step_duration);
  r.positive("duration/min", &o.min_duration);
  r.positive("duration/max_foot_speed", &o.max_foot_speed);

  // The planner ends a plan with the feet side by side: that step must be one it may make.
  if (!o.withinBounds({0.0, o.foot_separation, 0.0}))
    r.fail("foot/separation", "standing side by side is outside foot/max/step, foot/max/inverse/step or step_range");
  if (o.min_separation >= 0)
    for (size_t i = 0; i < o.footsteps.size(); ++i)
      if (!o.withinBounds(o.footsteps[i]))
        r.fail("footsteps", "entry " + std::to_string(i) + " " + str(o.footsteps[i]) +
                                " is outside the step bounds or brings the feet closer than foot/min_separation");
  return o;
}

}  // namespace footstep_planner
