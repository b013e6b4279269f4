#include "footstep_planner/footstep_search.h"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <array>
#include <queue>

#include "footstep_planner/body_path.h"
#include "footstep_planner/collision.h"
#include "footstep_planner/plan_refinement.h"

namespace footstep_planner {

using ode_humanoid_sim::compose;
using ode_humanoid_sim::wrapAngle;

const char* toString(PlanStatus status) {
  switch (status) {
    case PlanStatus::kSolved: return "solved";
    case PlanStatus::kApproximate: return "approximate";
    case PlanStatus::kInfeasibleStart: return "infeasible start";
    case PlanStatus::kInfeasibleGoal: return "infeasible goal";
    case PlanStatus::kTimeout: return "timeout";
  }
  return "?";
}

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
const double kGridStraightness = std::cos(std::atan(0.5) / 2);
using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point since) { return std::chrono::duration<double>(Clock::now() - since).count(); }

std::string fmt(const char* f, double a, double b = 0, double c = 0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, f, a, b, c);
  return buf;
}

// The 2-D Dijkstra heuristic: path distance (m) from the goal's foot centres over a coarse grid
// of the cells a foot centre may occupy (clearance >= the foot's inscribed radius: a necessary
// condition of a free foot, so it never cuts a way off). 16-connected: within 3 % of Euclidean.
struct DistanceField {
  int w = 0, h = 0;
  double ox = 0, oy = 0, cell = 1;
  std::vector<uint8_t> open;  // cell may hold a foot centre
  std::vector<float> dist;    // m; inf: unreachable

  void build(const DistanceMap& map, double cell_size, double inscribed) {
    const OccupancyGrid& g = map.grid();
    cell = cell_size;
    ox = g.origin_x, oy = g.origin_y;
    w = std::max(1, int(std::ceil(g.width * g.resolution / cell)));
    h = std::max(1, int(std::ceil(g.height * g.resolution / cell)));
    open.assign(size_t(w) * h, 0);
    // Any point of a coarse cell is within half its diagonal of the centre, whose distance is
    // looked up at the fine cell holding it (another half fine diagonal off).
    const double margin = cell * M_SQRT1_2 + g.resolution * M_SQRT1_2;
    for (int iy = 0; iy < h; ++iy)
      for (int ix = 0; ix < w; ++ix) {
        const double x = std::min(ox + (ix + 0.5) * cell, g.origin_x + (g.width - 0.5) * g.resolution);
        const double y = std::min(oy + (iy + 0.5) * cell, g.origin_y + (g.height - 0.5) * g.resolution);
        open[size_t(iy) * w + ix] = map.distance(x, y) + margin >= inscribed;
      }
  }
  bool cellOf(double x, double y, int* ix, int* iy) const {
    *ix = int(std::floor((x - ox) / cell)), *iy = int(std::floor((y - oy) / cell));
    return *ix >= 0 && *iy >= 0 && *ix < w && *iy < h;
  }
  // Dijkstra from the seed points (each at its exact distance to its cell's centre).
  void run(const std::vector<std::pair<double, double>>& seeds) {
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
  // Bilinear between cell centres where all four are reached, else the cell's own value.
  double at(double x, double y) const {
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
};

uint64_t hashMap(const OccupancyGrid& g) {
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

struct Successor {
  int dix, diy, dbin;
  double cost;
};

// 24 bytes: the search's memory is mostly these (and 4-byte slots of the state index, 16-byte
// open list entries).
struct Node {
  enum Flag : uint8_t { kRight = 1, kFree = 2, kOpen = 4, kClosed = 8, kIncons = 16 };
  double g = kInf;
  float h = std::numeric_limits<float>::infinity();
  int32_t parent = -1;
  uint16_t ix = 0, iy = 0, bin = 0;
  int8_t start = -1;  // >= 0: a start state (its pose is the request's sole, not a cell centre)
  // kRight: the foot this state placed last (the stance of the next step) is the right one;
  // kFree: not a colliding placement (those are kept so that they are not checked again);
  // kOpen: in OPEN; kClosed: expanded in this iteration; kIncons: improved after that (INCONS).
  uint8_t flags = 0;

  Foot foot() const { return flags & kRight ? Foot::kRight : Foot::kLeft; }
  bool is(Flag f) const { return flags & f; }
  void set(Flag f, bool on) { flags = on ? uint8_t(flags | f) : uint8_t(flags & ~f); }
};
static_assert(sizeof(Node) == 24, "Node grew");

uint64_t stateKey(int ix, int iy, int bin, Foot foot) {
  return (uint64_t(ix) << 29) | (uint64_t(iy) << 13) | (uint64_t(bin) << 1) | uint64_t(foot);
}

// Open addressing map from a lattice state's key to its node, holding only the node's index
// (the key is the node's own: comparing it touches the node, which the caller reads next).
class StateTable {
 public:
  void clear() {
    slots_.assign(1 << 16, -1);
    size_ = 0;
  }
  // The slot of `key`: the index of its node, or -1 (then the caller stores one: inserted).
  template <typename KeyOf>
  int32_t* find(uint64_t key, const KeyOf& key_of) {
    if (2 * (size_ + 1) > slots_.size()) grow(key_of);
    size_t i = slot(key);
    while (slots_[i] >= 0 && key_of(slots_[i]) != key) i = (i + 1) & (slots_.size() - 1);
    if (slots_[i] < 0) ++size_;
    return &slots_[i];
  }

  // Cache hints ahead of find(): the slot of `key`, then the node it holds (if it is filled by
  // then). The search asks for a state's 10-20 successors at once: their lookups, each a cache
  // miss into tables of megabytes, overlap instead of waiting for each other.
  void prefetchSlot(uint64_t key) const { __builtin_prefetch(&slots_[slot(key)]); }
  template <typename T>
  void prefetchNode(uint64_t key, const T* nodes) const {
    const int32_t v = slots_[slot(key)];
    if (v >= 0) __builtin_prefetch(nodes + v);
  }

 private:
  size_t slot(uint64_t key) const { return (key * 0x9E3779B97F4A7C15ull >> 20) & (slots_.size() - 1); }
  template <typename KeyOf>
  void grow(const KeyOf& key_of) {
    std::vector<int32_t> old(slots_.size() * 2, -1);
    old.swap(slots_);
    for (const int32_t v : old) {
      if (v < 0) continue;
      size_t i = slot(key_of(v));
      while (slots_[i] >= 0) i = (i + 1) & (slots_.size() - 1);
      slots_[i] = v;
    }
  }
  std::vector<int32_t> slots_;
  size_t size_ = 0;
};

// An entry of the open list: f = g + eps h when pushed, g (ties go to the larger), the node
// (then to the older). A node improved again gets a new entry; the old one, popped later, is
// skipped (the node is no longer open): no decrease-key, and the heap holds its keys itself
// instead of reading scattered nodes at every comparison.
struct OpenEntry {
  double f;
  float g;
  int32_t node;
};
// std::push_heap keeps the largest on top: "less" is "comes later". A function object, so that
// the heap's code inlines it (a function pointer is called at every comparison).
struct Later {
  bool operator()(const OpenEntry& a, const OpenEntry& b) const {
    if (a.f != b.f) return a.f > b.f;
    if (a.g != b.g) return a.g < b.g;
    return a.node > b.node;
  }
};
constexpr Later later;

// The sole of `foot` standing side by side with the other at body pose `body`.
Pose2 standingSoleOf(const FootstepPlannerOptions& o, const Pose2& body, Foot foot) {
  const double half = o.foot_separation / 2;
  return compose(body, {0, foot == Foot::kLeft ? half : -half, 0});
}

Pose2 bodyOf(const Pose2& left, const Pose2& right) {
  return {(left.x + right.x) / 2, (left.y + right.y) / 2,
          wrapAngle(right.yaw + wrapAngle(left.yaw - right.yaw) / 2)};
}

// One plan() call: its clock, time budget and result so far.
struct PlanCall {
  Clock::time_point t0 = Clock::now();
  double budget = 0;  // s
  PlanResult result;
  PlanResult finish(PlanStatus status, std::string reason) {
    result.status = status;
    result.reason = std::move(reason);
    result.time_total = seconds(t0);
    return result;
  }
};

}  // namespace

struct FootstepPlanner::Impl {
  const FootstepPlannerOptions& o;
  long max_expansions = 0;  // of the call under way (the request's, else the options')
  FootChecker feet;
  double bin_width;
  struct Line {
    double a, b, excess;
  };
  std::vector<Line> lines;  // see boundLines()
  static constexpr double kCoverCell = 0.01, kCoverDistance = 15.0;  // m: the cover table's cells, extent
  int cover_nd = 0, cover_nt = 0;
  double cover_turn = 1;      // rad: the cover table's turn cells
  std::vector<float> cover;   // see buildCover()
  double reach;               // farthest step within the bounds (m)
  int depth = 0;              // > 0: planning to a stand-in for an unreachable goal
  // table[foot][bin]: the set's steps from a stance `foot` at heading bin, in cells.
  std::vector<std::vector<Successor>> table[2];

  // Cached heuristic: valid while the map and the goal stance stay the same.
  DistanceField field[2];  // per foot: to its own goal centre
  uint64_t field_map = 0;
  Pose2 field_goal{kInf, kInf, kInf};

  // Search state.
  const DistanceMap* map = nullptr;
  StateTable index;
  std::vector<Node> nodes;
  std::vector<OpenEntry> heap;
  std::vector<Pose2> start_poses;
  Pose2 goal_sole[2];
  Pose2 goal_centre[2];  // the goal soles' foot centres
  double eps = 1;
  double goal_g = kInf;
  int goal_parent = -1;

  explicit Impl(const FootstepPlannerOptions& options)
      : o(options),
        feet(options),
        bin_width(2 * M_PI / options.num_angle_bins),
        reach(std::hypot(std::max(std::abs(o.max_step.x), std::abs(o.max_inverse_step.x)),
                         std::max(std::abs(o.max_step.y), std::abs(o.max_inverse_step.y)))) {
    for (int f = 0; f < 2; ++f) {
      table[f].resize(o.num_angle_bins);
      for (int b = 0; b < o.num_angle_bins; ++b) {
        const Pose2 stance = cellPose(0, 0, b);
        for (const StepDisplacement& d : o.footsteps) {
          int ix = 0, iy = 0, bin = 0;
          const Foot swing = ode_humanoid_sim::other(Foot(f));
          if (!snap(stance, swing, d, &ix, &iy, &bin)) continue;
          table[f][b].push_back({ix, iy, bin - b, o.stepCost(stance, cellPose(ix, iy, bin))});
        }
      }
    }
    boundLines();
  }

  // The lines (a, b) of the heuristic. Two steps (the other foot, then the one placed last
  // again) move the latter's centre by some distance d and turn it by t: every such pair of the
  // lattice (each heading bin's snapped steps) and every closing pair (any step within the bounds
  // to the goal, then the feet side by side; sampled over the bounds) costs at least a d + b t.
  // The cost to go from a state is at least a (path distance of its foot's centre to that foot's
  // goal centre) + b |heading error to the goal|, for each line: its heading-aware heuristic.
  void boundLines() {
    struct Pair {
      double d, t, cost;
    };
    std::vector<Pair> pairs, closings;
    const auto add = [&](std::vector<Pair>* to_list, Foot last, const Pose2& from, const Pose2& mid, const Pose2& to) {
      const Pose2 a = feet.centre(from, last), b = feet.centre(to, last);
      to_list->push_back({std::hypot(b.x - a.x, b.y - a.y), std::abs(wrapAngle(to.yaw - from.yaw)),
                          o.stepCost(from, mid) + o.stepCost(mid, to)});
    };
    // Closing steps: a grid over the bounds box (the step_range polygon and foot/min_separation
    // checked), corners included.
    std::vector<StepDisplacement> closing;
    const int kSamples = 8;
    for (int i = 0; i <= kSamples; ++i)
      for (int j = 0; j <= kSamples; ++j)
        for (int k = 0; k <= kSamples; ++k) {
          const auto lerp = [&](double lo, double hi, int n) { return lo + (hi - lo) * n / kSamples; };
          const StepDisplacement d{lerp(o.max_inverse_step.x, o.max_step.x, i), lerp(o.max_inverse_step.y, o.max_step.y, j),
                                   lerp(o.max_inverse_step.theta, o.max_step.theta, k)};
          if (o.withinBounds(d)) closing.push_back(d);
        }
    for (int f = 0; f < 2; ++f) {
      const Foot last = Foot(f), other = ode_humanoid_sim::other(last);
      const double side = last == Foot::kLeft ? 1 : -1;  // the last foot stands on this side of the other
      for (int b = 0; b < o.num_angle_bins; ++b) {
        const Pose2 from = cellPose(0, 0, b);
        for (const Successor& s1 : table[f][b]) {
          const int b1 = wrapBin(b + s1.dbin);
          const Pose2 mid = cellPose(s1.dix, s1.diy, b1);
          for (const Successor& s2 : table[int(other)][b1])
            add(&pairs, last, from, mid, cellPose(s1.dix + s2.dix, s1.diy + s2.diy, wrapBin(b1 + s2.dbin)));
        }
        for (const StepDisplacement& d : closing) {
          const StepDisplacement m = last == Foot::kLeft ? FootstepPlannerOptions::mirrored(d) : d;
          const Pose2 mid = compose(from, {m.x, m.y, m.theta});
          add(&closings, last, from, mid, compose(mid, {0, side * o.foot_separation, 0}));
        }
      }
    }
    double a_max = kInf;
    for (const Pair& p : pairs)
      if (p.d > 1e-9) a_max = std::min(a_max, p.cost / p.d);
    if (!std::isfinite(a_max)) a_max = 0;
    lines.clear();
    for (const double f : {1.0, 0.9, 0.75, 0.5, 0.0}) {
      const double a = f * a_max;
      double b = kInf;
      for (const Pair& p : pairs)
        if (p.t > 1e-9) b = std::min(b, (p.cost - a * p.d) / p.t);
      b = std::isfinite(b) ? std::max(0.0, b) : 0.0;
      double excess = 0;  // the last pair may be a closing one: allowed to beat the line by this
      for (const Pair& p : closings) excess = std::max(excess, a * p.d + b * p.t - p.cost);
      lines.push_back({a, b, excess});
    }
    buildCover(pairs);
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
  template <typename Pair>
  void buildCover(const std::vector<Pair>& pairs) {
    // Turns in heading bins, but no finer than pi / 64 (a set with thousands of bins must not
    // make the table huge): rounded up for the pairs, down for the look-up, any cell is a bound.
    cover_turn = std::max(bin_width, M_PI / 64);
    cover_nt = int(std::ceil(M_PI / cover_turn - 1e-9)) + 1;  // |heading error| <= pi
    cover_nd = int(std::ceil(kCoverDistance / kCoverCell)) + 1;
    // Pair classes (d, t) rounded up, the cheapest of each, dominated ones dropped.
    std::vector<std::array<double, 3>> classes;
    {
      std::map<std::pair<int, int>, double> best;
      for (const Pair& p : pairs) {
        const int dd = int(std::ceil(p.d / kCoverCell - 1e-9)), dt = int(std::ceil(p.t / cover_turn - 1e-9));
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
    }
    const int nd = cover_nd, nt = cover_nt;
    std::vector<double> psi(size_t(nd) * nt, kInf);  // regular pairs only
    psi[0] = 0;
    for (int d = 0; d < nd; ++d)
      for (int t = 0; t < nt; ++t) {
        if (d == 0 && t == 0) continue;
        double v = kInf;
        for (const auto& c : classes)
          v = std::min(v, c[2] + psi[size_t(std::max(0, d - int(c[0]))) * nt + std::max(0, t - int(c[1]))]);
        psi[size_t(d) * nt + t] = v;
      }
    // The closing steps' bounds (left swing box; the right foot's is its mirror image) and the
    // lattice's step lengths (sole to sole).
    const double xlo = o.max_inverse_step.x, xhi = o.max_step.x, ylo = o.max_inverse_step.y, yhi = o.max_step.y;
    const double tmax = std::max(std::abs(o.max_step.theta), std::abs(o.max_inverse_step.theta));
    const double sep = o.foot_separation, sc = o.step_cost, shift = std::hypot(o.origin_shift_x, o.origin_shift_y);
    const auto gap = [](double lo, double hi) { return lo > 0 ? lo : hi < 0 ? -hi : 0.0; };
    const double r_min = std::hypot(gap(xlo, xhi), gap(ylo, yhi));
    double r_max = 0, reach_a = 0;  // longest bounded step; sole travel of closing A (below)
    for (const double x : {xlo, xhi})
      for (const double y : {ylo, yhi})
        r_max = std::max(r_max, std::hypot(x, y)), reach_a = std::max(reach_a, std::hypot(x, y - sep));
    reach_a += 2 * sep * std::sin(std::min(tmax, M_PI) / 2);
    double l_min = kInf, l_max = 0, turn_max = 0;  // the lattice's steps: length, |turn|
    for (int f = 0; f < 2; ++f)
      for (const auto& steps : table[f])
        for (const Successor& st : steps) {
          const double l = std::hypot(st.dix, st.diy) * o.cell_size;
          l_min = std::min(l_min, l), l_max = std::max(l_max, l);
          turn_max = std::max(turn_max, std::abs(wrapAngle(st.dbin * bin_width)));
        }
    if (!std::isfinite(l_min)) l_min = 0;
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
    struct Ending {
      double turn, fixed, minimum, less, reach;  // cost >= fixed + max(minimum, dc - sr - less)
    };
    const Ending endings[3] = {{tmax, 2 * sc + sep, r_min, sep, reach_a},
                               {turn_max, 2 * sc + sep, l_min, sep, l_max + sep},
                               {turn_max + tmax, 3 * sc + sep, l_min + r_min, 0, l_max + r_max}};
    const int dc_max = int(std::ceil((l_max + r_max + 2 * shift) / kCoverCell)) + 1;
    cover.assign(size_t(nd) * nt, 0.0f);
    for (int d = 0; d < nd; ++d)
      for (int t = 0; t < nt; ++t) {
        // Pairs that bring this foot exactly onto its goal sole, then the other foot beside it.
        double v = psi[size_t(d) * nt + t] + sep + sc;
        for (const Ending& e : endings) {
          // Its bound shrinks and psi's part does not grow with the turn: at its largest turn.
          const int tc = int(std::ceil(e.turn / cover_turn - 1e-9));
          const double sr = 2 * shift * std::sin(std::min(M_PI, tc * cover_turn) / 2);
          for (int dc = 0; dc <= std::min(d, dc_max); ++dc) {
            // The least cost over the cell (dc - 1, dc] (the pairs' part is rounded up above); an
            // ending may travel farther than d is left, but its bound only grows with dc.
            const double dl = std::max(0, dc - 1) * kCoverCell;
            if (dl > e.reach + sr) break;
            v = std::min(v, psi[size_t(d - dc) * nt + std::max(0, t - tc)] + e.fixed + std::max(e.minimum, dl - sr - e.less));
          }
        }
        cover[size_t(d) * nt + t] = float(v * (1 - 1e-6));  // float rounding stays below
      }
  }
  // The cover table's bound at distance d (m) and heading error t (rad); beyond the table its
  // last row (the bound is monotone in d).
  double coverBound(double d, double t) const {
    const int id = std::min(cover_nd - 1, int(std::floor(std::max(0.0, d) / kCoverCell)));
    const int it = std::min(cover_nt - 1, int(std::floor(std::max(0.0, t) / cover_turn + 1e-9)));
    return cover[size_t(id) * cover_nt + it];
  }
  int wrapBin(int b) const { return ((b % o.num_angle_bins) + o.num_angle_bins) % o.num_angle_bins; }

  Pose2 cellPose(int ix, int iy, int bin) const {
    return {(ix + 0.5) * o.cell_size, (iy + 0.5) * o.cell_size, wrapAngle(bin * bin_width)};
  }
  Pose2 nodePose(const Node& n) const {
    if (n.start >= 0) return start_poses[n.start];
    Pose2 p = cellPose(n.ix, n.iy, n.bin);
    p.x += map->grid().origin_x, p.y += map->grid().origin_y;
    return p;
  }

  // The set's step d from `stance` (state grid coordinates, origin at the map's) for the swing
  // foot, snapped to the state grid: of the neighbouring cells and bins, the nearest to the
  // exact target that keeps a step inside the bounds inside them (the set may hold steps
  // beyond foot/max, as the NAO set does: those are kept as they are).
  bool snap(const Pose2& stance, Foot swing, const StepDisplacement& d, int* ix, int* iy, int* bin) const {
    const Pose2 rel = swing == Foot::kLeft ? Pose2{d.x, d.y, d.theta} : Pose2{d.x, -d.y, -d.theta};
    const Pose2 t = compose(stance, rel);
    const bool bounded = o.withinBounds(d);
    const double fx = t.x / o.cell_size - 0.5, fy = t.y / o.cell_size - 0.5;
    const double fb = (stance.yaw + rel.yaw) / bin_width;
    double best = kInf;
    *ix = *iy = *bin = 0;
    for (const int cb : {int(std::floor(fb)), int(std::ceil(fb))})
      for (const int cx : {int(std::floor(fx)), int(std::ceil(fx))})
        for (const int cy : {int(std::floor(fy)), int(std::ceil(fy))}) {
          const Pose2 p = cellPose(cx, cy, cb);
          const double err = std::hypot(p.x - t.x, p.y - t.y) + 0.1 * std::abs(wrapAngle(p.yaw - t.yaw));
          if (err >= best || (bounded && !o.withinBounds(o.stepAsLeft(stance, p, swing)))) continue;
          best = err, *ix = cx, *iy = cy, *bin = cb;
        }
    *bin = ((*bin % o.num_angle_bins) + o.num_angle_bins) % o.num_angle_bins;
    return std::isfinite(best);
  }

  // The heuristic's 2-D fields (cached while the map and the goal stay the same) and goal centres.
  void prepareHeuristic(const DistanceMap& on, const Pose2& goal) {
    const uint64_t map_hash = hashMap(on.grid());
    const bool same_goal = goal.x == field_goal.x && goal.y == field_goal.y && goal.yaw == field_goal.yaw;
    for (const Foot f : {Foot::kLeft, Foot::kRight})
      goal_centre[int(f)] = feet.centre(compose(goal, {0, (f == Foot::kLeft ? 0.5 : -0.5) * o.foot_separation, 0}), f);
    if (map_hash == field_map && same_goal && !field[0].dist.empty()) return;
    field[0].build(on, std::max(o.heuristic_cell_size, on.grid().resolution), feet.inscribedRadius());
    field[1] = field[0];
    for (const Foot f : {Foot::kLeft, Foot::kRight}) field[int(f)].run({{goal_centre[int(f)].x, goal_centre[int(f)].y}});
    field_map = map_hash;
    field_goal = goal;
  }

  // Admissible: below the cost to go. d bounds the path distance of the last foot's centre to
  // its goal centre from below: the 2-D Dijkstra's distance shrunk by the 16-connected grid's
  // largest overestimate of a straight line (half the 26.6 degrees between its neighbouring
  // moves: 2.7 %) and by one coarse cell (seeding, interpolation), or the straight line, whichever
  // is longer; t is the heading error. The bound is the larger of the cover table's (buildCover())
  // and the lines' (boundLines()). search/heuristic false: 0 (Dijkstra), for tests and benchmarks.
  // Like the reference planner, the lattice lets a foot step over an obstacle too thin to stand
  // on; the 2-D distance goes around it, so it is a lower bound only where no such obstacle lies
  // across every shorter way (a band the feet could straddle: a few centimetres with these sets).
  double heuristic(const Pose2& sole, Foot foot, const Pose2& goal) const {
    const Pose2 c = feet.centre(sole, foot);
    const DistanceField& f = field[int(foot)];
    const double raw = f.at(c.x, c.y);
    if (!std::isfinite(raw)) return kInf;
    if (!o.use_heuristic) return 0;
    const Pose2& g = goal_centre[int(foot)];
    const double d = std::max({0.0, raw * kGridStraightness - f.cell, std::hypot(g.x - c.x, g.y - c.y)});
    const double t = std::abs(wrapAngle(goal.yaw - sole.yaw));
    double h = coverBound(d, t);
    for (const Line& l : lines) h = std::max(h, l.a * d + l.b * t - l.excess);
    return h;
  }

  // --- the open list: a binary heap of OpenEntry ---
  void push(int n) {
    Node& node = nodes[n];
    node.set(Node::kOpen, true);
    heap.push_back({node.g + eps * node.h, float(node.g), n});
    std::push_heap(heap.begin(), heap.end(), later);
  }
  // Drops entries of nodes no longer open (expanded, or re-entered with a smaller g) from the
  // top; false: OPEN is empty.
  bool liveTop() {
    while (!heap.empty() && !nodes[heap.front().node].is(Node::kOpen)) {
      std::pop_heap(heap.begin(), heap.end(), later);
      heap.pop_back();
    }
    return !heap.empty();
  }
  int pop() {
    const int top = heap.front().node;
    std::pop_heap(heap.begin(), heap.end(), later);
    heap.pop_back();
    nodes[top].set(Node::kOpen, false);
    return top;
  }
  // A new iteration (ARA*): nothing expanded yet; INCONS joins OPEN; OPEN re-keyed with eps.
  void nextIteration() {
    heap.clear();
    for (size_t i = 0; i < nodes.size(); ++i) {
      Node& n = nodes[i];
      n.set(Node::kClosed, false);
      if (n.is(Node::kIncons)) n.set(Node::kIncons, false), n.set(Node::kOpen, true);
      if (n.is(Node::kOpen)) heap.push_back({n.g + eps * n.h, float(n.g), int32_t(i)});
    }
    std::make_heap(heap.begin(), heap.end(), later);
  }

  // The state a step reaches (created on first sight, with its collision check and heuristic).
  int state(int ix, int iy, int bin, Foot foot, const Pose2& goal) {
    if (ix < 0 || iy < 0 || ix > 0xFFFF || iy > 0xFFFF) return -1;  // 655 m at 1 cm: not planned
    const uint64_t key = stateKey(ix, iy, bin, foot);
    int32_t* slot = index.find(key, [this](int32_t i) {
      const Node& n = nodes[i];
      return stateKey(n.ix, n.iy, n.bin, n.foot());
    });
    if (*slot >= 0) return *slot;
    Node n;
    n.ix = uint16_t(ix), n.iy = uint16_t(iy), n.bin = uint16_t(bin);
    n.set(Node::kRight, foot == Foot::kRight);
    const Pose2 p = nodePose(n);
    bool free = feet.free(*map, p, foot);
    if (free) n.h = float(heuristic(p, foot, goal));
    n.set(Node::kFree, free && std::isfinite(n.h));
    *slot = int32_t(nodes.size());
    nodes.push_back(n);
    return *slot;
  }

  // The cost of ending the plan from a stance on `sole` (foot placed last): the other foot to
  // its goal sole, then this one beside it (if it is not there already); kInf if out of bounds.
  double closingCost(const Pose2& sole, Foot foot) const {
    const Foot other = ode_humanoid_sim::other(foot);
    const Pose2& to = goal_sole[int(other)];
    if (std::hypot(to.x - sole.x, to.y - sole.y) > reach) return kInf;
    if (!o.withinBounds(o.stepAsLeft(sole, to, other))) return kInf;
    const Pose2& last = goal_sole[int(foot)];
    const bool there = std::hypot(last.x - sole.x, last.y - sole.y) < 1e-6 && std::abs(wrapAngle(last.yaw - sole.yaw)) < 1e-6;
    return o.stepCost(sole, to) + (there ? 0.0 : o.stepCost(to, last));
  }

  enum class Stop { kDone, kTime, kStates, kExpansions };

  // One ARA* iteration (ImprovePath) at the current eps.
  Stop improvePath(const Pose2& goal, Clock::time_point t0, double budget, long* expansions) {
    while (liveTop()) {
      if (goal_g <= heap.front().f) return Stop::kDone;
      if (max_expansions > 0 && *expansions >= max_expansions) return Stop::kExpansions;
      if ((*expansions & 63) == 0 && seconds(t0) > budget) return Stop::kTime;
      if (long(nodes.size()) >= o.max_states) return Stop::kStates;
      const int s = pop();
      ++*expansions;
      nodes[s].set(Node::kClosed, true);
      const Pose2 sole = nodePose(nodes[s]);
      const Foot foot = nodes[s].foot(), swing = ode_humanoid_sim::other(foot);
      const double close = nodes[s].g + closingCost(sole, foot);
      if (close < goal_g) goal_g = close, goal_parent = s;

      const auto relax = [&](int n, double cost) {
        if (n < 0 || !nodes[n].is(Node::kFree)) return;
        const double g = nodes[s].g + cost;
        if (g >= nodes[n].g) return;
        nodes[n].g = g;
        nodes[n].parent = s;
        // ARA* defers a state improved after its expansion to the next iteration; the last one
        // (epsilon 1) re-opens it, so that the plan is optimal on the lattice with a heuristic
        // that is admissible but not consistent.
        if (nodes[n].is(Node::kClosed) && eps > 1) {
          nodes[n].set(Node::kIncons, true);
        } else {
          push(n);
        }
      };
      if (nodes[s].start >= 0) {
        // From the request's sole (off the state grid): snap each step of the set.
        Pose2 local = sole;
        local.x -= map->grid().origin_x, local.y -= map->grid().origin_y;
        for (const StepDisplacement& d : o.footsteps) {
          int ix = 0, iy = 0, bin = 0;
          if (!snap(local, swing, d, &ix, &iy, &bin)) continue;
          const int n = state(ix, iy, bin, swing, goal);
          if (n >= 0) relax(n, o.stepCost(sole, nodePose(nodes[n])));
        }
      } else {
        const int ix = nodes[s].ix, iy = nodes[s].iy, bin = nodes[s].bin;
        const std::vector<Successor>& steps = table[int(foot)][bin];
        const auto key = [&](const Successor& d) { return stateKey(ix + d.dix, iy + d.diy, wrapBin(bin + d.dbin), swing); };
        for (const Successor& d : steps) index.prefetchSlot(key(d));
        for (const Successor& d : steps) index.prefetchNode(key(d), nodes.data());
        for (const Successor& d : steps) relax(state(ix + d.dix, iy + d.diy, wrapBin(bin + d.dbin), swing, goal), d.cost);
      }
    }
    return Stop::kDone;
  }

  // The pieces of one plan() call (defined below).
  std::string startError(const DistanceMap& on, const PlanRequest& request) const;
  bool stanceFree(const DistanceMap& on, const Pose2& body) const;
  bool freeGoal(const DistanceMap& on, const Pose2& wanted, Pose2* goal, std::string* note) const;
  bool reachable(const Pose2& sole, Foot f) const;
  bool reachableStandIn(const DistanceMap& on, const PlanRequest& request, const Pose2& goal, Pose2* body,
                        double* distance) const;
  bool seedStarts(const PlanRequest& request, const Pose2& goal);
  int extract(int last, std::vector<Footstep>* steps) const;
  double finishSteps(const PlanRequest& request, std::vector<Footstep>* steps) const;
  void record(const PlanRequest& request, PlanCall* call, bool completed);
  void refine(const DistanceMap& on, const PlanRequest& request, PlanResult* result) const;
  std::string limitReason(Stop stop, double budget) const;
  PlanResult search(const DistanceMap& on, const PlanRequest& request, const Pose2& goal, PlanCall* call);
  PlanResult closestStance(const DistanceMap& on, const PlanRequest& request, const Pose2& goal, Stop stop,
                           PlanCall* call);
};

FootstepPlanner::FootstepPlanner(FootstepPlannerOptions options)
    : options_(std::move(options)), impl_(std::make_unique<Impl>(options_)) {}
FootstepPlanner::~FootstepPlanner() = default;
FootstepPlanner::FootstepPlanner(FootstepPlanner&& other) noexcept
    : options_(std::move(other.options_)), impl_(std::make_unique<Impl>(options_)) {}
FootstepPlanner& FootstepPlanner::operator=(FootstepPlanner&& other) noexcept {
  options_ = std::move(other.options_);
  impl_ = std::make_unique<Impl>(options_);
  return *this;
}

double FootstepPlanner::costToGoBound(const DistanceMap& map, const Pose2& goal, const Pose2& sole, Foot last) {
  impl_->prepareHeuristic(map, goal);
  return impl_->heuristic(sole, last, goal);
}

Pose2 FootstepPlanner::standingSole(const Pose2& body, Foot foot) const { return standingSoleOf(options_, body, foot); }

std::string FootstepPlanner::Impl::startError(const DistanceMap& on, const PlanRequest& request) const {
  for (const Pose2& p : {request.left, request.right, request.goal})
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.yaw)) return "a pose of the request is not finite";
  if (on.empty()) return "the map is empty";
  if (request.first_foot != -1 && request.first_foot != int(Foot::kLeft) && request.first_foot != int(Foot::kRight))
    return "first_foot must be -1, 0 (left) or 1 (right)";
  const Pose2 start_sole[2] = {request.left, request.right};
  for (const Foot f : {Foot::kLeft, Foot::kRight})
    if (!feet.free(on, start_sole[int(f)], f))
      return std::string("the ") + ode_humanoid_sim::toString(f) + " foot of the start overlaps an obstacle or leaves the map";
  return "";
}

bool FootstepPlanner::Impl::stanceFree(const DistanceMap& on, const Pose2& body) const {
  return feet.free(on, standingSoleOf(o, body, Foot::kLeft), Foot::kLeft) &&
         feet.free(on, standingSoleOf(o, body, Foot::kRight), Foot::kRight);
}

// The goal stance, or the free one within the tolerance nearest to it (`note` says how far).
bool FootstepPlanner::Impl::freeGoal(const DistanceMap& on, const Pose2& wanted, Pose2* goal, std::string* note) const {
  *goal = wanted;
  if (stanceFree(on, wanted)) return true;
  struct Candidate {
    double score;
    Pose2 pose;
  };
  std::vector<Candidate> candidates;
  const int nxy = int(o.goal_tolerance_xy / o.cell_size), nyaw = int(o.goal_tolerance_yaw / bin_width);
  for (int i = -nxy; i <= nxy; ++i)
    for (int j = -nxy; j <= nxy; ++j)
      for (int k = -nyaw; k <= nyaw; ++k) {
        const double dx = i * o.cell_size, dy = j * o.cell_size;
        if (std::hypot(dx, dy) > o.goal_tolerance_xy + 1e-9) continue;
        candidates.push_back({std::hypot(dx, dy) + 0.1 * std::abs(k * bin_width),
                              {wanted.x + dx, wanted.y + dy, wrapAngle(wanted.yaw + k * bin_width)}});
      }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Candidate& a, const Candidate& b) { return a.score < b.score; });
  const auto it = std::find_if(candidates.begin(), candidates.end(),
                               [&](const Candidate& c) { return stanceFree(on, c.pose); });
  if (it == candidates.end()) return false;
  *note = fmt("the goal stance collides; the free stance %.3f m, %.3f rad from it is planned to",
              std::hypot(it->pose.x - wanted.x, it->pose.y - wanted.y), std::abs(wrapAngle(it->pose.yaw - wanted.yaw)));
  *goal = it->pose;
  return true;
}

// Whether a foot's centre at `sole` has a way to its goal (the prepared heuristic's field).
bool FootstepPlanner::Impl::reachable(const Pose2& sole, Foot f) const {
  const Pose2 c = feet.centre(sole, f);
  return std::isfinite(field[int(f)].at(c.x, c.y));
}

// For a goal no foot of the start has a way to: the free stance nearest to it (its cells in
// order of distance, eight headings each) that both feet of the start reach, and how far it is.
bool FootstepPlanner::Impl::reachableStandIn(const DistanceMap& on, const PlanRequest& request, const Pose2& goal,
                                             Pose2* body, double* distance) const {
  DistanceField from_start = field[0];
  std::vector<std::pair<double, double>> seeds;
  for (const Foot f : {Foot::kLeft, Foot::kRight}) {
    const Pose2 c = feet.centre(f == Foot::kLeft ? request.left : request.right, f);
    seeds.push_back({c.x, c.y});
  }
  from_start.run(seeds);
  std::vector<std::pair<double, int>> cells;
  for (int i = 0; i < from_start.w * from_start.h; ++i)
    if (std::isfinite(from_start.dist[i]))
      cells.push_back({std::hypot(from_start.ox + (i % from_start.w + 0.5) * from_start.cell - goal.x,
                                  from_start.oy + (i / from_start.w + 0.5) * from_start.cell - goal.y),
                       i});
  std::sort(cells.begin(), cells.end());
  for (const auto& [d, i] : cells)
    for (int k = 0; k < 8; ++k) {
      const Pose2 candidate{from_start.ox + (i % from_start.w + 0.5) * from_start.cell,
                            from_start.oy + (i / from_start.w + 0.5) * from_start.cell,
                            wrapAngle(goal.yaw + (k % 2 ? 1 : -1) * ((k + 1) / 2) * M_PI / 4)};
      if (!stanceFree(on, candidate)) continue;
      bool both = true;
      for (const Foot f : {Foot::kLeft, Foot::kRight}) {
        const Pose2 c = feet.centre(standingSoleOf(o, candidate, f), f);
        both = both && std::isfinite(from_start.at(c.x, c.y));
      }
      if (!both) continue;
      *body = candidate;
      *distance = d;
      return true;
    }
  return false;
}

// A fresh search: the start states (the stance foot stays, the other moves first), false if
// the foot that must move first has no way to the goal.
bool FootstepPlanner::Impl::seedStarts(const PlanRequest& request, const Pose2& goal) {
  index.clear();
  nodes.clear();
  nodes.reserve(size_t(o.max_states) + 64);  // no reallocation peak
  heap.clear();
  // Nor of the open list's (a state re-entered when improved): pages reserved but not yet
  // written are not resident.
  heap.reserve(2 * size_t(o.max_states));
  start_poses.clear();
  goal_sole[0] = standingSoleOf(o, goal, Foot::kLeft);
  goal_sole[1] = standingSoleOf(o, goal, Foot::kRight);
  goal_g = kInf;
  goal_parent = -1;
  eps = o.initial_epsilon;
  const Pose2 start_sole[2] = {request.left, request.right};
  for (const Foot stance : {Foot::kLeft, Foot::kRight}) {
    if (request.first_foot >= 0 && int(ode_humanoid_sim::other(stance)) != request.first_foot) continue;
    Node n;
    n.set(Node::kRight, stance == Foot::kRight);
    n.set(Node::kFree, true);
    n.start = int8_t(start_poses.size());
    start_poses.push_back(start_sole[int(stance)]);
    n.g = 0;
    n.h = float(heuristic(start_sole[int(stance)], stance, goal));
    if (!std::isfinite(n.h)) continue;
    nodes.push_back(n);
    push(int(nodes.size()) - 1);
  }
  return !heap.empty();
}

// The steps of the path to state `last` (its start state excluded); returns that start state.
int FootstepPlanner::Impl::extract(int last, std::vector<Footstep>* steps) const {
  std::vector<int> chain;
  for (int n = last; n >= 0; n = nodes[n].parent) chain.push_back(n);
  std::reverse(chain.begin(), chain.end());
  steps->clear();
  for (size_t i = 1; i < chain.size(); ++i) steps->push_back({nodes[chain[i]].foot(), nodePose(nodes[chain[i]]), 0});
  return chain.front();
}

// Durations and the cost of the steps, as executed from the request's stance (steps that move
// nothing dropped).
double FootstepPlanner::Impl::finishSteps(const PlanRequest& request, std::vector<Footstep>* steps) const {
  Pose2 feet_now[2] = {request.left, request.right};
  double cost = 0;
  std::vector<Footstep> kept;
  for (Footstep s : *steps) {
    Pose2& moving = feet_now[int(s.foot)];
    const double travel = std::hypot(s.target.x - moving.x, s.target.y - moving.y);
    if (travel < 1e-9 && std::abs(wrapAngle(s.target.yaw - moving.yaw)) < 1e-9) continue;
    cost += o.stepCost(feet_now[1 - int(s.foot)], s.target);
    // 5 % below the speed limit: the controller measures the swing from its own estimate
    // of where the feet are, a few millimetres off the stance planned from.
    s.duration = std::max({o.step_duration, o.min_duration, travel / o.max_foot_speed * 1.05});
    moving = s.target;
    kept.push_back(s);
  }
  steps->swap(kept);
  return cost;
}

// The plan to goal_parent. An iteration that ended (completed) proves it within its eps; one
// cut short by a limit may have found a cheaper plan, still within the last proven bound.
void FootstepPlanner::Impl::record(const PlanRequest& request, PlanCall* call, bool completed) {
  PlanResult& result = call->result;
  std::vector<Footstep> steps;
  extract(goal_parent, &steps);
  const Foot last = nodes[goal_parent].foot(), other = ode_humanoid_sim::other(last);
  steps.push_back({other, goal_sole[int(other)], 0});
  steps.push_back({last, goal_sole[int(last)], 0});
  const double cost = finishSteps(request, &steps);
  if (completed) result.iterations.push_back({seconds(call->t0), eps, cost});
  if (result.solutions > 0 && cost >= result.cost - 1e-9) {
    if (completed) result.epsilon = eps;  // the same plan, now proven within a smaller bound
    return;
  }
  if (result.solutions == 0) result.time_to_first = seconds(call->t0);
  result.steps = std::move(steps);
  result.cost = cost;
  if (completed) result.epsilon = eps;
  ++result.solutions;
}

// Off the lattice (plan_refinement.h): cheaper steps between the same start and stance.
void FootstepPlanner::Impl::refine(const DistanceMap& on, const PlanRequest& request, PlanResult* result) const {
  result->lattice_cost = result->cost;
  if (!o.refine) return;
  refinePlan(o, feet, on, request.left, request.right, &result->steps);
  result->cost = finishSteps(request, &result->steps);
}

// The limit that ended the search ("": none, it converged or stopped at its first plan).
std::string FootstepPlanner::Impl::limitReason(Stop stop, double budget) const {
  switch (stop) {
    case Stop::kTime: return fmt("the time budget of %.3f s (%.0f states)", budget, double(nodes.size()));
    case Stop::kExpansions: return fmt("the limit of %.0f expansions (search/max_expansions)", double(max_expansions));
    case Stop::kStates: return fmt("the limit of %.0f states (search/max_states)", double(o.max_states));
    case Stop::kDone: break;
  }
  return "";
}

// ARA* from the request's stance to the goal stance `goal`.
PlanResult FootstepPlanner::Impl::search(const DistanceMap& on, const PlanRequest& request, const Pose2& goal,
                                         PlanCall* call) {
  PlanResult& result = call->result;
  if (!seedStarts(request, goal)) return call->finish(PlanStatus::kApproximate, "the foot that moves first has no way to the goal");
  Stop stop = improvePath(goal, call->t0, call->budget, &result.expansions);
  // The expansion limit ended the first search before any plan (fine turns around an
  // obstacle may need more): it goes on, once, to search/max_expansions_retry times the limit.
  // The same expansions as a search begun with that limit, without repeating the first ones.
  if (stop == Stop::kExpansions && goal_parent < 0 && o.max_expansions_retry > 1) {
    max_expansions = long(std::ceil(o.max_expansions_retry * double(max_expansions)));
    stop = improvePath(goal, call->t0, call->budget, &result.expansions);
  }
  if (stop == Stop::kDone && goal_parent >= 0) record(request, call, true);
  while (stop == Stop::kDone && goal_parent >= 0 && eps > 1 && !o.search_until_first_solution) {
    eps = std::max(1.0, eps - o.epsilon_decrease);
    nextIteration();
    stop = improvePath(goal, call->t0, call->budget, &result.expansions);
    if (stop == Stop::kDone) record(request, call, true);
  }
  if (result.solutions == 0 && goal_parent >= 0) {
    record(request, call, true);  // found within the budget, the iteration not completed
    result.epsilon = eps;
  } else if (stop != Stop::kDone && goal_parent >= 0) {
    record(request, call, false);
  }
  if (result.solutions > 0) {
    refine(on, request, &result);
    const std::string stopped = limitReason(stop, call->budget);
    return call->finish(PlanStatus::kSolved,
                        stopped.empty() ? result.reason : fmt("stopped at epsilon %.2f by ", result.epsilon) + stopped);
  }
  if (stop == Stop::kTime || stop == Stop::kExpansions)
    return call->finish(PlanStatus::kTimeout, "no plan within " + limitReason(stop, call->budget));
  return closestStance(on, request, goal, stop, call);
}

// No plan: the reachable stance nearest to the goal (by the heuristic), feet closed there.
PlanResult FootstepPlanner::Impl::closestStance(const DistanceMap& on, const PlanRequest& request, const Pose2& goal,
                                                Stop stop, PlanCall* call) {
  PlanResult& result = call->result;
  int best = -1;
  for (size_t i = 0; i < nodes.size(); ++i)
    if (nodes[i].is(Node::kFree) && std::isfinite(nodes[i].g) && (best < 0 || nodes[i].h < nodes[best].h)) best = int(i);
  std::vector<Footstep> steps;
  extract(best, &steps);
  const Foot last = nodes[best].foot(), other = ode_humanoid_sim::other(last);
  const Pose2 sole = nodePose(nodes[best]);
  const Pose2 beside = compose(sole, {0, last == Foot::kLeft ? -o.foot_separation : o.foot_separation, 0});
  if (feet.free(on, beside, other)) steps.push_back({other, beside, 0});
  result.cost = finishSteps(request, &steps);
  result.steps = std::move(steps);
  refine(on, request, &result);
  result.epsilon = eps;
  result.goal = bodyOf(last == Foot::kLeft ? sole : beside, last == Foot::kLeft ? beside : sole);
  const std::string why = stop == Stop::kStates ? "the search reached " + limitReason(stop, call->budget)
                                                : std::string("no footstep sequence reaches the goal");
  return call->finish(PlanStatus::kApproximate,
                      why + fmt("; the plan ends at the closest stance reached, %.3f m from the goal",
                                std::hypot(result.goal.x - goal.x, result.goal.y - goal.y)));
}

PlanResult FootstepPlanner::plan(const DistanceMap& map, const PlanRequest& request) {
  PlanCall call;
  Impl& m = *impl_;
  call.budget = request.time_budget >= 0 ? request.time_budget : options_.allocated_time;
  m.max_expansions = request.max_expansions >= 0 ? request.max_expansions : options_.max_expansions;
  try {
    if (const std::string why = m.startError(map, request); !why.empty())
      return call.finish(PlanStatus::kInfeasibleStart, why);
    Pose2 goal;
    if (!m.freeGoal(map, request.goal, &goal, &call.result.reason))
      return call.finish(PlanStatus::kInfeasibleGoal,
                         fmt("no free stance at the goal: both feet standing within %.3f m and %.3f rad of it overlap an "
                             "obstacle or leave the map",
                             options_.goal_tolerance_xy, options_.goal_tolerance_yaw));
    m.prepareHeuristic(map, goal);
    m.map = &map;
    // The goal cannot be reached from the start (no way for a foot's centre): plan to the
    // reachable stance nearest to it instead.
    if (!m.reachable(request.left, Foot::kLeft) && !m.reachable(request.right, Foot::kRight)) {
      if (m.depth > 0) return call.finish(PlanStatus::kApproximate, "the stand-in goal cannot be reached either");
      Pose2 stand_in;
      double distance = 0;
      if (!m.reachableStandIn(map, request, goal, &stand_in, &distance))
        return call.finish(PlanStatus::kApproximate, "the goal cannot be reached and no other stance is free");
      PlanRequest closer = request;
      closer.goal = stand_in;
      closer.time_budget = std::max(0.0, call.budget - seconds(call.t0));
      ++m.depth;
      PlanResult r = plan(map, closer);
      --m.depth;
      r.time_total = seconds(call.t0);
      if (r.ok()) {
        r.status = PlanStatus::kApproximate;
        r.reason = fmt("the goal cannot be reached from the start (no free way for the feet); the plan ends at the "
                       "closest reachable stance, %.3f m from the goal",
                       distance);
      }
      return r;
    }
    call.result.goal = goal;
    // The robot already stands there.
    const Pose2 gl = standingSole(goal, Foot::kLeft), gr = standingSole(goal, Foot::kRight);
    if (std::hypot(gl.x - request.left.x, gl.y - request.left.y) < 1e-6 &&
        std::hypot(gr.x - request.right.x, gr.y - request.right.y) < 1e-6 &&
        std::abs(wrapAngle(gl.yaw - request.left.yaw)) < 1e-6 && std::abs(wrapAngle(gr.yaw - request.right.yaw)) < 1e-6) {
      call.result.epsilon = 1;
      call.result.solutions = 1;
      call.result.time_to_first = seconds(call.t0);
      return call.finish(PlanStatus::kSolved, "");
    }
    // The body path (OMPL), alongside.
    call.result.body_path = planBodyPath(map, options_, bodyOf(request.left, request.right), goal, &call.result.body_path_reason);
    return m.search(map, request, goal, &call);
  } catch (const std::exception& e) {
    call.result.steps.clear();
    return call.finish(PlanStatus::kTimeout, std::string("planning failed: ") + e.what());
  }
}

}  // namespace footstep_planner
