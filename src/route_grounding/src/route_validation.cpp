// validateRoute: every fact a generated route relies on, checked against the world file's
// metadata directly (facade normals, blocks, crossroads), not through the StreetGrid the
// generator reasons with.
#include <cmath>

#include "route_grounding/route_generator.h"

namespace route_grounding {

using ode_humanoid_sim::Landmark;
using ode_humanoid_sim::WorldModel;

namespace {

constexpr double kEps = 1e-6;

std::string str(const Eigen::Vector2i& n) {
  return "I(" + std::to_string(n.x()) + "," + std::to_string(n.y()) + ")";
}
std::string str(const Segment& s) { return str(s.from) + "-" + str(s.to); }
double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

class Checker {
 public:
  Checker(const WorldModel& world, const GeneratedRoute& route, double tolerance_fraction)
      : world_(world), route_(route), pitch_(world.pitch()), tolerance_(tolerance_fraction * pitch_) {}

  std::vector<std::string> run() {
    checkStart();
    checkPath();
    checkDestination();
    for (const LandmarkClaim& c : route_.claims) checkClaim(c);
    return problems_;
  }

 private:
  void fail(const std::string& what) { problems_.push_back(what); }

  bool isCrossroads(const Eigen::Vector2i& n) const {
    for (const Landmark& l : world_.landmarks())
      if (l.has_at && l.at == n) return true;
    return false;
  }
  bool validSegment(const Segment& s, const std::string& what) {
    if ((s.to - s.from).cwiseAbs().sum() == 1 && isCrossroads(s.from) && isCrossroads(s.to)) return true;
    fail(what + ": " + str(s) + " is not a street between two neighbouring crossroads");
    return false;
  }
  Eigen::Vector2d node(const Eigen::Vector2i& n) const { return n.cast<double>() * pitch_; }
  static Eigen::Vector2d direction(const Segment& s) { return (s.to - s.from).cast<double>(); }

  // The point and heading lie on the centre line of a street between neighbouring crossroads.
  void checkStart() {
    const Eigen::Vector2d p(route_.start.x, route_.start.y);
    const Eigen::Vector2d u(std::cos(route_.start.yaw), std::sin(route_.start.yaw));
    const Eigen::Vector2d g = p / pitch_;
    const bool on_x = std::abs(g.x() - std::round(g.x())) < kEps && std::abs(u.x()) < kEps;
    const bool on_y = std::abs(g.y() - std::round(g.y())) < kEps && std::abs(u.y()) < kEps;
    if (!on_x && !on_y) {
      fail("start: not on a street's centre line heading along it");
      return;
    }
    const Eigen::Vector2i a = on_x ? Eigen::Vector2i(int(std::round(g.x())), int(std::floor(g.y())))
                                   : Eigen::Vector2i(int(std::floor(g.x())), int(std::round(g.y())));
    validSegment({a, a + (on_x ? Eigen::Vector2i(0, 1) : Eigen::Vector2i(1, 0))}, "start");
  }

  void checkPath() {
    const auto& w = route_.waypoints;
    if (w.size() < 2) return fail("waypoints: fewer than two");
    if ((w.front() - Eigen::Vector2d(route_.start.x, route_.start.y)).norm() > kEps)
      fail("waypoints: the first is not the start");
    if ((w.back() - route_.destination.point).norm() > kEps)
      fail("waypoints: the last is not the destination");
    for (size_t i = 1; i < w.size(); ++i)
      if (std::min(std::abs(w[i].x() - w[i - 1].x()), std::abs(w[i].y() - w[i - 1].y())) > kEps)
        fail("waypoints " + std::to_string(i - 1) + "-" + std::to_string(i) + ": not along a street");
  }

  // The route's path goes through `q` heading `u` (within the tolerance along the street).
  bool onPath(const Eigen::Vector2d& q, const Eigen::Vector2d& u) const {
    const auto& w = route_.waypoints;
    for (size_t i = 1; i < w.size(); ++i) {
      const Eigen::Vector2d piece = w[i] - w[i - 1];
      const double length = piece.norm();
      if (length < kEps || (piece / length - u).norm() > kEps) continue;
      const double s = u.dot(q - w[i - 1]);
      if (std::abs(cross(u, q - w[i - 1])) < kEps && s > -tolerance_ && s < length + tolerance_) return true;
    }
    return false;
  }

  // A definite landmark's facade beside `s`, at `along` from s.from, on `side` by its normal.
  void checkFacade(const std::string& what, const std::string& name, const Segment& s, double along,
                   const std::string& side) {
    const Landmark* l = world_.landmark(name);
    if (!l || !l->has_facade || !l->has_street) return fail(what + ": no definite landmark " + name + " with a facade");
    const bool same = (l->between[0] == s.from && l->between[1] == s.to) ||
                      (l->between[0] == s.to && l->between[1] == s.from);
    if (!same) return fail(what + ": " + name + " does not face " + str(s));
    const Eigen::Vector2d u = direction(s);
    const double facade_along = u.dot(l->facade_centre.head<2>() - node(s.from));
    if (std::abs(facade_along - along) > tolerance_)
      fail(what + ": " + name + "'s facade is " + std::to_string(facade_along) + " m along " + str(s) +
           ", not " + std::to_string(along));
    const bool left = cross(u, -l->facade_normal.head<2>()) > 0;  // the building lies behind its facade
    if (!side.empty() && side != (left ? "LEFT" : "RIGHT"))
      fail(what + ": " + name + " is on the " + (left ? "LEFT" : "RIGHT") + " of " + str(s) + ", not " + side);
  }

  // The block beside `s` on `side`.
  static Eigen::Vector2i blockBeside(const Segment& s, const std::string& side) {
    const Eigen::Vector2i u = s.to - s.from;
    const Eigen::Vector2i v = side == "LEFT" ? Eigen::Vector2i(-u.y(), u.x()) : Eigen::Vector2i(u.y(), -u.x());
    const Eigen::Vector2i lower = s.from.cwiseMin(s.to);
    return lower + v.cwiseMin(Eigen::Vector2i::Zero());
  }
  void checkBlock(const std::string& what, const std::string& name, const Segment& s, const std::string& side) {
    const Eigen::Vector2i b = blockBeside(s, side);
    for (const Landmark& l : world_.landmarks())
      if (l.name == name && l.has_block && l.block == b) return;
    fail(what + ": no " + name + " in block B(" + std::to_string(b.x()) + "," + std::to_string(b.y()) +
         "), the " + side + " of " + str(s));
  }

  void checkClaim(const LandmarkClaim& c) {
    const std::string what = "line " + std::to_string(c.instruction + 1) + " (" + c.landmark + ")";
    if (!validSegment(c.segment, what)) return;
    const Eigen::Vector2d u = direction(c.segment);
    if (!onPath(node(c.segment.from) + c.along * u, u)) fail(what + ": not on the route's path along " + str(c.segment));
    switch (c.kind) {
      case LandmarkClaim::Kind::kCrossroads:
        if (std::abs(c.along - pitch_) > kEps) fail(what + ": a crossroads claim not at the segment's end");
        return;
      case LandmarkClaim::Kind::kBlock:
        return checkBlock(what, c.landmark, c.segment, c.side);
      case LandmarkClaim::Kind::kBeside:
        const Landmark* l = world_.landmark(c.landmark);
        if (l && l->definite) return checkFacade(what, c.landmark, c.segment, c.along, c.side);
        if (c.side.empty()) return fail(what + ": an indefinite landmark claimed without a side");
        return checkBlock(what, c.landmark, c.segment, c.side);
    }
  }

  void checkDestination() {
    const Destination& d = route_.destination;
    if (!validSegment(d.segment, "destination")) return;
    const Eigen::Vector2d u = direction(d.segment);
    if ((node(d.segment.from) + d.along * u - d.point).norm() > kEps || d.along < -kEps || d.along > pitch_ + kEps)
      fail("destination: its point is not " + std::to_string(d.along) + " m along " + str(d.segment));
    if (std::abs(d.tolerance - tolerance_) > kEps) fail("destination: tolerance is not CITY.md's");
    if ((Eigen::Vector2d(std::cos(d.heading), std::sin(d.heading)) - u).norm() > kEps)
      fail("destination: the heading is not along " + str(d.segment));
    if (d.landmark == "CrossRoads") {
      if ((d.point - node(d.segment.to)).norm() > kEps) fail("destination: a crossroads stop off the crossroads");
      return;
    }
    checkFacade("destination", d.landmark, d.segment, d.along, d.side);
    for (const std::string& other : d.also)
      if (!world_.landmark(other)) fail("destination: no landmark " + other);
  }

  const WorldModel& world_;
  const GeneratedRoute& route_;
  const double pitch_, tolerance_;
  std::vector<std::string> problems_;
};

}  // namespace

std::vector<std::string> validateRoute(const WorldModel& world, const GeneratedRoute& route,
                                       double tolerance_fraction) {
  return Checker(world, route, tolerance_fraction).run();
}

}  // namespace route_grounding
