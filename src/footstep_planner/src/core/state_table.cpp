#include "state_table.h"

#include <cmath>

namespace footstep_planner {
namespace detail {

using ril_common::compose;
using ril_common::wrapAngle;

ril_common::Pose2 standingSoleOf(const FootstepPlannerOptions& o, const ril_common::Pose2& body, ril_common::Foot foot) {
  const double half = o.foot_separation / 2;
  return compose(body, {0, foot == ril_common::Foot::kLeft ? half : -half, 0});
}

StateLattice::StateLattice(const FootstepPlannerOptions& o) : o_(o), bin_width_(2 * M_PI / o.num_angle_bins) {
  for (int b = 0; b < o_.num_angle_bins; ++b) {
    const double yaw = wrapAngle(b * bin_width_);
    heading_.push_back({yaw, std::cos(yaw), std::sin(yaw)});
  }
  for (int f = 0; f < 2; ++f) {
    table_[f].resize(o_.num_angle_bins);
    for (int b = 0; b < o_.num_angle_bins; ++b) {
      const ril_common::Pose2 stance = cellPose(0, 0, b);
      for (const StepDisplacement& d : o_.footsteps) {
        int ix = 0, iy = 0, bin = 0;
        const ril_common::Foot swing = ril_common::other(ril_common::Foot(f));
        if (!snap(stance, swing, d, &ix, &iy, &bin)) continue;
        table_[f][b].push_back({ix, iy, bin - b, o_.stepCost(stance, cellPose(ix, iy, bin)), bin});
      }
    }
  }
}

// `stance` in state grid coordinates (origin at the map's). Of the neighbouring cells and bins,
// the nearest to the exact target that keeps a step inside the bounds inside them (the set may
// hold steps beyond foot/max, as the NAO set does: those are kept as they are).
bool StateLattice::snap(const ril_common::Pose2& stance, ril_common::Foot swing, const StepDisplacement& d, int* ix, int* iy, int* bin) const {
  const ril_common::Pose2 rel = swing == ril_common::Foot::kLeft ? ril_common::Pose2{d.x, d.y, d.theta} : ril_common::Pose2{d.x, -d.y, -d.theta};
  const ril_common::Pose2 t = compose(stance, rel);
  const bool bounded = o_.withinBounds(d);
  const double fx = t.x / o_.cell_size - 0.5, fy = t.y / o_.cell_size - 0.5;
  const double fb = (stance.yaw + rel.yaw) / bin_width_;
  double best = kInf;
  *ix = *iy = *bin = 0;
  for (const int cb : {int(std::floor(fb)), int(std::ceil(fb))})
    for (const int cx : {int(std::floor(fx)), int(std::ceil(fx))})
      for (const int cy : {int(std::floor(fy)), int(std::ceil(fy))}) {
        const ril_common::Pose2 p = cellPose(cx, cy, cb);
        const double err = std::hypot(p.x - t.x, p.y - t.y) + 0.1 * std::abs(wrapAngle(p.yaw - t.yaw));
        if (err >= best || (bounded && !o_.withinBounds(o_.stepAsLeft(stance, p, swing)))) continue;
        best = err, *ix = cx, *iy = cy, *bin = cb;
      }
  *bin = wrapBin(*bin);
  return std::isfinite(best);
}

void StateTable::clear(double origin_x, double origin_y, size_t capacity) {
  slots_.assign(1 << 16, -1);
  size_ = 0;
  nodes_.clear();
  nodes_.reserve(capacity);
  start_poses_.clear();
  origin_x_ = origin_x, origin_y_ = origin_y;
}

int StateTable::addStart(const ril_common::Pose2& sole, ril_common::Foot stance, float h) {
  Node n;
  n.set(Node::kRight, stance == ril_common::Foot::kRight);
  n.set(Node::kFree, true);
  n.start = int8_t(start_poses_.size());
  start_poses_.push_back(sole);
  n.g = 0;
  n.h = h;
  nodes_.push_back(n);
  return int(nodes_.size()) - 1;
}

// Doubles the slots (at half load: short probe runs), re-inserting every node.
void StateTable::grow() {
  std::vector<int32_t> old(slots_.size() * 2, -1);
  old.swap(slots_);
  for (const int32_t v : old) {
    if (v < 0) continue;
    size_t i = slot(keyOf(v));
    while (slots_[i] >= 0) i = (i + 1) & (slots_.size() - 1);
    slots_[i] = v;
  }
}

}  // namespace detail
}  // namespace footstep_planner
