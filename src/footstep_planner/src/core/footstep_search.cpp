// The footstep search's ARA* loop and the steps of a plan() call around it; its heuristic is in
// footstep_heuristic.cpp, its states (lattice, nodes, their hash) in state_table.cpp.
#include "footstep_planner/footstep_search.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include "footstep_heuristic.h"
#include "footstep_planner/body_path.h"
#include "footstep_planner/collision.h"
#include "footstep_planner/plan_refinement.h"
#include "state_table.h"

namespace footstep_planner {

using detail::DistanceField;
using detail::FootstepHeuristic;
using detail::kInf;
using detail::Node;
using detail::standingSoleOf;
using detail::StateLattice;
using detail::stateKey;
using detail::StateTable;
using detail::Successor;
using ril_common::compose;
using ril_common::wrapAngle;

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

const char* toString(PlanLimit limit) {
  switch (limit) {
    case PlanLimit::kNone: return "none";
    case PlanLimit::kTime: return "time_budget";
    case PlanLimit::kExpansions: return "max_expansions";
    case PlanLimit::kStates: return "max_states";
  }
  return "?";
}

namespace {

using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point since) { return std::chrono::duration<double>(Clock::now() - since).count(); }

std::string fmt(const char* f, double a, double b = 0, double c = 0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, f, a, b, c);
  return buf;
}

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

// The open list: OpenEntry by `later`, in buckets of f (each `width` wide, the last one holding
// everything beyond) of which only the current one, the lowest not empty, is a binary heap; the
// later ones are lists of chunks that entries are appended to, made the heap when they become
// the current one. The same order as one binary heap of them all (a bucket's entries all come
// before a later bucket's), but a pop sifts through one bucket's heap (hundreds of entries, in
// cache), not the whole list's, and a push into a later bucket is an append. The chunks come
// from slabs that are never moved, and go back to a free list once copied into the heap: the
// memory is about that of the entries held at the most, as a binary heap's.
class OpenList {
 public:
  // Empties it; f up to about `f_scale` gets kBuckets buckets.
  void reset(double f_scale) {
    heap_.clear();
    for (size_t b = 0; b < head_.size() && b <= last_; ++b) release(b);
    head_.assign(kBuckets, -1);
    tail_.assign(kBuckets, -1);
    width_ = std::max(1e-6, f_scale / (kBuckets - 1));
    cur_ = 0, last_ = 0, size_ = 0;
  }
  void push(const OpenEntry& e) {
    const size_t b = bucketOf(e.f);
    ++size_;
    if (b <= cur_) {
      heap_.push_back(e);
      std::push_heap(heap_.begin(), heap_.end(), later);
      return;
    }
    append(b, e);
  }
  // Appends without ordering (then heapify()): the rebuild of a new iteration.
  void append(const OpenEntry& e) {
    ++size_;
    append(bucketOf(e.f), e);
  }
  void heapify() {
    cur_ = 0;
    while (cur_ < last_ && head_[cur_] < 0) ++cur_;
    take(cur_);
  }
  // Room for n entries in the heap bucket (pages not written are not resident): no copy peak
  // when it grows.
  void reserve(size_t n) { heap_.reserve(n); }
  bool empty() const { return size_ == 0; }
  // The first entry (not empty()).
  const OpenEntry& front() {
    while (heap_.empty()) take(++cur_);  // entries never come below cur_: the next bucket's
    return heap_.front();
  }
  void pop() {
    front();
    std::pop_heap(heap_.begin(), heap_.end(), later);
    heap_.pop_back();
    --size_;
  }

 private:
  static constexpr size_t kBuckets = 4096;
  static constexpr int kChunk = 15;  // entries a chunk: 248 bytes with its link and count
  struct Chunk {
    OpenEntry e[kChunk];
    int32_t next, n;
  };
  static constexpr size_t kSlab = 4096;  // chunks a slab (1 MB)
  size_t bucketOf(double f) const {
    const double b = f / width_;
    return b <= 0 ? 0 : b >= double(kBuckets - 1) ? kBuckets - 1 : size_t(b);
  }
  Chunk& chunk(int32_t i) { return slabs_[size_t(i) / kSlab][size_t(i) % kSlab]; }
  int32_t newChunk() {
    if (free_ < 0) {
      slabs_.push_back(std::make_unique<Chunk[]>(kSlab));
      for (size_t k = kSlab; k-- > 0;) {
        const int32_t i = int32_t((slabs_.size() - 1) * kSlab + k);
        chunk(i).next = free_, free_ = i;
      }
    }
    const int32_t i = free_;
    free_ = chunk(i).next;
    chunk(i).next = -1, chunk(i).n = 0;
    return i;
  }
  void append(size_t b, const OpenEntry& e) {
    if (tail_[b] < 0 || chunk(tail_[b]).n == kChunk) {
      const int32_t c = newChunk();
      if (tail_[b] < 0) head_[b] = c;
      else chunk(tail_[b]).next = c;
      tail_[b] = c;
    }
    Chunk& t = chunk(tail_[b]);
    t.e[t.n++] = e;
    last_ = std::max(last_, b);
  }
  // Bucket b's chunks back to the free list.
  void release(size_t b) {
    for (int32_t c = head_[b]; c >= 0;) {
      const int32_t next = chunk(c).next;
      chunk(c).next = free_, free_ = c;
      c = next;
    }
    head_[b] = tail_[b] = -1;
  }
  // Bucket b becomes the heap (which is empty).
  void take(size_t b) {
    for (int32_t c = head_[b]; c >= 0; c = chunk(c).next) heap_.insert(heap_.end(), chunk(c).e, chunk(c).e + chunk(c).n);
    release(b);
    std::make_heap(heap_.begin(), heap_.end(), later);
  }

  std::vector<OpenEntry> heap_;          // bucket cur_
  std::vector<int32_t> head_, tail_;     // later buckets: their chunk lists (-1: empty)
  std::vector<std::unique_ptr<Chunk[]>> slabs_;
  int32_t free_ = -1;                    // the free chunks' list
  double width_ = 1;
  size_t cur_ = 0, last_ = 0, size_ = 0;
};

ril_common::Pose2 bodyOf(const ril_common::Pose2& left, const ril_common::Pose2& right) {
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

// The ARA* search over the state table, with the heuristic of footstep_heuristic.h.
struct FootstepPlanner::Impl {
  const FootstepPlannerOptions& o;
  long max_expansions = 0;  // of the call under way (the request's, else the options')
  FootChecker feet;
  StateLattice lattice;         // the state grid and the set's steps on it
  FootstepHeuristic heuristic;  // cached while map and goal stay the same
  double reach;                 // farthest step within the bounds (m)
  int depth = 0;                // > 0: planning to a stand-in for an unreachable goal
  std::unique_ptr<FootstepPlanner> coarse;  // of o.forMap() on coarse maps, built when first needed

  // Search state.
  const ril_common::DistanceMap* map = nullptr;
  StateTable states;
  OpenList heap;
  ril_common::Pose2 goal_sole[2];
  double eps = 1;
  double start_h = kInf;  // the start's bound (the larger of the two start states')
  double goal_g = kInf;
  // The open list's bucket scale: f up to twice the first search's f at the start (beyond: the
  // last bucket; any scale gives the same order, a good one small buckets).
  double f_scale() const {
    const double f = std::isfinite(goal_g) ? std::max(goal_g, eps * start_h) : eps * start_h;
    return std::isfinite(f) && f > 0 ? 2 * f : 1.0;
  }
  int goal_parent = -1;

  explicit Impl(const FootstepPlannerOptions& options)
      : o(options),
        feet(options),
        lattice(options),
        heuristic(options, feet, lattice),
        reach(std::hypot(std::max(std::abs(o.max_step.x), std::abs(o.max_inverse_step.x)),
                         std::max(std::abs(o.max_step.y), std::abs(o.max_inverse_step.y)))),
        states(lattice) {}

  // --- the open list: a binary heap of OpenEntry ---
  void push(int n) {
    Node& node = states[n];
    node.set(Node::kOpen, true);
    heap.push({node.g + eps * node.h, float(node.g), n});
  }
  // Drops entries of nodes no longer open (expanded, or re-entered with a smaller g) from the
  // top; false: OPEN is empty.
  bool liveTop() {
    while (!heap.empty() && !states[heap.front().node].is(Node::kOpen)) heap.pop();
    return !heap.empty();
  }
  int pop() {
    const int top = heap.front().node;
    heap.pop();
    states[top].set(Node::kOpen, false);
    return top;
  }
  // A new iteration (ARA*): nothing expanded yet; INCONS joins OPEN; OPEN re-keyed with eps.
  void nextIteration() {
    heap.reset(f_scale());
    for (size_t i = 0; i < states.size(); ++i) {
      Node& n = states[int(i)];
      n.set(Node::kClosed, false);
      if (n.is(Node::kIncons)) n.set(Node::kIncons, false), n.set(Node::kOpen, true);
      if (n.is(Node::kOpen) && n.g + n.h < goal_g) heap.append({n.g + eps * n.h, float(n.g), int32_t(i)});
    }
    heap.heapify();
  }

  // The state a step reaches (created on first sight, with its collision check and heuristic).
  int state(int ix, int iy, int bin, ril_common::Foot foot, const ril_common::Pose2& goal) {
    bool fresh = false;
    const int n = states.find(ix, iy, bin, foot, &fresh);
    if (!fresh) return n;
    Node& node = states[n];
    const ril_common::Pose2 p = states.pose(node);  // a lattice state: its bin's heading
    const StateLattice::Heading& t = lattice.heading(node.bin);
    const bool free = feet.free(*map, p, foot, t.c, t.s);
    if (free) node.h = float(heuristic.bound(p, foot, goal, t.c, t.s));
    node.set(Node::kFree, free && std::isfinite(node.h));
    return n;
  }

  // The cost of ending the plan from a stance on `sole` (foot placed last): the other foot to
  // its goal sole, then this one beside it (if it is not there already); kInf if out of bounds.
  double closingCost(const ril_common::Pose2& sole, ril_common::Foot foot) const {
    const ril_common::Foot other = ril_common::other(foot);
    const ril_common::Pose2& to = goal_sole[int(other)];
    if (std::hypot(to.x - sole.x, to.y - sole.y) > reach) return kInf;
    if (!o.withinBounds(o.stepAsLeft(sole, to, other))) return kInf;
    const ril_common::Pose2& last = goal_sole[int(foot)];
    const bool there = std::hypot(last.x - sole.x, last.y - sole.y) < 1e-6 && std::abs(wrapAngle(last.yaw - sole.yaw)) < 1e-6;
    return o.stepCost(sole, to) + (there ? 0.0 : o.stepCost(to, last));
  }

  enum class Stop { kDone, kTime, kStates, kExpansions };

  // One ARA* iteration (ImprovePath) at the current eps.
  Stop improvePath(const ril_common::Pose2& goal, Clock::time_point t0, double budget, long* expansions) {
    while (liveTop()) {
      if (goal_g <= heap.front().f) return Stop::kDone;
      if (max_expansions > 0 && *expansions >= max_expansions) return Stop::kExpansions;
      if ((*expansions & 63) == 0 && seconds(t0) > budget) return Stop::kTime;
      if (long(states.size()) >= o.max_states) return Stop::kStates;
      const int s = pop();
      ++*expansions;
      expand(s, goal);
    }
    return Stop::kDone;
  }
  // Closes state s (its closing steps may end a cheaper plan) and relaxes its successors.
  void expand(int s, const ril_common::Pose2& goal) {
    states[s].set(Node::kClosed, true);
    const ril_common::Pose2 sole = states.pose(states[s]);
    const ril_common::Foot foot = states[s].foot(), swing = ril_common::other(foot);
    const double close = states[s].g + closingCost(sole, foot);
    if (close < goal_g) goal_g = close, goal_parent = s;
    if (states[s].start >= 0) {
      expandStart(s, sole, swing, goal);
    } else {
      expandLattice(s, foot, swing, goal);
    }
  }
  // From the request's sole (off the state grid): snap each step of the set.
  void expandStart(int s, const ril_common::Pose2& sole, ril_common::Foot swing, const ril_common::Pose2& goal) {
    ril_common::Pose2 local = sole;
    local.x -= map->grid().origin_x, local.y -= map->grid().origin_y;
    for (const StepDisplacement& d : o.footsteps) {
      int ix = 0, iy = 0, bin = 0;
      if (!lattice.snap(local, swing, d, &ix, &iy, &bin)) continue;
      const int n = state(ix, iy, bin, swing, goal);
      if (n >= 0) relax(s, n, o.stepCost(sole, states.pose(states[n])));
    }
  }
  // A lattice state's precomputed steps, their look-ups prefetched first.
  void expandLattice(int s, ril_common::Foot foot, ril_common::Foot swing, const ril_common::Pose2& goal) {
    const int ix = states[s].ix, iy = states[s].iy, bin = states[s].bin;
    const std::vector<Successor>& steps = lattice.steps(foot, bin);
    const auto key = [&](const Successor& d) { return stateKey(ix + d.dix, iy + d.diy, d.bin, swing); };
    for (const Successor& d : steps) states.prefetchSlot(key(d));
    for (const Successor& d : steps) states.prefetchNode(key(d));
    for (const Successor& d : steps) relax(s, state(ix + d.dix, iy + d.diy, d.bin, swing, goal), d.cost);
  }
  // State n reached from s by a step of `cost` (n < 0: none).
  void relax(int s, int n, double cost) {
    if (n < 0 || !states[n].is(Node::kFree)) return;
    const double g = states[s].g + cost;
    if (g >= states[n].g) return;
    states[n].g = g;
    states[n].parent = s;
    // ARA* defers a state improved after its expansion to the next iteration; the last one
    // (epsilon 1) re-opens it, so that the plan is optimal on the lattice with a heuristic
    // that is admissible but not consistent.
    if (states[n].is(Node::kClosed) && eps > 1) {
      states[n].set(Node::kIncons, true);
    } else if (g + states[n].h >= goal_g) {
      // It cannot lead to a cheaper plan (h is a lower bound), and no iteration expands it:
      // g + eps h >= goal_g ends each one first. Open, without a heap entry (nextIteration()
      // skips it too): the same expansions, a smaller heap.
      states[n].set(Node::kOpen, true);
    } else {
      push(n);
    }
  }

  // The planner of a map of cells `resolution` when o.coarse_maps applies to it, else null.
  FootstepPlanner* coarsePlanner(double resolution) {
    if (!(o.coarse_maps.resolution > 0)) return nullptr;
    const FootstepPlannerOptions mine = o.forMap(resolution);
    if (mine.coarse_maps.resolution == o.coarse_maps.resolution) return nullptr;  // not a coarse map
    if (!coarse || coarse->options().cell_size != mine.cell_size) coarse = std::make_unique<FootstepPlanner>(mine);
    return coarse.get();
  }

  // The pieces of one plan() call (defined below).
  std::string startError(const ril_common::DistanceMap& on, const PlanRequest& request) const;
  bool stanceFree(const ril_common::DistanceMap& on, const ril_common::Pose2& body) const;
  bool freeGoal(const ril_common::DistanceMap& on, const ril_common::Pose2& wanted, ril_common::Pose2* goal, std::string* note) const;
  bool reachableStandIn(const ril_common::DistanceMap& on, const PlanRequest& request, const ril_common::Pose2& goal, ril_common::Pose2* body,
                        double* distance) const;
  PlanResult planToStandIn(FootstepPlanner& planner, const ril_common::DistanceMap& on, const PlanRequest& request,
                           const ril_common::Pose2& goal, PlanCall* call);
  bool standsAt(const PlanRequest& request, const ril_common::Pose2& goal) const;
  bool seedStarts(const PlanRequest& request, const ril_common::Pose2& goal);
  int extract(int last, std::vector<ril_common::Footstep>* steps) const;
  double finishSteps(const PlanRequest& request, std::vector<ril_common::Footstep>* steps) const;
  void record(const PlanRequest& request, PlanCall* call, bool completed);
  void refine(const ril_common::DistanceMap& on, const PlanRequest& request, PlanResult* result) const;
  std::string limitReason(Stop stop, double budget) const;
  static PlanLimit limitOf(Stop stop);
  PlanResult search(const ril_common::DistanceMap& on, const PlanRequest& request, const ril_common::Pose2& goal, PlanCall* call);
  PlanResult closestStance(const ril_common::DistanceMap& on, const PlanRequest& request, const ril_common::Pose2& goal, Stop stop,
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

double FootstepPlanner::costToGoBound(const ril_common::DistanceMap& map, const ril_common::Pose2& goal, const ril_common::Pose2& sole, ril_common::Foot last) {
  if (FootstepPlanner* c = impl_->coarsePlanner(map.grid().resolution)) return c->costToGoBound(map, goal, sole, last);
  impl_->heuristic.prepare(map, goal);
  return impl_->heuristic.bound(sole, last, goal);
}

void FootstepPlanner::prepareFor(double resolution) { impl_->coarsePlanner(resolution); }

ril_common::Pose2 FootstepPlanner::standingSole(const ril_common::Pose2& body, ril_common::Foot foot) const { return standingSoleOf(options_, body, foot); }

std::string FootstepPlanner::Impl::startError(const ril_common::DistanceMap& on, const PlanRequest& request) const {
  for (const ril_common::Pose2& p : {request.left, request.right, request.goal})
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.yaw)) return "a pose of the request is not finite";
  if (on.empty()) return "the map is empty";
  if (request.first_foot != -1 && request.first_foot != int(ril_common::Foot::kLeft) && request.first_foot != int(ril_common::Foot::kRight))
    return "first_foot must be -1, 0 (left) or 1 (right)";
  const ril_common::Pose2 start_sole[2] = {request.left, request.right};
  for (const ril_common::Foot f : {ril_common::Foot::kLeft, ril_common::Foot::kRight})
    if (!feet.free(on, start_sole[int(f)], f))
      return std::string("the ") + ril_common::toString(f) + " foot of the start overlaps an obstacle or leaves the map";
  return "";
}

bool FootstepPlanner::Impl::stanceFree(const ril_common::DistanceMap& on, const ril_common::Pose2& body) const {
  return feet.free(on, standingSoleOf(o, body, ril_common::Foot::kLeft), ril_common::Foot::kLeft) &&
         feet.free(on, standingSoleOf(o, body, ril_common::Foot::kRight), ril_common::Foot::kRight);
}

// The goal stance, or the free one within the tolerance nearest to it (`note` says how far).
bool FootstepPlanner::Impl::freeGoal(const ril_common::DistanceMap& on, const ril_common::Pose2& wanted, ril_common::Pose2* goal, std::string* note) const {
  *goal = wanted;
  if (stanceFree(on, wanted)) return true;
  struct Candidate {
    double score;
    ril_common::Pose2 pose;
  };
  std::vector<Candidate> candidates;
  const int nxy = int(o.goal_tolerance_xy / o.cell_size), nyaw = int(o.goal_tolerance_yaw / lattice.binWidth());
  for (int i = -nxy; i <= nxy; ++i)
    for (int j = -nxy; j <= nxy; ++j)
      for (int k = -nyaw; k <= nyaw; ++k) {
        const double dx = i * o.cell_size, dy = j * o.cell_size;
        if (std::hypot(dx, dy) > o.goal_tolerance_xy + 1e-9) continue;
        candidates.push_back({std::hypot(dx, dy) + 0.1 * std::abs(k * lattice.binWidth()),
                              {wanted.x + dx, wanted.y + dy, wrapAngle(wanted.yaw + k * lattice.binWidth())}});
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

// For a goal no foot of the start has a way to: the free stance nearest to it (its cells in
// order of distance, eight headings each) that both feet of the start reach, and how far it is.
bool FootstepPlanner::Impl::reachableStandIn(const ril_common::DistanceMap& on, const PlanRequest& request, const ril_common::Pose2& goal,
                                             ril_common::Pose2* body, double* distance) const {
  DistanceField from_start = heuristic.field(ril_common::Foot::kLeft);
  std::vector<std::pair<double, double>> seeds;
  for (const ril_common::Foot f : {ril_common::Foot::kLeft, ril_common::Foot::kRight}) {
    const ril_common::Pose2 c = feet.centre(f == ril_common::Foot::kLeft ? request.left : request.right, f);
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
      const ril_common::Pose2 candidate{from_start.ox + (i % from_start.w + 0.5) * from_start.cell,
                            from_start.oy + (i / from_start.w + 0.5) * from_start.cell,
                            wrapAngle(goal.yaw + (k % 2 ? 1 : -1) * ((k + 1) / 2) * M_PI / 4)};
      if (!stanceFree(on, candidate)) continue;
      bool both = true;
      for (const ril_common::Foot f : {ril_common::Foot::kLeft, ril_common::Foot::kRight}) {
        const ril_common::Pose2 c = feet.centre(standingSoleOf(o, candidate, f), f);
        both = both && std::isfinite(from_start.at(c.x, c.y));
      }
      if (!both) continue;
      *body = candidate;
      *distance = d;
      return true;
    }
  return false;
}

// The goal cannot be reached from the start (no way for a foot's centre): a plan to the
// reachable stance nearest to it instead (one level deep: a stand-in's own stand-in is not tried).
PlanResult FootstepPlanner::Impl::planToStandIn(FootstepPlanner& planner, const ril_common::DistanceMap& on,
                                                const PlanRequest& request, const ril_common::Pose2& goal, PlanCall* call) {
  if (depth > 0) return call->finish(PlanStatus::kApproximate, "the stand-in goal cannot be reached either");
  ril_common::Pose2 stand_in;
  double distance = 0;
  if (!reachableStandIn(on, request, goal, &stand_in, &distance))
    return call->finish(PlanStatus::kApproximate, "the goal cannot be reached and no other stance is free");
  PlanRequest closer = request;
  closer.goal = stand_in;
  closer.time_budget = std::max(0.0, call->budget - seconds(call->t0));
  ++depth;
  PlanResult r = planner.plan(on, closer);
  --depth;
  r.time_total = seconds(call->t0);
  if (r.ok()) {
    r.status = PlanStatus::kApproximate;
    r.reason = fmt("the goal cannot be reached from the start (no free way for the feet); the plan ends at the "
                   "closest reachable stance, %.3f m from the goal",
                   distance) +
               (r.reason.empty() ? "" : "; the plan to it: " + r.reason);
  }
  return r;
}

// Whether the request's soles already stand at goal stance `goal`.
bool FootstepPlanner::Impl::standsAt(const PlanRequest& request, const ril_common::Pose2& goal) const {
  const ril_common::Pose2 gl = standingSoleOf(o, goal, ril_common::Foot::kLeft), gr = standingSoleOf(o, goal, ril_common::Foot::kRight);
  return std::hypot(gl.x - request.left.x, gl.y - request.left.y) < 1e-6 &&
         std::hypot(gr.x - request.right.x, gr.y - request.right.y) < 1e-6 &&
         std::abs(wrapAngle(gl.yaw - request.left.yaw)) < 1e-6 &&
         std::abs(wrapAngle(gr.yaw - request.right.yaw)) < 1e-6;
}

// A fresh search: the start states (the stance foot stays, the other moves first), false if
// the foot that must move first has no way to the goal.
bool FootstepPlanner::Impl::seedStarts(const PlanRequest& request, const ril_common::Pose2& goal) {
  states.clear(map->grid().origin_x, map->grid().origin_y, size_t(o.max_states) + 64);  // no reallocation peak
  heap.reset(kInf);  // rescaled below, once the start's bound is known
  // Nor of the open list's heap (a state re-entered when improved): pages reserved but not yet
  // written are not resident.
  heap.reserve(2 * size_t(o.max_states));
  goal_sole[0] = standingSoleOf(o, goal, ril_common::Foot::kLeft);
  goal_sole[1] = standingSoleOf(o, goal, ril_common::Foot::kRight);
  goal_g = kInf;
  goal_parent = -1;
  eps = o.initial_epsilon;
  const ril_common::Pose2 start_sole[2] = {request.left, request.right};
  start_h = kInf;
  int starts[2], nstarts = 0;
  for (const ril_common::Foot stance : {ril_common::Foot::kLeft, ril_common::Foot::kRight}) {
    if (request.first_foot >= 0 && int(ril_common::other(stance)) != request.first_foot) continue;
    const float h = float(heuristic.bound(start_sole[int(stance)], stance, goal));
    if (!std::isfinite(h)) continue;
    start_h = std::isfinite(start_h) ? std::max(start_h, double(h)) : double(h);
    starts[nstarts++] = states.addStart(start_sole[int(stance)], stance, h);
  }
  if (nstarts == 0) return false;
  heap.reset(f_scale());
  for (int i = 0; i < nstarts; ++i) push(starts[i]);
  return true;
}

// The steps of the path to state `last` (its start state excluded); returns that start state.
int FootstepPlanner::Impl::extract(int last, std::vector<ril_common::Footstep>* steps) const {
  std::vector<int> chain;
  for (int n = last; n >= 0; n = states[n].parent) chain.push_back(n);
  std::reverse(chain.begin(), chain.end());
  steps->clear();
  for (size_t i = 1; i < chain.size(); ++i) steps->push_back({states[chain[i]].foot(), states.pose(states[chain[i]]), 0});
  return chain.front();
}

// Durations and the cost of the steps, as executed from the request's stance (steps that move
// nothing dropped).
double FootstepPlanner::Impl::finishSteps(const PlanRequest& request, std::vector<ril_common::Footstep>* steps) const {
  ril_common::Pose2 feet_now[2] = {request.left, request.right};
  double cost = 0;
  std::vector<ril_common::Footstep> kept;
  for (ril_common::Footstep s : *steps) {
    ril_common::Pose2& moving = feet_now[int(s.foot)];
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
  std::vector<ril_common::Footstep> steps;
  extract(goal_parent, &steps);
  const ril_common::Foot last = states[goal_parent].foot(), other = ril_common::other(last);
  steps.push_back({other, goal_sole[int(other)], 0});
  steps.push_back({last, goal_sole[int(last)], 0});
  const double cost = finishSteps(request, &steps);
  if (completed) result.iterations.push_back({seconds(call->t0), eps, cost, result.expansions, long(states.size())});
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
void FootstepPlanner::Impl::refine(const ril_common::DistanceMap& on, const PlanRequest& request, PlanResult* result) const {
  result->lattice_cost = result->cost;
  if (!o.refine) return;
  refinePlan(o, feet, on, request.left, request.right, &result->steps);
  result->cost = finishSteps(request, &result->steps);
}

// The limit that ended the search ("": none, it converged or stopped at its first plan).
std::string FootstepPlanner::Impl::limitReason(Stop stop, double budget) const {
  switch (stop) {
    case Stop::kTime: return fmt("the time budget of %.3f s (%.0f states)", budget, double(states.size()));
    case Stop::kExpansions: return fmt("the limit of %.0f expansions (search/max_expansions)", double(max_expansions));
    case Stop::kStates: return fmt("the limit of %.0f states (search/max_states)", double(o.max_states));
    case Stop::kDone: break;
  }
  return "";
}

PlanLimit FootstepPlanner::Impl::limitOf(Stop stop) {
  switch (stop) {
    case Stop::kTime: return PlanLimit::kTime;
    case Stop::kExpansions: return PlanLimit::kExpansions;
    case Stop::kStates: return PlanLimit::kStates;
    case Stop::kDone: break;
  }
  return PlanLimit::kNone;
}

// ARA* from the request's stance to the goal stance `goal`.
PlanResult FootstepPlanner::Impl::search(const ril_common::DistanceMap& on, const PlanRequest& request, const ril_common::Pose2& goal,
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
  result.limit = limitOf(stop);
  if (result.solutions > 0) {
    refine(on, request, &result);
    const std::string stopped = limitReason(stop, call->budget);
    return call->finish(PlanStatus::kSolved,
                        stopped.empty() ? result.reason : fmt("stopped at epsilon %.2f by ", result.epsilon) + stopped);
  }
  if (stop == Stop::kTime || stop == Stop::kExpansions) {
    result.epsilon = eps;
    return call->finish(PlanStatus::kTimeout, "no plan within " + limitReason(stop, call->budget) +
                                                  fmt(" (searching at epsilon %.2f)", eps));
  }
  return closestStance(on, request, goal, stop, call);
}

// No plan: the reachable stance nearest to the goal (by the heuristic), feet closed there.
PlanResult FootstepPlanner::Impl::closestStance(const ril_common::DistanceMap& on, const PlanRequest& request, const ril_common::Pose2& goal,
                                                Stop stop, PlanCall* call) {
  PlanResult& result = call->result;
  int best = -1;
  for (int i = 0; i < int(states.size()); ++i)
    if (states[i].is(Node::kFree) && std::isfinite(states[i].g) && (best < 0 || states[i].h < states[best].h)) best = i;
  std::vector<ril_common::Footstep> steps;
  extract(best, &steps);
  const ril_common::Foot last = states[best].foot(), other = ril_common::other(last);
  const ril_common::Pose2 sole = states.pose(states[best]);
  const ril_common::Pose2 beside = compose(sole, {0, last == ril_common::Foot::kLeft ? -o.foot_separation : o.foot_separation, 0});
  if (feet.free(on, beside, other)) steps.push_back({other, beside, 0});
  result.cost = finishSteps(request, &steps);
  result.steps = std::move(steps);
  refine(on, request, &result);
  result.epsilon = eps;
  result.goal = bodyOf(last == ril_common::Foot::kLeft ? sole : beside, last == ril_common::Foot::kLeft ? beside : sole);
  const std::string why = stop == Stop::kStates
                              ? "the search reached " + limitReason(stop, call->budget) + fmt(" at epsilon %.2f before any plan", eps)
                              : std::string("no footstep sequence reaches the goal");
  return call->finish(PlanStatus::kApproximate,
                      why + fmt("; the plan ends at the closest stance reached, %.3f m from the goal",
                                std::hypot(result.goal.x - goal.x, result.goal.y - goal.y)));
}

PlanResult FootstepPlanner::plan(const ril_common::DistanceMap& map, const PlanRequest& request) {
  if (FootstepPlanner* c = impl_->coarsePlanner(map.grid().resolution)) return c->plan(map, request);
  PlanCall call;
  Impl& m = *impl_;
  call.result.cell_size = options_.cell_size;
  call.result.num_angle_bins = options_.num_angle_bins;
  call.result.max_states = options_.max_states;
  call.result.refine = options_.refine;
  call.budget = request.time_budget >= 0 ? request.time_budget : options_.allocated_time;
  m.max_expansions = request.max_expansions >= 0 ? request.max_expansions : options_.max_expansions;
  try {
    if (const std::string why = m.startError(map, request); !why.empty())
      return call.finish(PlanStatus::kInfeasibleStart, why);
    ril_common::Pose2 goal;
    if (!m.freeGoal(map, request.goal, &goal, &call.result.reason))
      return call.finish(PlanStatus::kInfeasibleGoal,
                         fmt("no free stance at the goal: both feet standing within %.3f m and %.3f rad of it overlap an "
                             "obstacle or leave the map",
                             options_.goal_tolerance_xy, options_.goal_tolerance_yaw));
    m.heuristic.prepare(map, goal);
    m.map = &map;
    if (!m.heuristic.reachable(request.left, ril_common::Foot::kLeft) && !m.heuristic.reachable(request.right, ril_common::Foot::kRight))
      return m.planToStandIn(*this, map, request, goal, &call);
    call.result.goal = goal;
    if (m.standsAt(request, goal)) {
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
