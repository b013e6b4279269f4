// Seeded random routes through a world's street grid (issue 16), each told in RIL and in the
// controlled English of docs/ril.md, with the start pose, the expected destination (CITY.md's
// rule) and the Table 1 forms used, for a grounding harness to judge arrival per form and
// context. ROS-free; the layout is read from the WorldModel, never assumed.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "ode_humanoid_sim/world_model.h"

namespace route_grounding {

// The world lacks what routes need (crossroads, a street, a landmark facing a street).
class GeneratorError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Pose2D {
  double x = 0, y = 0, yaw = 0;  // world frame (m, rad)
};

// A street segment between two neighbouring intersections I(i,j), in walking order.
struct Segment {
  Eigen::Vector2i from = Eigen::Vector2i::Zero();
  Eigen::Vector2i to = Eigen::Vector2i::Zero();
};

// Where the route ends and how a judge decides arrival (shared/CITY.md): standing on
// `segment`, within `tolerance` of `point` along the street, heading `heading`, with
// `landmark` on `side` when the STOP names one.
struct Destination {
  Segment segment;
  Eigen::Vector2d point = Eigen::Vector2d::Zero();  // on the street's centre line, world (m)
  double along = 0;      // m from segment.from to point
  double tolerance = 0;  // m along the street (0.25 P)
  double heading = 0;    // rad, world frame, from -> to
  std::string landmark;  // the STOP's first landmark ("CrossRoads" for a stop at one)
  std::string side;      // "LEFT", "RIGHT", or "" when the STOP names no side
  std::vector<std::string> also;  // the STOP's other landmarks (BETWEEN, NEAR, FRONT)
};

// One Table 1 form as a route used it: form "PASS(Landmark,Direction)", side "RIGHT",
// context "on a new street after a left turn, mid-block".
struct FormUse {
  std::string command;  // "PASS"
  std::string form;
  std::string side;     // the direction the form names, "" if none
  std::string context;
  std::string label() const;  // "PASS(Landmark,Direction) RIGHT on a new street ..."
};

// A fact about the world a route's text relies on, as seen walking segment.from -> to:
// kBeside: `landmark` stands beside the segment on `side` ("" for NEAR, AT, PAST), its
//   facade (a Building: the block's side) at `along` m from segment.from;
// kCrossroads: a crossroads at segment.to;
// kBlock: the landmark's block lies beside the segment on `side` (ROTATE ... AROUND).
struct LandmarkClaim {
  enum class Kind { kBeside, kCrossroads, kBlock };
  Kind kind = Kind::kBeside;
  size_t instruction = 0;  // 0-based RIL line
  std::string landmark;
  std::string side;
  Segment segment;
  double along = 0;
};

struct GeneratedRoute {
  uint64_t seed = 0;  // the generator's seed and the route's index in its stream
  size_t index = 0;
  std::string ril;      // one instruction per line
  std::string english;  // the same route, controlled English
  Pose2D start;
  Destination destination;
  std::vector<FormUse> forms;  // one per RIL instruction, in order
  std::vector<LandmarkClaim> claims;
  std::vector<Eigen::Vector2d> waypoints;  // start, every turn, the destination (m)
};

// A static box of the world whose top is this low is the ground, a street or a patch: it hides
// nothing and stands in nobody's way.
constexpr double kGroundTop = 0.02;  // m

struct GeneratorOptions {
  int min_moves = 2;  // motions and turns before the STOP
  int max_moves = 5;
  // m: no box of the world but the ground this near a route's start point (the robot is put
  // there; an obstacle on the street, such as the city's barrier O1, would stand in it).
  double start_clearance = 0.3;
  double tolerance_fraction = 0.25;  // of the pitch: CITY.md's destination rule
  // English noun phrases of a landmark name (lexicon synonyms); "the"/"a" is added. A name
  // missing here is told by its canonical name.
  std::map<std::string, std::vector<std::string>> english_names;
};

class RouteGenerator {
 public:
  // Throws GeneratorError naming what the world lacks.
  explicit RouteGenerator(const ode_humanoid_sim::WorldModel& world, GeneratorOptions options = {});
  ~RouteGenerator();
  RouteGenerator(const RouteGenerator&) = delete;
  RouteGenerator& operator=(const RouteGenerator&) = delete;

  // The next route of the stream `rng`.
  GeneratedRoute generate(std::mt19937& rng) const;
  // `count` routes of the stream seeded with `seed` (the same seed, the same routes).
  std::vector<GeneratedRoute> generate(uint32_t seed, size_t count) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// What in `route` does not hold in `world`, independently of the generator's reasoning (the
// facade normal gives a landmark's side): the start off a street or not along it, a claim
// or the destination not beside its segment, on the other side, outside its stretch.
std::vector<std::string> validateRoute(const ode_humanoid_sim::WorldModel& world,
                                       const GeneratedRoute& route,
                                       double tolerance_fraction = 0.25);

}  // namespace route_grounding
