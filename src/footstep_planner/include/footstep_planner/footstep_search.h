// The footstep planner (ROS-free): an anytime search (ARA*, Likhachev et al. 2003: weighted A*
// with a decreasing inflation, each iteration reusing the previous one's states) over a
// discrete footstep set on a DistanceMap. Its heuristic is a 2-D Dijkstra from each goal foot on
// a coarse grid (search/heuristic_cell_size) of the places a foot's centre can be: the path
// distance d of the state's foot to its own goal foot (or the straight line, if longer) and its
// heading error t give the larger of two lower bounds of the cost to go: the lines a d + b t that
// every pair of the lattice's steps obeys, and a table (built with the planner from the set) of
// the least cost of whole step pairs covering (d, t) plus the plan's closing steps (admissible;
// cached while map and goal stay the same, i.e. when re-planning towards the same goal). Bounded
// by a time budget (infinite: none) and, deterministically, by search/max_expansions. The OMPL
// body path (body_path.h, bounded in iterations) is planned alongside and returned. It returns a
// status, never throws at a caller.
//
// Interface contract shared by the node, the CLI and the route follower; the search and the
// footstep set implementation may add fields, not change these.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "footstep_planner/footstep_set.h"
#include "ril_common/grid_map.h"
#include "ril_common/footsteps.h"

namespace footstep_planner {

using ril_common::Foot;
using ril_common::Footstep;
using ril_common::Pose2;

enum class PlanStatus {
  kSolved,           // reached the goal within its tolerance
  kApproximate,      // the goal cannot be reached: the plan ends at the closest reachable stance
  kInfeasibleStart,  // a foot of the start stance overlaps an obstacle (or is off the map)
  kInfeasibleGoal,   // no stance at the goal is free
  kTimeout,          // the budget ran out before any solution
};
const char* toString(PlanStatus status);

// The limit that ended a search before it converged (epsilon 1): PlanResult::limit. A plan
// stopped by one says so whatever its status (solved short of epsilon 1, timeout, approximate),
// in `reason` too, with the epsilon reached.
enum class PlanLimit {
  kNone,        // none: converged, stopped at its first plan as asked, or ended otherwise
  kTime,        // the time budget (allocated_time or the request's)
  kExpansions,  // search/max_expansions (or the request's max_expansions)
  kStates,      // search/max_states
};
// "none", "time_budget", "max_expansions", "max_states"
const char* toString(PlanLimit limit);

struct PlanRequest {
  Pose2 left, right;  // sole poses (l_sole, r_sole) now, both on the ground, in the map's frame
  Pose2 goal;         // body goal: the mid-point of the two soles and their heading
  // The foot that must move first (the stance of a plan taken over mid-walk is fixed), or
  // -1: either.
  int first_foot = -1;  // -1, or int(Foot::kLeft) / int(Foot::kRight)
  double time_budget = -1;  // s; < 0: the options' allocated_time; infinity: no wall-clock limit
  long max_expansions = -1; // < 0: the options' search/max_expansions
};

struct PlanResult {
  PlanStatus status = PlanStatus::kTimeout;
  std::string reason;             // why, for anything but kSolved; for kSolved, the limit that
                                  // stopped the search short of epsilon 1 and the epsilon reached
                                  // (empty: converged)
  PlanLimit limit = PlanLimit::kNone;  // the limit that stopped the search (see PlanLimit)
  std::vector<Footstep> steps;    // in order, durations set, first step from the request's stance
  double cost = 0.0;              // of the returned plan, in the set's step-cost units
  double lattice_cost = 0.0;      // of the search's plan before its refinement off the lattice
                                  // (search/refine; the same as cost without it)
  double epsilon = 0.0;           // heuristic inflation of the returned plan (1: no inflation): its
                                  // cost is within epsilon of the optimum (the last completed
                                  // iteration's; the plan may be a cheaper one the next found)
  double time_to_first = 0.0;     // s, wall time until the first solution
  double time_total = 0.0;        // s, wall time of the whole call
  long expansions = 0;            // states expanded over all iterations
  int solutions = 0;              // improved solutions found
  struct Iteration {
    double time, epsilon, cost;   // s since the call began; inflation; cost of its plan
    long expansions = 0;          // expansions of the call until its end (all iterations so far)
    long states = 0;              // states created until its end
  };
  std::vector<Iteration> iterations;  // every ARA* iteration that ended with a plan, in order
  std::vector<Pose2> body_path;   // the smoothed OMPL body path (empty if OMPL found none)
  std::string body_path_reason;   // why body_path is empty
  // The lattice searched (the set's, or coarse_maps' on a map of coarse cells: footstep_set.h).
  double cell_size = 0;           // m
  int num_angle_bins = 0;
  long max_states = 0;
  bool refine = false;            // the plan refined off the lattice (search/refine)
  Pose2 goal;                     // the goal body pose planned to (another one for kApproximate,
                                  // or a free one within the goal tolerance)
  bool ok() const { return status == PlanStatus::kSolved || status == PlanStatus::kApproximate; }
};

class FootstepPlanner {
 public:
  explicit FootstepPlanner(FootstepPlannerOptions options);
  ~FootstepPlanner();
  FootstepPlanner(FootstepPlanner&&) noexcept;
  FootstepPlanner& operator=(FootstepPlanner&&) noexcept;

  // On a map of coarse cells (options' coarse_maps), the plan of a planner of
  // options().forMap(its resolution), held by this one.
  PlanResult plan(const ril_common::DistanceMap& map, const PlanRequest& request);
  // Builds ahead what plan() builds on its first map of cells `resolution`: the coarse maps'
  // planner and its heuristic tables (~30 ms), outside the plan's time (plan_footsteps).
  void prepareFor(double resolution);
  const FootstepPlannerOptions& options() const { return options_; }

  // The search's heuristic: a lower bound of the cost of any plan to body goal `goal` (as
  // planned to, not replaced by a free stand-in) from a stance whose foot placed last, `last`,
  // is at `sole` on the state grid (kInf: no way for its centre). For tests and benchmarks.
  double costToGoBound(const ril_common::DistanceMap& map, const Pose2& goal, const Pose2& sole, Foot last);

  // The sole poses of a stance standing side by side at body pose `body`.
  Pose2 standingSole(const Pose2& body, Foot foot) const;

 private:
  struct Impl;
  FootstepPlannerOptions options_;
  std::unique_ptr<Impl> impl_;  // precomputed successors, cached heuristic
};

}  // namespace footstep_planner
