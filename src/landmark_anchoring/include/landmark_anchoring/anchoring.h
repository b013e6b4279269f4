// Perceptual anchoring (paper, "Symbol grounding"; Coradeschi and Saffiotti's anchors via
// conceptual spaces), ROS-free.
//
// An anchor alpha(t) = (sigma, pi, gamma) ties a symbol sigma (the lexicon's landmark name and,
// once grounded, the route's symbol LMn) to the latest percept pi that denotes it and to its
// signature gamma: the running estimate of its knoxel in the conceptual space, with its pose
// in odom. Lifecycle:
//   find      a percept that no anchor explains creates one (state FOUND);
//   track     a percept of the same landmark (definite: same name; indefinite: same name, close
//             to the anchor and near its signature) updates pose, signature, confidence
//             (TRACKED);
//   lost      not seen for `lost_after` seconds (LOST; the anchor is kept);
//   reacquire a lost anchor seen again (REACQUIRED, then TRACKED).
// The route's landmark symbols are grounded in anchors in route order; where several anchors
// fit an indefinite symbol, or a definite one is not recognised, the route's relations (the
// side the route names, the order along the route, the neighbour landmarks of the same place)
// and the robot's motion (ahead, not behind) choose, and the choice is reported with its
// confidence. A definite landmark seen far from its anchor is reported.
#pragma once

#include <Eigen/Geometry>
#include <set>
#include <string>
#include <vector>

#include "landmark_anchoring/appearance.h"
#include "landmark_anchoring/conceptual_space.h"
#include "landmark_anchoring/recognition.h"

namespace landmark_anchoring {

// A landmark symbol of the route (SymbolicRoute + TopologicalMap), in route order.
struct RouteSymbol {
  std::string id;        // "LM3"
  std::string name;      // lexicon name: KarStadt
  FeatureClass feature_class = FeatureClass::kShape;
  bool definite = true;
  std::string region;    // the route's region of it: LEFT, RIGHT, AT, FRONT, ... ("" unknown)
  std::string relation;  // LOC, TO, ...
  unsigned segment = 0;  // route segment of the action that names it
  std::string place;     // topological map place it is seen from ("P4"); "" unknown
  // The street it is seen on: the number of the route's turns (turnsIntoStreet) up to and
  // including the action that names it (a turn's own landmark, `$TURN(LEFT, INTO, Street)`, is
  // on the new street); -1 unknown.
  int street = -1;
  bool at_start = false;  // the START's: beside where the robot stands when the route begins
};

// Whether a route action turns the robot into another street: CH_ORIENT to LEFT, RIGHT or
// BACKWARD (`$TURN`, `$ROTATE`), a GO to the n-th LEFT/RIGHT (`$GO(2, RIGHT)`) or located LEFT
// or RIGHT (`$GO(LEFT)`: turn into that street). `relations`: (relation, region) of each.
bool turnsIntoStreet(const std::string& primitive, const std::vector<std::pair<std::string, std::string>>& relations);

struct RouteContext {
  std::vector<RouteSymbol> symbols;  // route order
};

enum class AnchorState { kFound = 0, kTracked = 1, kLost = 2, kReacquired = 3 };
const char* toString(AnchorState s);

struct Anchor {
  int id = 0;
  std::string symbol;  // the route symbol it grounds ("LM3"), "" if none (yet)
  std::string name;    // lexicon landmark name
  FeatureClass feature_class = FeatureClass::kShape;
  bool definite = true;
  AnchorState state = AnchorState::kFound;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();          // m, odom
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();    // m^2
  Knoxel signature;                                            // gamma
  HueHistogram hue_signature{};
  double confidence = 0;        // running mean of its percepts' confidences
  double choice_confidence = 0; // how sure the grounding of `symbol` is (1: no alternative)
  std::string note;             // the last choice / conflict report about it
  double first_seen = 0, last_seen = 0;  // s
  int observations = 0;
  int times_lost = 0, times_reacquired = 0;
  bool seen = false;            // seen in the latest frame
  double side_bearing = 0;      // rad, bearing from the robot's heading when last seen (left +)
  Percept percept;              // the latest percept
  // A patch on the ground: the cells (odom x y, AnchoringOptions::footprint_cell) that some view
  // showed inside its outline. The union of what every view saw: a patch cut by the image's
  // border or by something in front of it is seen whole only over several views.
  std::set<std::pair<int, int>> footprint;
  // A definite landmark seen in another place (beyond conflict_distance): the percepts there,
  // their mean position and the latest. Once they outnumber the anchor's own while the anchor
  // is lost, the anchor moves there (one brief false sighting does not hold the landmark).
  int rival_observations = 0;
  Eigen::Vector3d rival_position = Eigen::Vector3d::Zero();  // m, odom
  double rival_first_seen = 0;                               // s
};

// Something the anchoring module says about a frame.
struct AnchorReport {
  enum Kind { kFound, kLost, kReacquired, kChoice, kNotRecognised, kConflict };
  Kind kind = kFound;
  double time = 0;
  int anchor = 0;       // anchor id (0: none)
  std::string symbol;   // route symbol concerned ("" if none)
  double confidence = 0;
  std::string text;
};
const char* toString(AnchorReport::Kind k);

struct AnchoringOptions {
  double lost_after = 1.0;        // s without a matching percept
  double gate = 0.5;              // m (plus 3 sigma; at least 0.9 of the landmark's size): an indefinite
                                  // landmark's percept this close is the same landmark
  double max_signature_distance = 3.0;  // knoxel distance of a percept to the anchor's gamma
  double conflict_distance = 1.0; // m (plus 3 sigma): a definite landmark seen farther from its anchor is reported
                                  // (and the anchor moves there once seen there more often, while lost where it was)
  double signature_rate = 0.3;    // weight of a new knoxel in gamma (at least 1/n)
  double drift_rate = 0.02;       // m per sqrt(s): odometry drift added to an anchor's uncertainty
  double side_margin = 0.1;       // rad: bearings within this of straight ahead are on neither side
  double behind = 0.3;            // m: anchors this far behind the robot are not chosen for a new symbol
  double weak_choice = 0.25;      // a weak candidate grounds a definite symbol not recognised from this
  bool merge_same_frame = true;   // percepts of one indefinite landmark in one frame (an occluded patch) are merged
  double footprint_cell = 0.04;   // m: cells of a ground patch's footprint (its anchor stands at their centroid)
  // The robot's street, from its heading: it has turned into another street when its heading
  // is more than turn_angle (rad) off the street's, unless it comes back within turn_hold (s);
  // the new street's heading is the old one turned by the nearest multiple of 90 degrees. The
  // robot is on the new street once its heading is within turn_settle (rad) of that street's.
  double turn_angle = 1.0;
  double turn_hold = 2.0;
  double turn_settle = 0.35;
  double start_radius = 1.0;      // m: a START landmark lies this close to the start (along the street)
};

// Throws std::invalid_argument unless lost_after, gate and conflict_distance are > 0.
void checkOptions(const AnchoringOptions& options);

class AnchorManager {
 public:
  // Throws std::invalid_argument for options checkOptions refuses.
  explicit AnchorManager(AnchoringOptions options = {}) : options_(options) { checkOptions(options_); }

  void setRoute(RouteContext route);
  const RouteContext& route() const { return route_; }

  // One frame's percepts (Recognizer::recognise) taken at frame.time with the camera at
  // frame.left_in_odom; `base_in_odom` is the robot (its heading defines LEFT and RIGHT), the
  // camera's heading if null. Percepts without a position (no stereo, no pose) are ignored.
  void update(const std::vector<Percept>& percepts, const StereoFrame& frame,
              const Eigen::Isometry3d* base_in_odom = nullptr);

  const std::vector<Anchor>& anchors() const { return anchors_; }
  const Anchor* find(int id) const;
  const Anchor* forSymbol(const std::string& symbol) const;
  std::vector<const Anchor*> named(const std::string& name) const;
  // The streets the robot has walked: 0 on the start street, +1 at every turn into another.
  int street() const { return street_; }
  const std::vector<AnchorReport>& reports() const { return reports_; }  // of the latest frame
  const std::vector<AnchorReport>& history() const { return history_; }  // of every frame

  // "Is KarStadt visible on the RIGHT?": the anchor of a landmark name or route symbol in view
  // (not lost: seen within lost_after) on `side` (LEFT, RIGHT, AHEAD / FRONT, or "" for any)
  // of the robot.
  struct Query {
    bool visible = false;
    const Anchor* anchor = nullptr;
    double confidence = 0;
    std::string message;
  };
  Query query(const std::string& name_or_symbol, const std::string& side) const;

  // Bearing (rad, left positive) of an odom point from the robot's latest pose, and the side
  // it is on: "LEFT", "RIGHT" or "AHEAD".
  double bearingOf(const Eigen::Vector3d& p) const;
  std::string sideOf(double bearing) const;

 private:
  void associate(const std::vector<Percept>& percepts, double t);
  void ground(const std::vector<Percept>& weak, double t);
  void trackStreet(double t);
  void report(AnchorReport::Kind k, int anchor, const std::string& symbol, double confidence, const std::string& text);
  Anchor& create(const Percept& p, double t);
  void fuse(Anchor& a, const Percept& p, double t);
  // An anchor's state from a first percept (position, uncertainty, signature, footprint).
  void restart(Anchor& a, const Percept& p, double t) const;
  // A definite landmark's percept beyond its anchor's gate: counted in the anchor's rival place,
  // and the anchor moved there (true) when that place has the more sightings and the anchor is lost.
  bool rival(Anchor& a, const Percept& p, double t);
  // The cells (footprint_cell) inside the percept's footprint, and their centroid (odom x y).
  std::set<std::pair<int, int>> footprintCells(const Percept& p) const;
  Eigen::Vector2d centroid(const std::set<std::pair<int, int>>& cells) const;
  // Adds the percept's footprint to the anchor's; a patch's anchor stands at its centroid.
  void addFootprint(Anchor& a, const Percept& p) const;
  // Pieces of one indefinite landmark seen in one frame as one percept.
  Percept merged(const std::vector<const Percept*>& pieces) const;
  double sideMembership(const std::string& region, double bearing) const;
  double gateFor(const Percept& p) const;

  AnchoringOptions options_;
  RouteContext route_;
  std::vector<Anchor> anchors_;
  std::vector<AnchorReport> reports_, history_;
  int next_id_ = 1;
  double time_ = 0;
  Eigen::Isometry3d robot_ = Eigen::Isometry3d::Identity();  // base in odom, latest frame
  bool street_known_ = false;
  Eigen::Vector3d start_ = Eigen::Vector3d::Zero();  // the robot's first position (odom)
  int street_ = 0;
  double street_heading_ = 0;     // rad, odom
  double street_since_ = 0;       // s: when the robot began to turn into it
  double turn_at_ = -1;           // s: the turn into the street, while it may yet be undone (-1: none)
  double previous_heading_ = 0, previous_since_ = 0;  // the street before it
  std::set<int> grounded_in_turn_;  // anchors given an (indefinite) symbol since
};

}  // namespace landmark_anchoring
