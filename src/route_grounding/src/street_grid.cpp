#include "street_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "route_grounding/route_generator.h"

namespace route_grounding {

using ode_humanoid_sim::Landmark;

const std::vector<Spot> StreetGrid::kNone;

Eigen::Vector2i unit(int dir) {
  static const Eigen::Vector2i kUnit[kDirections] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
  return kUnit[dir];
}

double yawOf(int dir) { return dir * M_PI / 2 - (dir == 3 ? 2 * M_PI : 0); }

StreetGrid::StreetGrid(const ode_humanoid_sim::WorldModel& world) : pitch_(world.pitch()) {
  const std::string where = "world '" + world.source() + "': ";
  if (pitch_ <= 0) throw GeneratorError(where + "<ril:city> has no positive pitch");
  for (const Landmark& l : world.landmarks())
    if (l.has_at) nodes_.insert({l.at.x(), l.at.y()});
  if (nodes_.empty())
    throw GeneratorError(where + "no crossroads (<ril:landmark at=\"I(i,j)\">): no street grid");
  std::map<std::string, int> definite_count;
  for (const Landmark& l : world.landmarks()) definite_count[l.name] += l.definite;
  for (const Landmark& l : world.landmarks()) {
    if (l.definite && definite_count[l.name] == 1) addDefinite(l);  // a name told twice is no landmark
    else if (!l.definite && l.has_block) addBuilding(l);
  }
  for (const ode_humanoid_sim::WorldBox& b : world.staticBoxes())
    if (b.bounds().max().z() > kGroundTop) boxes_.push_back(b);
  bool any_definite = false;
  for (const Spot& s : spots_) any_definite |= s.definite();
  if (!any_definite)
    throw GeneratorError(where + "no definite landmark with a facade facing a street between two "
                                 "neighbouring crossroads");
}

double StreetGrid::clearance(const Eigen::Vector2d& p) const {
  double nearest = std::numeric_limits<double>::infinity();
  for (const ode_humanoid_sim::WorldBox& b : boxes_) {
    // In the box's frame, seen from above: the excess over its half sizes along each axis.
    const Eigen::Vector3d q = b.pose.inverse() * Eigen::Vector3d(p.x(), p.y(), b.pose.translation().z());
    const Eigen::Vector2d out = (q.head<2>().cwiseAbs() - b.size.head<2>() / 2).cwiseMax(0.0);
    nearest = std::min(nearest, out.norm());
  }
  return nearest;
}

StreetGrid::Key StreetGrid::keyOf(const Eigen::Vector2i& n, int dir) {
  const Eigen::Vector2i lower = dir < 2 ? n : Eigen::Vector2i(n + unit(dir));
  return {{lower.x(), lower.y()}, dir % 2};
}

const std::vector<Spot>& StreetGrid::spotsBeside(const Eigen::Vector2i& n, int dir) const {
  const auto it = beside_.find(keyOf(n, dir));
  return it == beside_.end() ? kNone : it->second;
}

const Landmark* StreetGrid::definiteInBlock(const Eigen::Vector2i& block) const {
  const auto it = definite_blocks_.find({block.x(), block.y()});
  return it == definite_blocks_.end() ? nullptr : it->second;
}

// At the facade centre's foot on the street's centre line; the side is where the facade
// stands from the line.
void StreetGrid::addDefinite(const Landmark& l) {
  if (!l.has_street || !l.has_facade) return;
  Eigen::Vector2i a = l.between[0], b = l.between[1];
  if (!hasNode(a) || !hasNode(b) || (b - a).cwiseAbs().sum() != 1) return;
  if (b.x() < a.x() || b.y() < a.y()) std::swap(a, b);
  const Eigen::Vector2d c = l.facade_centre.head<2>();
  const bool x_street = l.street.axis == 'x';  // runs north-south
  const double line = l.street.index * pitch_;
  const Eigen::Vector2d point = x_street ? Eigen::Vector2d(line, c.y()) : Eigen::Vector2d(c.x(), line);
  const double along = x_street ? point.y() - a.y() * pitch_ : point.x() - a.x() * pitch_;
  if (along <= 0 || along >= pitch_) return;  // the facade is not beside this segment
  const double lateral = x_street ? c.x() - line : c.y() - line;
  const int toward = x_street ? (lateral > 0 ? 0 : 2) : (lateral > 0 ? 1 : 3);
  addSpot(l, a, b, point, toward);
  if (l.has_block) definite_blocks_[{l.block.x(), l.block.y()}] = &l;
}

// On every side of its block that it faces (all of them unless it names one street).
void StreetGrid::addBuilding(const Landmark& l) {
  const Eigen::Vector2i o = l.block;
  struct Side {
    Eigen::Vector2i a, b;
    int toward;
    char axis;
    int index;
  };
  const Side sides[] = {{o, o + Eigen::Vector2i(1, 0), 1, 'y', o.y()},
                        {o + Eigen::Vector2i(0, 1), o + Eigen::Vector2i(1, 1), 3, 'y', o.y() + 1},
                        {o, o + Eigen::Vector2i(0, 1), 0, 'x', o.x()},
                        {o + Eigen::Vector2i(1, 0), o + Eigen::Vector2i(1, 1), 2, 'x', o.x() + 1}};
  for (const Side& s : sides) {
    if (l.has_street && !(l.street.axis == s.axis && l.street.index == s.index)) continue;
    if (!hasNode(s.a) || !hasNode(s.b)) continue;
    addSpot(l, s.a, s.b, (position(s.a) + position(s.b)) / 2, s.toward);
  }
}

void StreetGrid::addSpot(const Landmark& l, const Eigen::Vector2i& a, const Eigen::Vector2i& b,
                         const Eigen::Vector2d& point, int toward) {
  Spot s{&l, a, b, point, toward};
  spots_.push_back(s);
  const int dir = a.x() != b.x() ? 0 : 1;
  beside_[keyOf(a, dir)].push_back(s);
}

}  // namespace route_grounding
