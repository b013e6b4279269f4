// The footstep search's heuristic (private to the library; footstep_search.h describes it and
// FootstepPlanner::costToGoBound() gives it to tests): a 2-D Dijkstra from each goal foot on a
// coarse grid, turned into a lower bound of the cost to go by lines a d + b t and a cover table
// that every pair of the lattice's steps and every plan's closing steps obey.
#pragma once

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include "footstep_planner/collision.h"
#include "footstep_planner/footstep_set.h"
#include "ril_common/grid_map.h"
#include "state_table.h"

namespace footstep_planner {
namespace detail {

// The 2-D Dijkstra heuristic: path distance (m) from the goal's foot centres over a coarse grid
// of the cells a foot centre may occupy (clearance >= the foot's inscribed radius: a necessary
// condition of a free foot, so it never cuts a way off). 16-connected: within 3 % of Euclidean.
struct DistanceField {
  int w = 0, h = 0;
  double ox = 0, oy = 0, cell = 1;
  std::vector<uint8_t> open;  // cell may hold a foot centre
  std::vector<float> dist;    // m; inf: unreachable

  void build(const ril_common::DistanceMap& map, double cell_size, double inscribed);
  bool cellOf(double x, double y, int* ix, int* iy) const;
  // Dijkstra from the seed points (each at its exact distance to its cell's centre).
  void run(const std::vector<std::pair<double, double>>& seeds);
  // Bilinear between cell centres where all four are reached, else the cell's own value.
  double at(double x, double y) const;
};

class FootstepHeuristic {
 public:
  // Builds the lines and the cover table from the lattice's steps (they stay valid for any map
  // and goal). `feet` must outlive the heuristic.
  FootstepHeuristic(const FootstepPlannerOptions& o, const FootChecker& feet, const StateLattice& lattice);

  // The 2-D fields (cached while the map and the goal stay the same) and the goal centres.
  void prepare(const ril_common::DistanceMap& map, const ril_common::Pose2& goal);
  // The prepared heuristic of a state whose foot placed last, `foot`, is at `sole` (kInf: no
  // way for its centre).
  double bound(const ril_common::Pose2& sole, ril_common::Foot foot, const ril_common::Pose2& goal) const;
  // The same with cos and sin of sole.yaw given (the lattice's tabled headings).
  double bound(const ril_common::Pose2& sole, ril_common::Foot foot, const ril_common::Pose2& goal, double c, double s) const {
    return boundAt(feet_.centre(sole, foot, c, s), sole, foot, goal);
  }
  // Whether a foot's centre at `sole` has a way to its goal.
  bool reachable(const ril_common::Pose2& sole, ril_common::Foot foot) const;
  const DistanceField& field(ril_common::Foot foot) const { return field_[int(foot)]; }

 private:
  // Two steps (the other foot, then the one placed last again): the latter's centre moves by d
  // and turns by t, at a cost.
  struct Pair {
    double d, t, cost;
  };
  struct Line {
    double a, b, excess;
  };
  // One way a plan ends (buildCover()): cost >= fixed + max(minimum, dc - sr - less).
  struct Ending {
    double turn, fixed, minimum, less, reach;
  };
  struct Endings {
    std::array<Ending, 3> kinds;
    int dc_max;  // kCoverCell cells: no ending moves a centre farther
  };
  struct StepExtent {
    double l_min, l_max, turn_max;  // the lattice's steps: length (sole to sole), |turn|
  };
  static constexpr double kCoverCell = 0.01, kCoverDistance = 15.0;  // m: the cover table's cells, extent

  double boundAt(const ril_common::Pose2& centre, const ril_common::Pose2& sole, ril_common::Foot foot, const ril_common::Pose2& goal) const;
  Pair pairOf(ril_common::Foot last, const ril_common::Pose2& from, const ril_common::Pose2& mid, const ril_common::Pose2& to) const;
  std::vector<StepDisplacement> closingSamples() const;
  void collectPairs(const StateLattice& lattice, std::vector<Pair>* pairs, std::vector<Pair>* closings) const;
  void fitLines(const std::vector<Pair>& pairs, const std::vector<Pair>& closings);
  void buildCover(const StateLattice& lattice, const std::vector<Pair>& pairs);
  std::vector<std::array<double, 3>> pairClasses(const std::vector<Pair>& pairs) const;
  std::vector<double> pairCover(const std::vector<std::array<double, 3>>& classes) const;
  static StepExtent stepExtent(const StateLattice& lattice, const FootstepPlannerOptions& o);
  Endings endings(const StateLattice& lattice) const;
  void fillCover(const std::vector<double>& psi, const Endings& ends);
  double coverBound(double d, double t) const;

  const FootstepPlannerOptions& o_;
  const FootChecker& feet_;
  std::vector<Line> lines_;    // see fitLines()
  int cover_nd_ = 0, cover_nt_ = 0;
  double cover_turn_ = 1;      // rad: the cover table's turn cells
  std::vector<float> cover_;   // see buildCover()

  // Valid while the map and the goal stance stay the same.
  DistanceField field_[2];  // per foot: to its own goal centre
  uint64_t field_map_ = 0;
  ril_common::Pose2 field_goal_{kInf, kInf, kInf};
  ril_common::Pose2 goal_centre_[2];  // the goal soles' foot centres
};

}  // namespace detail
}  // namespace footstep_planner
