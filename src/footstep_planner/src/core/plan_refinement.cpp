#include "footstep_planner/plan_refinement.h"

#include <cmath>
#include <utility>

namespace footstep_planner {

using ril_common::Foot;
using ril_common::Footstep;
using ril_common::Pose2;
using ril_common::wrapAngle;

namespace {

struct Print {
  Foot foot;
  Pose2 pose;
};

// The plan as a chain of soles: chain[0] is the stance of the first step, chain[i] (i >= 1) the
// plan's step i - 1; each step goes from the sole before it (the other foot) to its own.
class Refiner {
 public:
  Refiner(const FootstepPlannerOptions& o, const FootChecker& feet, const ril_common::DistanceMap& map, std::vector<Print> chain,
          const Pose2& first_swing_start)
      : o_(o), feet_(feet), map_(map), chain_(std::move(chain)), first_swing_start_(first_swing_start) {}

  const std::vector<Print>& chain() const { return chain_; }

  // Pattern search over each movable sole: 8 directions, each also with a turn either way, at
  // shrinking scales; a move is taken when it lowers the cost of the sole's two steps.
  int descend() {
    static const double kDirs[8][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1},
                                       {M_SQRT1_2, M_SQRT1_2}, {M_SQRT1_2, -M_SQRT1_2}, {-M_SQRT1_2, M_SQRT1_2}, {-M_SQRT1_2, -M_SQRT1_2}};
    constexpr double kTurnPerMetre = 5.0;  // rad of turn tried with a move of 1 m (0.1 rad at 2 cm)
    constexpr int kMaxPasses = 50;
    int moves = 0;
    for (const double s : {0.02, 0.01, 0.005, 0.0025, 0.001}) {
      for (int pass = 0; pass < kMaxPasses; ++pass) {
        bool moved = false;
        for (size_t i = 1; i < movableEnd(); ++i) {
          const Print& before = chain_[i - 1];
          const Print& after = chain_[i + 1];
          double best = cost(before, chain_[i]) + cost(chain_[i], after) - 1e-9;
          Print pick = chain_[i];
          bool found = false;
          for (const auto& dir : kDirs)
            for (const double turn : {0.0, s * kTurnPerMetre, -s * kTurnPerMetre}) {
              Print p = chain_[i];
              p.pose.x += s * dir[0], p.pose.y += s * dir[1], p.pose.yaw = wrapAngle(p.pose.yaw + turn);
              const double c = cost(before, p) + cost(p, after);
              if (c >= best || !validStep(before, p) || !validStep(p, after) || !feet_.free(map_, p.pose, p.foot))
                continue;
              best = c, pick = p, found = true;
            }
          if (found) chain_[i] = pick, moved = true, ++moves;
        }
        if (!moved) break;
      }
    }
    return moves;
  }

  // Drops one pair of steps somewhere (the smallest window of soles whose respaced remainder is
  // valid and cheaper, the earliest of those); false: none found.
  bool dropPair() {
    constexpr size_t kMaxWindow = 12;  // soles respaced at most
    const double now = total(chain_);
    for (size_t len = 2; len <= kMaxWindow; ++len)
      for (size_t a = 1; a + len <= movableEnd(); ++a) {
        std::vector<Print> trial;
        if (!respaced(a, a + len - 1, &trial)) continue;
        if (total(trial) >= now - 1e-9) continue;
        chain_.swap(trial);
        return true;
      }
    return false;
  }

 private:
  // Soles 1 .. movableEnd() - 1 may change; the last two (the closing stance) stay.
  size_t movableEnd() const { return chain_.size() >= 2 ? chain_.size() - 2 : 0; }

  double cost(const Print& stance, const Print& swing) const { return o_.stepCost(stance.pose, swing.pose); }
  double total(const std::vector<Print>& chain) const {
    double c = 0;
    for (size_t i = 1; i < chain.size(); ++i) c += cost(chain[i - 1], chain[i]);
    return c;
  }
  // A step from `stance` to `swing` the search could have taken: within the bounds, the feet's
  // rectangles apart.
  bool validStep(const Print& stance, const Print& swing) const {
    if (!o_.withinBounds(o_.stepAsLeft(stance.pose, swing.pose, swing.foot))) return false;
    const bool left = swing.foot == Foot::kLeft;
    return feetGap(o_, left ? swing.pose : stance.pose, left ? stance.pose : swing.pose) >= 0;
  }

  // The sole of `foot` before chain index i (the request's stance if it has not stepped yet).
  Pose2 soleBefore(size_t i, Foot foot) const {
    for (size_t k = i; k-- > 0;)
      if (chain_[k].foot == foot) return chain_[k].pose;
    return first_swing_start_;
  }

  // The chain with soles a..b (1 <= a < b < movableEnd()) replaced by two fewer: each foot's
  // soles in the window spread evenly (by length) along its track from its sole before the
  // window to its sole after it, headings interpolated along it. False if a changed step is
  // invalid or a new sole collides.
  bool respaced(size_t a, size_t b, std::vector<Print>* out) const {
    out->assign(chain_.begin(), chain_.begin() + a);
    std::vector<Print> window;
    for (size_t k = a; k + 2 <= b; ++k) window.push_back(chain_[k]);  // the new window's feet, in order
    for (const Foot foot : {chain_[a].foot, chain_[a + 1].foot}) {
      std::vector<Pose2> track{soleBefore(a, foot)};
      for (size_t k = a; k <= b; ++k)
        if (chain_[k].foot == foot) track.push_back(chain_[k].pose);
      track.push_back(chain_[b + 1].foot == foot ? chain_[b + 1].pose : chain_[b + 2].pose);
      std::vector<double> along{0};
      for (size_t k = 1; k < track.size(); ++k)
        along.push_back(along.back() + std::hypot(track[k].x - track[k - 1].x, track[k].y - track[k - 1].y));
      const int parts = int(track.size()) - 2;  // soles of this foot in the window, one fewer after
      int j = 0;
      for (Print& p : window) {
        if (p.foot != foot) continue;
        const double at = along.back() * double(++j) / parts;
        size_t k = 1;
        while (k + 1 < track.size() && along[k] < at) ++k;
        const double span = along[k] - along[k - 1];
        const double t = span > 1e-12 ? (at - along[k - 1]) / span : 1.0;
        const Pose2& u = track[k - 1];
        const Pose2& v = track[k];
        p.pose = {u.x + t * (v.x - u.x), u.y + t * (v.y - u.y), wrapAngle(u.yaw + t * wrapAngle(v.yaw - u.yaw))};
      }
    }
    for (const Print& p : window) {
      if (!validStep(out->back(), p) || !feet_.free(map_, p.pose, p.foot)) return false;
      out->push_back(p);
    }
    if (!validStep(out->back(), chain_[b + 1])) return false;
    out->insert(out->end(), chain_.begin() + b + 1, chain_.end());
    return true;
  }

  const FootstepPlannerOptions& o_;
  const FootChecker& feet_;
  const ril_common::DistanceMap& map_;
  std::vector<Print> chain_;
  Pose2 first_swing_start_;
};

}  // namespace

RefinementStats refinePlan(const FootstepPlannerOptions& options, const FootChecker& feet, const ril_common::DistanceMap& map,
                           const Pose2& left, const Pose2& right, std::vector<Footstep>* steps) {
  RefinementStats stats;
  if (steps->size() < 3) return stats;
  for (size_t i = 1; i < steps->size(); ++i)
    if ((*steps)[i].foot == (*steps)[i - 1].foot) return stats;
  const Foot first = steps->front().foot;
  const Foot stance = ril_common::other(first);
  std::vector<Print> chain{{stance, stance == Foot::kLeft ? left : right}};
  for (const Footstep& s : *steps) chain.push_back({s.foot, s.target});
  Refiner refiner(options, feet, map, std::move(chain), first == Foot::kLeft ? left : right);
  stats.moves += refiner.descend();
  while (refiner.dropPair()) {
    ++stats.pairs_removed;
    stats.moves += refiner.descend();
  }
  std::vector<Footstep> out;
  for (size_t i = 1; i < refiner.chain().size(); ++i)
    out.push_back({refiner.chain()[i].foot, refiner.chain()[i].pose, 0});
  steps->swap(out);
  return stats;
}

}  // namespace footstep_planner
