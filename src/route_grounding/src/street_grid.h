// The street grid a WorldModel describes (internal to route_grounding): intersections where
// the world has crossroads, a street between every two neighbouring ones (shared/CITY.md),
// and what stands beside each street segment on either side.
#pragma once

#include <Eigen/Core>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "ode_humanoid_sim/world_model.h"

namespace route_grounding {

// Grid directions, counter-clockwise: east, north, west, south.
constexpr int kDirections = 4;
Eigen::Vector2i unit(int dir);
inline int leftOf(int dir) { return (dir + 1) % kDirections; }
inline int rightOf(int dir) { return (dir + 3) % kDirections; }
double yawOf(int dir);

// A landmark's place beside a street segment: a definite one at its facade, a Building at
// the middle of the block's side.
struct Spot {
  const ode_humanoid_sim::Landmark* landmark = nullptr;
  Eigen::Vector2i a = Eigen::Vector2i::Zero();  // the segment, a < b
  Eigen::Vector2i b = Eigen::Vector2i::Zero();
  Eigen::Vector2d point = Eigen::Vector2d::Zero();  // on the street's centre line, m
  int toward = 0;  // direction from the street to the landmark
  bool definite() const { return landmark->definite; }
  const std::string& name() const { return landmark->name; }
};

class StreetGrid {
 public:
  // Throws GeneratorError when the world has no street or no usable landmark.
  explicit StreetGrid(const ode_humanoid_sim::WorldModel& world);

  double pitch() const { return pitch_; }
  bool hasNode(const Eigen::Vector2i& n) const { return nodes_.count({n.x(), n.y()}) > 0; }
  bool hasStreet(const Eigen::Vector2i& n, int dir) const {
    return hasNode(n) && hasNode(n + unit(dir));
  }
  Eigen::Vector2d position(const Eigen::Vector2i& n) const { return n.cast<double>() * pitch_; }
  // Spots beside the segment from n in direction dir.
  const std::vector<Spot>& spotsBeside(const Eigen::Vector2i& n, int dir) const;
  const std::vector<Spot>& spots() const { return spots_; }
  // The definite landmark whose block is `block`, or null.
  const ode_humanoid_sim::Landmark* definiteInBlock(const Eigen::Vector2i& block) const;
  // The distance (m) from `p` to the nearest static box of the world above the ground, seen
  // from above (infinity if none).
  double clearance(const Eigen::Vector2d& p) const;

 private:
  using Key = std::pair<std::pair<int, int>, int>;  // (lower node, axis 0 = x-street)
  static Key keyOf(const Eigen::Vector2i& n, int dir);
  void addDefinite(const ode_humanoid_sim::Landmark& l);
  void addBuilding(const ode_humanoid_sim::Landmark& l);
  void addSpot(const ode_humanoid_sim::Landmark& l, const Eigen::Vector2i& a, const Eigen::Vector2i& b,
               const Eigen::Vector2d& point, int toward);

  double pitch_ = 0;
  std::set<std::pair<int, int>> nodes_;
  std::vector<Spot> spots_;
  std::vector<ode_humanoid_sim::WorldBox> boxes_;  // above the ground
  std::map<Key, std::vector<Spot>> beside_;
  std::map<std::pair<int, int>, const ode_humanoid_sim::Landmark*> definite_blocks_;
  static const std::vector<Spot> kNone;
};

}  // namespace route_grounding
