#include "footstep_heuristic.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <queue>

namespace footstep_planner {
namespace detail {

using ril_common::compose;
using ril_common::wrapAngle;

namespace {

const double kGridStraightness = std::cos(std::atan(0.5) / 2);

uint64_t hashMap(const ril_common::OccupancyGrid& g) {
  uint64_t h = 1469598103934665603ull;
  const auto mix = [&](const void* p, size_t n) {
    const auto* b = static_cast<const unsigned char*>(p);
    for (size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 1099511628211ull;
  };
  mix(&g.width, sizeof g.width), mix(&g.height, sizeof g.height), mix(&g.resolution, sizeof g.resolution);
  mix(&g.origin_x, sizeof g.origin_x), mix(&g.origin_y, sizeof g.origin_y);
  mix(g.cells.data(), g.cells.size());
  return h;
}

}  // namespace

// ---- DistanceField ----

void DistanceField::build(const ril_common::DistanceMap& map, double cell_size, double inscribed) {
  const ril_common::OccupancyGrid& g = map.grid();
  cell = cell_size;
  ox = g.origin_x, oy = g.origin_y;
  w = std::max(1, int(std::ceil(g.width * g.resolution / cell)));
  h = std::max(1, int(std::ceil(g.height * g.resolution / cell)));
  open.assign(size_t(w) * h, 0);
  // Any point of a coarse cell is within half its diagonal of the centre, whose distance is
  // looked up at the fine cell holding it (another half fine diagonal off).
  const double margin = cell * M_SQRT1_2 + g.resolution * M_SQRT1_2;
  // That margin alone exceeds the foot's inscribed radius on coarse maps (5 cm cells: 0.071 m
  // against the ASIMO foot's 0.05), where it opened every cell, walls included, and the distance
  // went through them (issue 19: the search's first plan on a 10 m x 6 m map at 5 cm took
  // seconds, lost at the walls). A foot's centre cannot lie in an obstacle either: a coarse cell
  // that only obstacle cells cover is closed.
  const auto covered = [&](int ix, int iy) {
    const double x0 = ox + ix * cell - g.origin_x, y0 = oy + iy * cell - g.origin_y;
    const int fx0 = std::max(0, int(std::floor(x0 / g.resolution + 1e-9)));
    const int fy0 = std::max(0, int(std::floor(y0 / g.resolution + 1e-9)));
    const int fx1 = std::min(g.width, int(std::ceil((x0 + cell) / g.resolution - 1e-9)));
    const int fy1 = std::min(g.height, int(std::ceil((y0 + cell) / g.resolution - 1e-9)));
    for (int fy = fy0; fy < fy1; ++fy)
      for (int fx = fx0; fx < fx1; ++fx)
        if (!ril_common::OccupancyGrid::isObstacle(g.at(fx, fy))) return false;
    return true;  // (a cell beyond the map's edge holds no foot either)
  };
  for (int iy = 0; iy < h; ++iy)
    for (int ix = 0; ix < w; ++ix) {
      const double x = std::min(ox + (ix + 0.5) * cell, g.origin_x + (g.width - 0.5) * g.resolution);
      const double y = std::min(oy + (iy + 0.5) * cell, g.origin_y + (g.height - 0.5) * g.resolution);
      open[size_t(iy) * w + ix] = map.distance(x, y) + margin >= inscribed && !covered(ix, iy);
    }
}

bool DistanceField::cellOf(double x, double y, int* ix, int* iy) const {
  *ix = int(std::floor((x - ox) / cell)), *iy = int(std::floor((y - oy) / cell));
  return *ix >= 0 && *iy >= 0 && *ix < w && *iy < h;
}

void DistanceField::run(const std::vector<std::pair<double, double>>& seeds) {
  dist.assign(size_t(w) * h, std::numeric_limits<float>::infinity());
  using Item = std::pair<float, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  for (const auto& [x, y] : seeds) {
    int ix, iy;
    if (!cellOf(x, y, &ix, &iy) || !open[size_t(iy) * w + ix]) continue;
    const float d = float(std::hypot(x - (ox + (ix + 0.5) * cell), y - (oy + (iy + 0.5) * cell)));
    if (d < dist[size_t(iy) * w + ix]) dist[size_t(iy) * w + ix] = d, queue.push({d, iy * w + ix});
  }
  static const int kMoves[16][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {1, -1}, {-1, 1}, {-1, -1},
                                    {2, 1}, {2, -1}, {-2, 1}, {-2, -1}, {1, 2}, {1, -2}, {-1, 2}, {-1, -2}};
  float lengths[16];
  for (int k = 0; k < 16; ++k) lengths[k] = float(cell * std::hypot(kMoves[k][0], kMoves[k][1]));
  while (!queue.empty()) {
    const auto [d, i] = queue.top();
    queue.pop();
    if (d > dist[i]) continue;
    const int ix = i % w, iy = i / w;
    for (int k = 0; k < 16; ++k) {
      const int dx = kMoves[k][0], dy = kMoves[k][1], nx = ix + dx, ny = iy + dy;
      if (nx < 0 || ny < 0 || nx >= w || ny >= h || !open[size_t(ny) * w + nx]) continue;
      // Diagonal and knight moves must not cut a blocked corner: the two cells they cross.
      if (k >= 4 && k < 8 && (!open[size_t(iy) * w + nx] || !open[size_t(ny) * w + ix])) continue;
      if (k >= 8 && (!open[size_t(iy + dy / 2) * w + ix + dx / 2] ||
                     !open[size_t(ny - dy / 2) * w + nx - dx / 2]))
        continue;
      const float nd = d + lengths[k];
      if (nd < dist[size_t(ny) * w + nx]) dist[size_t(ny) * w + nx] = nd, queue.push({nd, ny * w + nx});
    }
  }
}

double DistanceField::at(double x, double y) const {
  int ix, iy;
  if (!cellOf(x, y, &ix, &iy)) return kInf;
  const double own = dist[size_t(iy) * w + ix];
  const double fx = (x - ox) / cell - 0.5, fy = (y - oy) / cell - 0.5;
  const int x0 = int(std::floor(fx)), y0 = int(std::floor(fy));
  if (x0 < 0 || y0 < 0 || x0 + 1 >= w || y0 + 1 >= h) return own;
  const double tx = fx - x0, ty = fy - y0;
  const double a = dist[size_t(y0) * w + x0], b = dist[size_t(y0) * w + x0 + 1];
  const double c = dist[size_t(y0 + 1) * w + x0], d = dist[size_t(y0 + 1) * w + x0 + 1];
  if (!std::isfinite(a + b + c + d)) return own;
  return (1 - ty) * ((1 - tx) * a + tx * b) + ty * ((1 - tx) * c + tx * d);
}

// ---- the bounds: lines and cover table ----

// Both bounds from the pairs of steps: the lattice's (each heading bin's snapped steps) and the
// closing ones (any step within the bounds to the goal, then the feet side by side; sampled).
FootstepHeuristic::FootstepHeuristic(const FootstepPlannerOptions& o, const FootChecker& feet,
                                     const StateLattice& lattice)
    : o_(o), feet_(feet) {
  std::vector<Pair> pairs, closings;
  collectPairs(lattice, &pairs, &closings);
  fitLines(pairs, closings);
  buildCover(lattice, pairs);
}

FootstepHeuristic::Pair FootstepHeuristic::pairOf(ril_common::Foot last, const ril_common::Pose2& from, const ril_common::Pose2& mid,
                                                  const ril_common::Pose2& to) const {
  const ril_common::Pose2 a = feet_.centre(from, last), b = feet_.centre(to, last);
  return {std::hypot(b.x - a.x, b.y - a.y), std::abs(wrapAngle(to.yaw - from.yaw)),
          o_.stepCost(from, mid) + o_.stepCost(mid, to)};
}

// Closing steps: a grid over the bounds box (the step_range polygon and foot/min_separation
// checked), corners included.
std::vector<StepDisplacement> FootstepHeuristic::closingSamples() const {
  std::vector<StepDisplacement> closing;
  const int kSamples = 8;
  const auto lerp = [&](double lo, double hi, int n) { return lo + (hi - lo) * n / kSamples; };
  for (int i = 0; i <= kSamples; ++i)
    for (int j = 0; j <= kSamples; ++j)
      for (int k = 0; k <= kSamples; ++k) {
        const StepDisplacement d{lerp(o_.max_inverse_step.x, o_.max_step.x, i),
                                 lerp(o_.max_inverse_step.y, o_.max_step.y, j),
                                 lerp(o_.max_inverse_step.theta, o_.max_step.theta, k)};
        if (o_.withinBounds(d)) closing.push_back(d);
      }
  return closing;
}

// The lattice's pairs and the closing pairs, from every heading bin of either last foot.
void FootstepHeuristic::collectPairs(const StateLattice& lattice, std::vector<Pair>* pairs,
                                     std::vector<Pair>* closings) const {
  const std::vector<StepDisplacement> closing = closingSamples();
  for (int f = 0; f < 2; ++f) {
    const ril_common::Foot last = ril_common::Foot(f), other = ril_common::other(last);
    const double side = last == ril_common::Foot::kLeft ? 1 : -1;  // the last foot stands on this side of the other
    for (int b = 0; b < o_.num_angle_bins; ++b) {
      const ril_common::Pose2 from = lattice.cellPose(0, 0, b);
      for (const Successor& s1 : lattice.steps(last, b)) {
        const int b1 = lattice.wrapBin(b + s1.dbin);
        const ril_common::Pose2 mid = lattice.cellPose(s1.dix, s1.diy, b1);
        for (const Successor& s2 : lattice.steps(other, b1)) {
          const ril_common::Pose2 to = lattice.cellPose(s1.dix + s2.dix, s1.diy + s2.diy, lattice.wrapBin(b1 + s2.dbin));
          pairs->push_back(pairOf(last, from, mid, to));
        }
      }
      for (const StepDisplacement& d : closing) {
        const StepDisplacement m = last == ril_common::Foot::kLeft ? FootstepPlannerOptions::mirrored(d) : d;
        const ril_common::Pose2 mid = compose(from, {m.x, m.y, m.theta});
        closings->push_back(pairOf(last, from, mid, compose(mid, {0, side * o_.foot_separation, 0})));
      }
    }
  }
}

// The lines (a, b) of the heuristic. Two steps (the other foot, then the one placed last
// again) move the latter's centre by some distance d and turn it by t: every such pair of the
// lattice and every closing pair costs at least a d + b t (a closing pair less the line's
// excess). The cost to go from a state is at least a (path distance of its foot's centre to that
// foot's goal centre) + b |heading error to the goal|, for each line: its heading-aware
// heuristic. Slopes a from the steepest the pairs allow down to 0, each with its largest b.
void FootstepHeuristic::fitLines(const std::vector<Pair>& pairs, const std::vector<Pair>& closings) {
  double a_max = kInf;
  for (const Pair& p : pairs)
    if (p.d > 1e-9) a_max = std::min(a_max, p.cost / p.d);
  if (!std::isfinite(a_max)) a_max = 0;
  lines_.clear();
  for (const double f : {1.0, 0.9, 0.75, 0.5, 0.0}) {
    const double a = f * a_max;
    double b = kInf;
    for (const Pair& p : pairs)
      if (p.t > 1e-9) b = std::min(b, (p.cost - a * p.d) / p.t);
    b = std::isfinite(b) ? std::max(0.0, b) : 0.0;
    double excess = 0;  // the last pair may be a closing one: allowed to beat the line by this
    for (const Pair& p : closings) excess = std::max(excess, a * p.d + b * p.t - p.cost);
    lines_.push_back({a, b, excess});
  }
}

// The cover table: cover[D][T] (D in kCoverCell, T in cover_turn cells) is a lower bound of the
// cost of every step sequence that ends the plan from a state whose last foot's centre is at
// least D from its goal centre and must turn at least T. Such a sequence is k >= 0 pairs of
// the lattice (the other foot, then this one: their displacements d_i and turns t_i add up to
// at least D and T) and then either
//   - a closing pair (the other foot to its goal sole, this one beside it), moving this foot by
//     d_c <= its reach, turning it by t_c <= the bounds' largest turn, at a cost of at least
//     2 step_cost + separation + max(r_min, d_c - 2 |shift| sin(t_c / 2) - separation): the
//     first step is at least r_min long (the bounds' nearest point) and, by the triangle
//     inequality, at least the sole's travel less the separation, which is at least the centre's
//     travel less the turned origin shift; or
//   - if the pairs brought this foot exactly onto its goal sole, one step of the other foot
//     beside it: exactly separation + step_cost.
// A dynamic programme over the pairs' (d_i, t_i) rounded up to the table's cells gives the
// least cost of covering (D, T); looked up at (D, T) rounded down, it stays a lower bound.
// This captures what the lines miss: steps come whole (the last metre costs a whole pair)
// and a plan ends with a closing pair.
void FootstepHeuristic::buildCover(const StateLattice& lattice, const std::vector<Pair>& pairs) {
  // Turns in heading bins, but no finer than pi / 64 (a set with thousands of bins must not
  // make the table huge): rounded up for the pairs, down for the look-up, any cell is a bound.
  cover_turn_ = std::max(lattice.binWidth(), M_PI / 64);
  cover_nt_ = int(std::ceil(M_PI / cover_turn_ - 1e-9)) + 1;  // |heading error| <= pi
  cover_nd_ = int(std::ceil(kCoverDistance / kCoverCell)) + 1;
  fillCover(pairCover(pairClasses(pairs)), endings(lattice));
}

// Pair classes (d, t) rounded up, the cheapest of each, dominated ones dropped.
std::vector<std::array<double, 3>> FootstepHeuristic::pairClasses(const std::vector<Pair>& pairs) const {
  std::vector<std::array<double, 3>> classes;
  std::map<std::pair<int, int>, double> best;
  for (const Pair& p : pairs) {
    const int dd = int(std::ceil(p.d / kCoverCell - 1e-9)), dt = int(std::ceil(p.t / cover_turn_ - 1e-9));
    if (dd <= 0 && dt <= 0) continue;  // moves and turns nothing: never helps to cover
    auto it = best.find({dd, dt});
    if (it == best.end()) best[{dd, dt}] = p.cost;
    else it->second = std::min(it->second, p.cost);
  }
  for (const auto& [k, c] : best) {
    bool dominated = false;
    for (const auto& [k2, c2] : best)
      if ((k2 != k) && k2.first >= k.first && k2.second >= k.second && c2 <= c) { dominated = true; break; }
    if (!dominated) classes.push_back({double(k.first), double(k.second), c});
  }
  return classes;
}

// psi[D][T]: the least cost of lattice pairs (only) covering (D, T).
std::vector<double> FootstepHeuristic::pairCover(const std::vector<std::array<double, 3>>& classes) const {
  const int nd = cover_nd_, nt = cover_nt_;
  std::vector<double> psi(size_t(nd) * nt, kInf);
  psi[0] = 0;
  for (int d = 0; d < nd; ++d)
    for (int t = 0; t < nt; ++t) {
      if (d == 0 && t == 0) continue;
      double v = kInf;
      for (const auto& c : classes)
        v = std::min(v, c[2] + psi[size_t(std::max(0, d - int(c[0]))) * nt + std::max(0, t - int(c[1]))]);
      psi[size_t(d) * nt + t] = v;
    }
  return psi;
}

FootstepHeuristic::StepExtent FootstepHeuristic::stepExtent(const StateLattice& lattice,
                                                           const FootstepPlannerOptions& o) {
  StepExtent e{kInf, 0, 0};
  for (const ril_common::Foot f : {ril_common::Foot::kLeft, ril_common::Foot::kRight})
    for (int b = 0; b < o.num_angle_bins; ++b)
      for (const Successor& st : lattice.steps(f, b)) {
        const double l = std::hypot(st.dix, st.diy) * o.cell_size;
        e.l_min = std::min(e.l_min, l), e.l_max = std::max(e.l_max, l);
        e.turn_max = std::max(e.turn_max, std::abs(wrapAngle(st.dbin * lattice.binWidth())));
      }
  if (!std::isfinite(e.l_min)) e.l_min = 0;
  return e;
}

// The end of a plan moves this foot's centre by dc and turns it by at most a turn of its
// kind; its cost is at least (sr: the origin shift turned by that much, a centre travels at
// most its sole's travel + sr):
//  A  the closing pair from a state whose last foot is this one: the other foot to its goal
//     (a step within the bounds, >= r_min long and, by the triangle inequality, >= this sole's
//     travel - separation), this one beside it (exactly separation); turn <= tmax;
//  B' the closing from the state one step later, the other foot placed last by a lattice step
//     (length >= l_min) exactly on its goal: this foot beside it, nothing follows; the sole
//     travels <= that step + separation, turns <= turn_max;
//  B  as B', the other foot placed anywhere: this foot to its goal (a bounded step, <= r_max),
//     the other beside it; the sole travels <= l_max + r_max, turns <= turn_max + tmax.
// The closing steps' bounds are the left swing box (the right foot's is its mirror image).
FootstepHeuristic::Endings FootstepHeuristic::endings(const StateLattice& lattice) const {
  const double xlo = o_.max_inverse_step.x, xhi = o_.max_step.x, ylo = o_.max_inverse_step.y, yhi = o_.max_step.y;
  const double tmax = std::max(std::abs(o_.max_step.theta), std::abs(o_.max_inverse_step.theta));
  const double sep = o_.foot_separation, sc = o_.step_cost, shift = std::hypot(o_.origin_shift_x, o_.origin_shift_y);
  const auto gap = [](double lo, double hi) { return lo > 0 ? lo : hi < 0 ? -hi : 0.0; };
  const double r_min = std::hypot(gap(xlo, xhi), gap(ylo, yhi));
  double r_max = 0, reach_a = 0;  // longest bounded step; sole travel of closing A
  for (const double x : {xlo, xhi})
    for (const double y : {ylo, yhi})
      r_max = std::max(r_max, std::hypot(x, y)), reach_a = std::max(reach_a, std::hypot(x, y - sep));
  reach_a += 2 * sep * std::sin(std::min(tmax, M_PI) / 2);
  const StepExtent s = stepExtent(lattice, o_);
  return {{{{tmax, 2 * sc + sep, r_min, sep, reach_a},
            {s.turn_max, 2 * sc + sep, s.l_min, sep, s.l_max + sep},
            {s.turn_max + tmax, 3 * sc + sep, s.l_min + r_min, 0, s.l_max + r_max}}},
          int(std::ceil((s.l_max + r_max + 2 * shift) / kCoverCell)) + 1};
}

// cover[D][T]: the cheapest of the pairs covering all of (D, T) then the other foot beside this
// one, and of pairs covering part of it then an ending covering the rest.
void FootstepHeuristic::fillCover(const std::vector<double>& psi, const Endings& ends) {
  const int nd = cover_nd_, nt = cover_nt_;
  const double sep = o_.foot_separation, sc = o_.step_cost, shift = std::hypot(o_.origin_shift_x, o_.origin_shift_y);
  cover_.assign(size_t(nd) * nt, 0.0f);
  for (int d = 0; d < nd; ++d)
    for (int t = 0; t < nt; ++t) {
      // Pairs that bring this foot exactly onto its goal sole, then the other foot beside it.
      double v = psi[size_t(d) * nt + t] + sep + sc;
      for (const Ending& e : ends.kinds) {
        // Its bound shrinks and psi's part does not grow with the turn: at its largest turn.
        const int tc = int(std::ceil(e.turn / cover_turn_ - 1e-9));
        const double sr = 2 * shift * std::sin(std::min(M_PI, tc * cover_turn_) / 2);
        for (int dc = 0; dc <= std::min(d, ends.dc_max); ++dc) {
          // The least cost over the cell (dc - 1, dc] (the pairs' part is rounded up above); an
          // ending may travel farther than d is left, but its bound only grows with dc.
          const double dl = std::max(0, dc - 1) * kCoverCell;
          if (dl > e.reach + sr) break;
          v = std::min(v, psi[size_t(d - dc) * nt + std::max(0, t - tc)] + e.fixed + std::max(e.minimum, dl - sr - e.less));
        }
      }
      cover_[size_t(d) * nt + t] = float(v * (1 - 1e-6));  // float rounding stays below
    }
}

// The cover table's bound at distance d (m) and heading error t (rad); beyond the table its
// last row (the bound is monotone in d).
double FootstepHeuristic::coverBound(double d, double t) const {
  const int id = std::min(cover_nd_ - 1, int(std::floor(std::max(0.0, d) / kCoverCell)));
  const int it = std::min(cover_nt_ - 1, int(std::floor(std::max(0.0, t) / cover_turn_ + 1e-9)));
  return cover_[size_t(id) * cover_nt_ + it];
}

// ---- per map and goal ----

void FootstepHeuristic::prepare(const ril_common::DistanceMap& map, const ril_common::Pose2& goal) {
  const uint64_t map_hash = hashMap(map.grid());
  const bool same_goal = goal.x == field_goal_.x && goal.y == field_goal_.y && goal.yaw == field_goal_.yaw;
  for (const ril_common::Foot f : {ril_common::Foot::kLeft, ril_common::Foot::kRight}) goal_centre_[int(f)] = feet_.centre(standingSoleOf(o_, goal, f), f);
  if (map_hash == field_map_ && same_goal && !field_[0].dist.empty()) return;
  field_[0].build(map, std::max(o_.heuristic_cell_size, map.grid().resolution), feet_.inscribedRadius());
  field_[1] = field_[0];
  for (const ril_common::Foot f : {ril_common::Foot::kLeft, ril_common::Foot::kRight}) field_[int(f)].run({{goal_centre_[int(f)].x, goal_centre_[int(f)].y}});
  field_map_ = map_hash;
  field_goal_ = goal;
}

// Admissible: below the cost to go. d bounds the path distance of the last foot's centre to
// its goal centre from below: the 2-D Dijkstra's distance shrunk by the 16-connected grid's
// largest overestimate of a straight line (half the 26.6 degrees between its neighbouring
// moves: 2.7 %) and by one coarse cell (seeding, interpolation), or the straight line, whichever
// is longer; t is the heading error. The bound is the larger of the cover table's (buildCover())
// and the lines' (fitLines()). search/heuristic false: 0 (Dijkstra), for tests and benchmarks.
// Like the reference planner, the lattice lets a foot step over an obstacle too thin to stand
// on; the 2-D distance goes around it, so it is a lower bound only where no such obstacle lies
// across every shorter way (a band the feet could straddle: a few centimetres with these sets).
double FootstepHeuristic::bound(const ril_common::Pose2& sole, ril_common::Foot foot, const ril_common::Pose2& goal) const {
  return boundAt(feet_.centre(sole, foot), sole, foot, goal);
}

double FootstepHeuristic::boundAt(const ril_common::Pose2& c, const ril_common::Pose2& sole, ril_common::Foot foot,
                                  const ril_common::Pose2& goal) const {
  const DistanceField& f = field_[int(foot)];
  const double raw = f.at(c.x, c.y);
  if (!std::isfinite(raw)) return kInf;
  if (!o_.use_heuristic) return 0;
  const ril_common::Pose2& g = goal_centre_[int(foot)];
  const double d = std::max({0.0, raw * kGridStraightness - f.cell, std::hypot(g.x - c.x, g.y - c.y)});
  const double t = std::abs(wrapAngle(goal.yaw - sole.yaw));
  double h = coverBound(d, t);
  for (const Line& l : lines_) h = std::max(h, l.a * d + l.b * t - l.excess);
  return h;
}

bool FootstepHeuristic::reachable(const ril_common::Pose2& sole, ril_common::Foot foot) const {
  const ril_common::Pose2 c = feet_.centre(sole, foot);
  return std::isfinite(field_[int(foot)].at(c.x, c.y));
}

}  // namespace detail
}  // namespace footstep_planner
