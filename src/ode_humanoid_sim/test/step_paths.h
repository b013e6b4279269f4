// Footstep sequences for walking tests and benchmarks (ROS-free): the steps that take the body
// through waypoints within the step limits.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "ril_common/footsteps.h"

namespace ode_humanoid_sim {

// Footsteps that take the body (the point between the soles, its heading) from `body` through
// the waypoints: every step moves the body forward by at most `stride`; sideways moves and
// turns are made by the foot on that side (the other one closes up), by at most `side_step`
// and `turn`, a turning foot set out a little so that its heel clears the other foot. Ends
// with the feet side by side.
inline std::vector<ril_common::Footstep> planPath(const ril_common::StepLimits& limits, ril_common::Pose2 body, const std::vector<ril_common::Pose2>& waypoints,
                                      double duration = 0.5, double stride = 0.06, double side_step = 0.04,
                                      double turn = 0.3, int first_foot = -1) {
  const double half = limits.standing_separation / 2;
  const auto nominal = [&](const ril_common::Pose2& b, ril_common::Foot f) {
    return compose(b, {0, (f == ril_common::Foot::kLeft ? 1.0 : -1.0) * half, 0});
  };
  ril_common::Pose2 feet[2] = {nominal(body, ril_common::Foot::kLeft), nominal(body, ril_common::Foot::kRight)};
  std::vector<ril_common::Footstep> steps;
  const auto add = [&](ril_common::Foot f, const ril_common::Pose2& target) {
    steps.push_back({f, target, duration});
    feet[static_cast<int>(f)] = target;
  };
  ril_common::Foot next = first_foot == 1 ? ril_common::Foot::kRight : ril_common::Foot::kLeft;
  bool first = first_foot < 0;
  for (const ril_common::Pose2& w : waypoints) {
    for (int guard = 0; guard < 2000; ++guard) {
      const ril_common::Pose2 d = relative(body, w);
      if (std::hypot(d.x, d.y) < 1e-4 && std::abs(d.yaw) < 1e-4) break;
      if (first) {  // lead with the foot on the side of the turn or the sideways move
        next = (std::abs(d.yaw) > 1e-4 ? d.yaw : d.y) >= 0 ? ril_common::Foot::kLeft : ril_common::Foot::kRight;
        first = false;
      }
      const double side = next == ril_common::Foot::kLeft ? 1.0 : -1.0;
      ril_common::Pose2 inc;
      inc.x = std::clamp(d.x, -0.7 * limits.max_backward, stride);
      if (d.yaw * side > 0) inc.yaw = std::clamp(d.yaw, -turn, turn);
      const double out = inc.yaw != 0 ? 0.01 + 0.06 * std::abs(std::sin(inc.yaw)) : 0.0;
      if (d.y * side > 0) inc.y = std::clamp(d.y, -side_step, side_step);
      // Sideways within side_step of where the stance foot is (it may stand out itself).
      ril_common::Pose2 target;
      for (int k = 0; k < 20; ++k) {
        target = compose(compose(body, inc), {0, side * (half + out), 0});
        const double excess =
            side * relative(feet[static_cast<int>(other(next))], target).y - 2 * half - side_step;
        if (excess <= 1e-6) break;
        inc.y -= side * (excess + 1e-4);
      }
      body = compose(body, inc);
      add(next, target);
      next = other(next);
    }
  }
  for (int k = 0; k < 2; ++k, next = other(next)) {  // close up
    const ril_common::Pose2 n = nominal(body, next), d = relative(feet[static_cast<int>(next)], n);
    if (std::hypot(d.x, d.y) > 1e-4 || std::abs(d.yaw) > 1e-4) add(next, n);
  }
  return steps;
}

}  // namespace ode_humanoid_sim
