// The footstep set and the foot, in the shape of humanoid_navigation's footstep_planner
// configuration (footsteps/x, footsteps/y, footsteps/theta arrays; foot/size, foot/separation,
// foot/origin_shift, foot/max/step/..., step_cost, ...; metres and radians), so that its
// published ASIMO and NAO sets load unchanged; and the options of the search.
//
// A footstep (x, y, theta) is the pose of the swing sole in the frame of the stance sole for a
// LEFT swing foot (y > 0 includes the foot separation, as in humanoid_navigation since its
// "step_range" format); a right swing foot uses it mirrored: (x, -y, -theta).
#pragma once

#include <string>
#include <vector>

#include "ril_common/footsteps.h"

namespace footstep_planner {

struct StepDisplacement {
  double x = 0.0, y = 0.0, theta = 0.0;  // m, m, rad: left swing sole in the stance sole's frame
};

// Every key is documented, with its default, in config/footsteps_humanoid.yaml. Keys not in
// humanoid_navigation's files (goal/..., search/..., body_path/..., duration/...,
// foot/min_separation) are this planner's own; they have defaults so that its files load as
// they are.
struct FootstepPlannerOptions {
  // --- footstep set and step bounds (humanoid_navigation keys) ---
  std::vector<StepDisplacement> footsteps;           // footsteps/x, footsteps/y, footsteps/theta
  double foot_size_x = 0.16, foot_size_y = 0.10;     // foot/size/x, y: the sole rectangle (m)
  double foot_separation = 0.14;                     // foot/separation: soles standing (m)
  double origin_shift_x = 0.02, origin_shift_y = 0;  // foot/origin_shift: rectangle centre in the
                                                     //   sole frame (y mirrored for the right foot)
  StepDisplacement max_step{0.22, 0.28, 0.7};        // foot/max/step/{x,y,theta}
  StepDisplacement max_inverse_step{-0.1, 0.12, -0.4};  // foot/max/inverse/step/{x,y,theta}: minima
  std::vector<double> step_range_x, step_range_y;    // step_range/x, y: optional polygon (x, y)
  double min_separation = -1;  // foot/min_separation: least gap between the feet (m); < 0: unchecked
  double step_cost = 0.1;      // added to each step's length (cost units are metres)
  double diff_angle_cost = 0.0;  // per radian of heading change, in the cost and the heuristic
  // --- discretisation (accuracy/...) ---
  int collision_check = 2;       // accuracy/collision_check: 0 circumcircle, 1 incircle, 2 exact
  double cell_size = 0.01;       // accuracy/cell_size: state grid (m)
  int num_angle_bins = 64;       // accuracy/num_angle_bins
  // --- search (this planner's own keys) ---
  double initial_epsilon = 3.0;     // initial_epsilon: ARA* heuristic inflation of the first search
  double epsilon_decrease = 0.5;    // search/epsilon_decrease: subtracted after each solution
  double allocated_time = 1.0;      // allocated_time: default time budget of a call (s); infinity:
                                    //   no wall-clock limit (max_expansions, max_states bound it)
  bool search_until_first_solution = false;  // search_until_first_solution
  long max_states = 400000;         // search/max_states: memory bound of one search
  long max_expansions = 0;          // search/max_expansions: expansions of one call; 0: unlimited
  double max_expansions_retry = 1;  // search/max_expansions_retry: a search that max_expansions ended
                                    //   without a plan goes on to this many times the limit; 1: no
  double heuristic_cell_size = 0.04;  // search/heuristic_cell_size: 2-D Dijkstra grid (m)
  bool use_heuristic = true;          // search/heuristic: false searches without one (Dijkstra)
  bool refine = false;                // search/refine: refine the plan off the lattice (plan_refinement.h)
  // --- another lattice on maps of coarse cells (own keys, coarse_maps/...; issue 19) ---
  // On a map whose cells are coarse_maps/resolution or larger, the search plans with these in
  // place of accuracy/cell_size, accuracy/num_angle_bins, search/max_states and search/refine
  // (forMap()); maps of finer cells keep the set's own lattice. 0 / -1: the set's own value.
  struct CoarseMaps {
    double resolution = 0;  // coarse_maps/resolution (m); 0: none (every map: the set's lattice)
    double cell_size = 0;   // coarse_maps/cell_size (m); 0: the map's own cell
    int num_angle_bins = 0; // coarse_maps/num_angle_bins; 0: accuracy/num_angle_bins
    long max_states = 0;    // coarse_maps/max_states; 0: search/max_states
    int refine = -1;        // coarse_maps/refine (true 1 / false 0); -1: search/refine
  } coarse_maps;
  // The options a search on a map of cells `resolution` (m) plans with: these, or, on a coarse
  // map, these with coarse_maps applied (and coarse_maps off in the copy).
  FootstepPlannerOptions forMap(double resolution) const;
  // --- goal (own keys) ---
  double goal_tolerance_xy = 0.05;    // goal/tolerance/xy: a free stance this near may stand in (m)
  double goal_tolerance_yaw = 0.2;    // goal/tolerance/yaw (rad)
  // --- body path (own keys) ---
  unsigned body_path_iterations = 5000;  // body_path/iterations: RRT-Connect's bound (the
                                         //   benchmark's and tests' queries need <= 382)
  unsigned body_path_seed = 1;    // body_path/seed: OMPL's RNG seed (deterministic runs)
  double body_path_clearance = 0.0;  // body_path/clearance: extra margin around the footprint (m)
  // --- step durations (own keys; match the walking controller's step_limits.yaml) ---
  double step_duration = 0.5;     // duration/nominal (s)
  double min_duration = 0.3;      // duration/min (s)
  double max_foot_speed = 0.28;   // duration/max_foot_speed (m/s): swing travel / duration

  // The step as the right foot makes it: mirrored.
  static StepDisplacement mirrored(const StepDisplacement& d) { return {d.x, -d.y, -d.theta}; }
  // Is a step (given for the left swing foot, i.e. mirrored already for a right one) within
  // foot/max/..., step_range and foot/min_separation?
  bool withinBounds(const StepDisplacement& left_step) const;
  // The step from the stance sole to the swing foot's new sole as the left foot makes it (a
  // right foot's mirrored): what withinBounds() takes.
  static StepDisplacement stepAsLeft(const ril_common::Pose2& stance, const ril_common::Pose2& swing_sole,
                                     ril_common::Foot swing);
  // The cost of a step (humanoid_navigation's): the swing sole's distance from the stance sole
  // + step_cost + diff_angle_cost |turn|.
  double stepCost(const ril_common::Pose2& stance, const ril_common::Pose2& target) const;
};

// Loads a humanoid_navigation-shaped YAML (see config/): keys nested ("foot: {size: ...}") or
// flat with slashes ("footsteps/x: [...]"), as rosparam reads both. Throws
// ril_common::InputError naming the file and key.
FootstepPlannerOptions loadFootstepPlannerOptions(const std::string& yaml_path);

// The gap between the two foot rectangles (m; negative: overlap), the left sole at `left` and
// the right one at `right`, each rectangle with its (mirrored) origin shift.
double feetGap(const FootstepPlannerOptions& o, const ril_common::Pose2& left,
               const ril_common::Pose2& right);

}  // namespace footstep_planner
