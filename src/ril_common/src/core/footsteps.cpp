#include "ril_common/footsteps.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace ril_common {

double wrapAngle(double a) {
  a = std::remainder(a, 2 * M_PI);
  return a <= -M_PI ? a + 2 * M_PI : a;
}

Pose2 relative(const Pose2& a, const Pose2& b) {
  const double c = std::cos(a.yaw), s = std::sin(a.yaw);
  const double dx = b.x - a.x, dy = b.y - a.y;
  return {c * dx + s * dy, -s * dx + c * dy, wrapAngle(b.yaw - a.yaw)};
}

Pose2 compose(const Pose2& a, const Pose2& d) {
  const double c = std::cos(a.yaw), s = std::sin(a.yaw);
  return {a.x + c * d.x - s * d.y, a.y + s * d.x + c * d.y, wrapAngle(a.yaw + d.yaw)};
}

StepLimits loadStepLimits(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": cannot read the step limits: " + e.what());
  }
  StepLimits l;
  const auto get = [&](const char* key, double* out) {
    const YAML::Node n = root[key];
    if (!n) throw std::runtime_error(path + ": missing key '" + key + "'");
    try {
      *out = n.as<double>();
    } catch (const std::exception&) {
      throw std::runtime_error(path + ": '" + key + "' is not a number");
    }
    if (!(*out >= 0) || !std::isfinite(*out))
      throw std::runtime_error(path + ": '" + key + "' must be a finite number >= 0");
  };
  get("max_forward", &l.max_forward);
  get("max_backward", &l.max_backward);
  get("max_lateral", &l.max_lateral);
  get("max_yaw", &l.max_yaw);
  get("min_separation", &l.min_separation);
  get("standing_separation", &l.standing_separation);
  get("foot_length", &l.foot_length);
  get("foot_width", &l.foot_width);
  get("foot_front_offset", &l.foot_front_offset);
  get("min_duration", &l.min_duration);
  get("max_duration", &l.max_duration);
  get("max_foot_speed", &l.max_foot_speed);
  if (l.min_duration > l.max_duration)
    throw std::runtime_error(path + ": min_duration is greater than max_duration");
  if (l.foot_length <= 0 || l.foot_width <= 0)
    throw std::runtime_error(path + ": the foot outline must have a size");
  return l;
}

namespace {


struct P {
  double x, y;
};

std::array<P, 4> outline(const StepLimits& l, const Pose2& f) {
  const double c = std::cos(f.yaw), s = std::sin(f.yaw);
  const double hx = l.foot_length / 2, hy = l.foot_width / 2, o = l.foot_front_offset;
  const double xs[4] = {o + hx, o - hx, o - hx, o + hx}, ys[4] = {hy, hy, -hy, -hy};
  std::array<P, 4> out;
  for (int i = 0; i < 4; ++i) out[i] = {f.x + c * xs[i] - s * ys[i], f.y + s * xs[i] + c * ys[i]};
  return out;
}

double pointSegment(const P& p, const P& a, const P& b) {
  const double ux = b.x - a.x, uy = b.y - a.y;
  const double t = std::clamp(((p.x - a.x) * ux + (p.y - a.y) * uy) / (ux * ux + uy * uy), 0.0, 1.0);
  return std::hypot(p.x - a.x - t * ux, p.y - a.y - t * uy);
}

}  // namespace

double footGap(const StepLimits& l, const Pose2& a, const Pose2& b) {
  const auto pa = outline(l, a), pb = outline(l, b);
  // Separating axes of two rectangles: the edge normals of both. The largest separation
  // along any of them is negative iff they overlap (then it is minus the smallest depth).
  double separation = -std::numeric_limits<double>::infinity();
  for (const auto* poly : {&pa, &pb}) {
    for (int i = 0; i < 2; ++i) {
      const P& p0 = (*poly)[i];
      const P& p1 = (*poly)[i + 1];
      const double nx = p1.y - p0.y, ny = -(p1.x - p0.x), n = std::hypot(nx, ny);
      double amin = 1e9, amax = -1e9, bmin = 1e9, bmax = -1e9;
      for (const P& q : pa) {
        const double d = (q.x * nx + q.y * ny) / n;
        amin = std::min(amin, d), amax = std::max(amax, d);
      }
      for (const P& q : pb) {
        const double d = (q.x * nx + q.y * ny) / n;
        bmin = std::min(bmin, d), bmax = std::max(bmax, d);
      }
      separation = std::max(separation, std::max(bmin - amax, amin - bmax));
    }
  }
  if (separation < 0) return separation;
  double gap = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      gap = std::min(gap, pointSegment(pa[i], pb[j], pb[(j + 1) % 4]));
      gap = std::min(gap, pointSegment(pb[i], pa[j], pa[(j + 1) % 4]));
    }
  return gap;
}

StepViolation checkSteps(const StepLimits& l, const Pose2& left, const Pose2& right,
                         const std::vector<Footstep>& steps, int first_index) {
  Pose2 feet[2] = {left, right};
  for (size_t i = 0; i < steps.size(); ++i) {
    const Footstep& s = steps[i];
    const int index = first_index + static_cast<int>(i);
    const int swing = static_cast<int>(s.foot);
    const Pose2& stance = feet[1 - swing];
    const Pose2 d = relative(stance, s.target);
    const double outward = (s.foot == Foot::kLeft ? 1.0 : -1.0) * d.y;  // towards its own side
    const auto broken = [&](const char* quantity, double value, const char* limit, double bound,
                            const char* unit) {
      StepViolation v;
      v.step = index;
      v.limit = limit;
      v.value = value;
      v.bound = bound;
      char buf[256];
      std::snprintf(buf, sizeof buf, "step %d (%s foot): %s %.3f %s breaks %s %.3f %s", index,
                    toString(s.foot), quantity, value, unit, limit, bound, unit);
      v.message = buf;
      return v;
    };
    if (!std::isfinite(s.target.x) || !std::isfinite(s.target.y) || !std::isfinite(s.target.yaw) ||
        !std::isfinite(s.duration))
      return broken("non-finite value", std::nan(""), "finite", 0.0, "");
    if (s.duration < l.min_duration) return broken("duration", s.duration, "min_duration", l.min_duration, "s");
    if (s.duration > l.max_duration) return broken("duration", s.duration, "max_duration", l.max_duration, "s");
    if (d.x > l.max_forward) return broken("forward step", d.x, "max_forward", l.max_forward, "m");
    if (-d.x > l.max_backward) return broken("backward step", -d.x, "max_backward", l.max_backward, "m");
    if (outward - l.standing_separation > l.max_lateral)
      return broken("lateral step", outward - l.standing_separation, "max_lateral", l.max_lateral, "m");
    if (std::abs(d.yaw) > l.max_yaw) return broken("yaw change", std::abs(d.yaw), "max_yaw", l.max_yaw, "rad");
    if (outward <= 0)
      return broken("sideways distance to its own side", outward, "min_separation", l.min_separation, "m");
    const double gap = footGap(l, stance, s.target);
    if (gap < l.min_separation) return broken("gap between the feet", gap, "min_separation", l.min_separation, "m");
    const double travel = std::hypot(s.target.x - feet[swing].x, s.target.y - feet[swing].y);
    if (travel > l.max_foot_speed * s.duration)
      return broken("foot speed", travel / s.duration, "max_foot_speed", l.max_foot_speed, "m/s");
    feet[swing] = s.target;
  }
  return {};
}

}  // namespace ril_common
