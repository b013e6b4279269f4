#include "landmark_anchoring/anchoring.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <cstdarg>
#include <cstdio>
#include <limits>
#include <set>

namespace landmark_anchoring {

const char* toString(AnchorState s) {
  switch (s) {
    case AnchorState::kFound: return "FOUND";
    case AnchorState::kTracked: return "TRACKED";
    case AnchorState::kLost: return "LOST";
    case AnchorState::kReacquired: return "REACQUIRED";
  }
  return "?";
}

void checkOptions(const AnchoringOptions& o) {
  if (!(o.lost_after > 0) || !(o.gate > 0) || !(o.conflict_distance > 0))
    throw std::invalid_argument("lost_after, gate and conflict_distance must be > 0");
}

const char* toString(AnchorReport::Kind k) {
  switch (k) {
    case AnchorReport::kFound: return "found";
    case AnchorReport::kLost: return "lost";
    case AnchorReport::kReacquired: return "reacquired";
    case AnchorReport::kChoice: return "choice";
    case AnchorReport::kNotRecognised: return "not_recognised";
    case AnchorReport::kConflict: return "conflict";
  }
  return "?";
}

namespace {

// How far the point a percept stands for may wander over the object between sightings (the
// visible part of a patch or a wall changes as the robot walks), 1 sigma, m.
double extentSigma(FeatureClass c) {
  switch (c) {
    case FeatureClass::kSymbol: return 0.02;
    case FeatureClass::kColor: return 0.1;
    case FeatureClass::kShape: return 0.15;
    case FeatureClass::kTexture: return 0.2;
  }
  return 0.1;
}

double sigma3(const Eigen::Matrix3d& c) { return 3.0 * std::sqrt(std::max(0.0, c.trace() / 3.0)); }

std::string fmt(const char* f, ...) __attribute__((format(printf, 1, 2)));
std::string fmt(const char* f, ...) {
  char buf[512];
  va_list ap;
  va_start(ap, f);
  std::vsnprintf(buf, sizeof buf, f, ap);
  va_end(ap);
  return buf;
}

double sigmoid(double x) { return 1.0 / (1.0 + std::exp(-x)); }

}  // namespace

bool turnsIntoStreet(const std::string& primitive, const std::vector<std::pair<std::string, std::string>>& relations) {
  for (const auto& [relation, region] : relations) {
    const bool side = region == "LEFT" || region == "RIGHT";
    if (primitive == "CH_ORIENT" && relation == "TO" && (side || region == "BACKWARD")) return true;
    if (primitive == "GO" && (relation == "TO" || relation == "LOC") && side) return true;
  }
  return false;
}

// Pieces of one extended landmark (a patch partly hidden, two faces of a building) may be
// most of its size apart.
double AnchorManager::gateFor(const Percept& p) const {
  const AppearanceModel* m = p.measurement.model;
  return m ? std::max(options_.gate, 0.9 * std::max(m->size_m[0], m->size_m[1])) : options_.gate;
}

namespace {

// Even-odd rule: whether `q` lies inside the polygon `poly`.
bool inside(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& q) {
  bool in = false;
  for (size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Eigen::Vector2d &a = poly[i], &b = poly[j];
    if ((a.y() > q.y()) != (b.y() > q.y()) && q.x() < a.x() + (q.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y()))
      in = !in;
  }
  return in;
}

}  // namespace

std::set<std::pair<int, int>> AnchorManager::footprintCells(const Percept& p) const {
  const double c = options_.footprint_cell;
  std::set<std::pair<int, int>> cells;
  for (const std::vector<Eigen::Vector2d>& poly : p.footprint) {
    if (poly.size() < 3) continue;
    Eigen::Vector2d lo = poly[0], hi = poly[0];
    for (const Eigen::Vector2d& q : poly) lo = lo.cwiseMin(q), hi = hi.cwiseMax(q);
    for (int i = int(std::floor(lo.x() / c)); i <= int(std::floor(hi.x() / c)); ++i)
      for (int j = int(std::floor(lo.y() / c)); j <= int(std::floor(hi.y() / c)); ++j)
        if (inside(poly, Eigen::Vector2d((i + 0.5) * c, (j + 0.5) * c))) cells.insert({i, j});
  }
  return cells;
}

Eigen::Vector2d AnchorManager::centroid(const std::set<std::pair<int, int>>& cells) const {
  const double c = options_.footprint_cell;
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (const auto& [i, j] : cells) sum += Eigen::Vector2d((i + 0.5) * c, (j + 0.5) * c);
  return sum / double(cells.size());
}

void AnchorManager::addFootprint(Anchor& a, const Percept& p) const {
  const std::set<std::pair<int, int>> cells = footprintCells(p);
  a.footprint.insert(cells.begin(), cells.end());
  if (!a.footprint.empty()) a.position.head<2>() = centroid(a.footprint);
}

// The pieces show different parts of the landmark, not one point twice: their
// information-weighted mean would intersect their lines of sight, which all pass through the
// camera, and pull the point towards it (a crossroads split by an obstacle 3 m ahead came out
// 0.8 m short and 0.15 m above the road, nearer the crossroads before it). So the point is
// their mean weighted by how certain each is, within their hull, as uncertain as they are on
// average; a ground patch's stands at the centre of its pieces' footprints, as its anchor does.
Percept AnchorManager::merged(const std::vector<const Percept*>& pieces) const {
  Percept m = *pieces.front();
  if (pieces.size() == 1) return m;
  double weights = 0;
  m.position.setZero();
  m.covariance.setZero();
  for (const Percept* q : pieces) {
    const double w = 1.0 / std::max(1e-12, q->covariance.trace());
    weights += w;
    m.position += w * q->position;
    m.covariance += w * q->covariance;
    m.confidence = std::max(m.confidence, q->confidence);
    if (q != pieces.front()) m.footprint.insert(m.footprint.end(), q->footprint.begin(), q->footprint.end());
  }
  m.position /= weights;
  m.covariance /= weights;
  const std::set<std::pair<int, int>> cells = footprintCells(m);
  if (!cells.empty()) m.position.head<2>() = centroid(cells);
  return m;
}

void AnchorManager::setRoute(RouteContext route) {
  route_ = std::move(route);
  // The route's streets and start are counted from where the robot is at the next frame.
  street_known_ = false;
  street_ = 0;
  turn_at_ = -1;
  grounded_in_turn_.clear();
  for (Anchor& a : anchors_) {
    a.symbol.clear();
    a.choice_confidence = 0;
  }
}

const Anchor* AnchorManager::find(int id) const {
  for (const Anchor& a : anchors_)
    if (a.id == id) return &a;
  return nullptr;
}

const Anchor* AnchorManager::forSymbol(const std::string& symbol) const {
  for (const Anchor& a : anchors_)
    if (!symbol.empty() && a.symbol == symbol) return &a;
  return nullptr;
}

std::vector<const Anchor*> AnchorManager::named(const std::string& name) const {
  std::vector<const Anchor*> out;
  for (const Anchor& a : anchors_)
    if (a.name == name) out.push_back(&a);
  return out;
}

double AnchorManager::bearingOf(const Eigen::Vector3d& p) const {
  const Eigen::Vector3d f = robot_.linear().col(0);
  const Eigen::Vector3d d = p - robot_.translation();
  return std::atan2(f.x() * d.y() - f.y() * d.x(), f.x() * d.x() + f.y() * d.y());
}

std::string AnchorManager::sideOf(double bearing) const {
  if (bearing > options_.side_margin) return "LEFT";
  if (bearing < -options_.side_margin) return "RIGHT";
  return "AHEAD";
}

double AnchorManager::sideMembership(const std::string& region, double bearing) const {
  if (region == "LEFT") return sigmoid((bearing - options_.side_margin) / 0.05);
  if (region == "RIGHT") return sigmoid((-bearing - options_.side_margin) / 0.05);
  if (region == "AHEAD" || region == "FRONT" || region == "FORWARD") return std::exp(-std::pow(bearing / 0.5, 2));
  if (region == "BACK" || region == "BACKWARD") return sigmoid((std::abs(bearing) - M_PI / 2) / 0.1);
  return 1.0;  // AT, NEAR, ...: no side
}

void AnchorManager::report(AnchorReport::Kind k, int anchor, const std::string& symbol, double confidence,
                           const std::string& text) {
  AnchorReport r;
  r.kind = k;
  r.time = time_;
  r.anchor = anchor;
  r.symbol = symbol;
  r.confidence = confidence;
  r.text = text;
  reports_.push_back(r);
}

void AnchorManager::restart(Anchor& a, const Percept& p, double t) const {
  a.position = p.position;
  const double e = extentSigma(p.feature_class);
  a.covariance = p.covariance + e * e * Eigen::Matrix3d::Identity();
  a.signature = p.knoxel;
  a.hue_signature = p.hue;
  a.confidence = p.confidence;
  a.first_seen = a.last_seen = t;
  a.observations = 1;
  a.seen = true;
  a.footprint.clear();
  addFootprint(a, p);
  a.side_bearing = bearingOf(a.position);
  a.percept = p;
}

Anchor& AnchorManager::create(const Percept& p, double t) {
  Anchor a;
  a.id = next_id_++;
  a.name = p.name;
  a.feature_class = p.feature_class;
  a.definite = p.definite;
  a.state = AnchorState::kFound;
  restart(a, p, t);
  anchors_.push_back(a);
  report(AnchorReport::kFound, a.id, "", p.confidence,
         fmt("found %s (anchor %d) at (%.2f, %.2f, %.2f) on the %s, %.2f m away, confidence %.2f", p.name.c_str(), a.id,
             a.position.x(), a.position.y(), a.position.z(), sideOf(a.side_bearing).c_str(), p.distance, p.confidence));
  return anchors_.back();
}

void AnchorManager::fuse(Anchor& a, const Percept& p, double t) {
  if (a.state == AnchorState::kLost) {
    a.state = AnchorState::kReacquired;
    ++a.times_reacquired;
    report(AnchorReport::kReacquired, a.id, a.symbol, p.confidence,
           fmt("reacquired %s (anchor %d%s%s) after %.1f s, %.2f m from where it was", a.name.c_str(), a.id,
               a.symbol.empty() ? "" : ", ", a.symbol.c_str(), t - a.last_seen, (p.position - a.position).norm()));
  } else {
    a.state = AnchorState::kTracked;
  }
  // A static landmark seen again: information fusion of the two positions, the anchor's
  // uncertainty grown by odometry drift since it was last seen. Not for a ground patch cut by
  // the image border (near the robot's feet, out of view): the centre of its visible part is
  // not the patch's, and it is the closest, most certain view. A ground patch's footprint
  // then places it (x y) by all that every view saw of it.
  const double dt = std::max(0.0, t - a.last_seen);
  const Eigen::Matrix3d prior = a.covariance + options_.drift_rate * options_.drift_rate * dt * Eigen::Matrix3d::Identity();
  if (!(p.truncated && p.feature_class == FeatureClass::kColor)) {
    const double e = extentSigma(p.feature_class);
    const Eigen::Matrix3d meas = p.covariance + e * e * Eigen::Matrix3d::Identity();
    const Eigen::Matrix3d pi = prior.inverse(), mi = meas.inverse();
    a.covariance = (pi + mi).inverse();
    a.position = a.covariance * (pi * a.position + mi * p.position);
  } else {
    a.covariance = prior;
  }
  addFootprint(a, p);
  // The signature gamma follows the landmark's appearance.
  const double alpha = std::max(options_.signature_rate, 1.0 / (a.observations + 1));
  for (int i = 0; i < kQualityCount; ++i) {
    if (!p.knoxel.has(i)) continue;
    a.signature[i] = a.signature.has(i) ? (1 - alpha) * a.signature[i] + alpha * p.knoxel[i] : p.knoxel[i];
  }
  for (int i = 0; i < kHueBins; ++i) a.hue_signature[i] = static_cast<float>((1 - alpha) * a.hue_signature[i] + alpha * p.hue[i]);
  a.confidence = (1 - alpha) * a.confidence + alpha * p.confidence;
  a.last_seen = t;
  ++a.observations;
  a.seen = true;
  a.side_bearing = bearingOf(a.position);
  a.percept = p;
}

bool AnchorManager::rival(Anchor& a, const Percept& p, double t) {
  if (a.rival_observations > 0 && (p.position - a.rival_position).norm() > options_.conflict_distance)
    a.rival_observations = 0;  // a third place: counted afresh
  if (a.rival_observations == 0) a.rival_first_seen = t, a.rival_position = p.position;
  ++a.rival_observations;
  a.rival_position += (p.position - a.rival_position) / a.rival_observations;
  if (a.state != AnchorState::kLost || a.rival_observations <= a.observations) return false;
  const Eigen::Vector3d from = a.position;
  const int seen_there = a.observations, seen_here = a.rival_observations;
  Percept at = p;
  at.position = a.rival_position;
  restart(a, at, t);
  a.first_seen = a.rival_first_seen;
  a.observations = seen_here;
  a.state = AnchorState::kReacquired;
  a.rival_observations = 0;
  for (const RouteSymbol& s : route_.symbols)
    if (s.id == a.symbol) a.choice_confidence = a.confidence * sideMembership(s.region, a.side_bearing);
  a.note = fmt("%s (anchor %d%s%s) moved from (%.2f, %.2f), seen there %d times, to (%.2f, %.2f), seen there %d times since",
               a.name.c_str(), a.id, a.symbol.empty() ? "" : ", ", a.symbol.c_str(), from.x(), from.y(), seen_there,
               a.position.x(), a.position.y(), seen_here);
  report(AnchorReport::kConflict, a.id, a.symbol, a.confidence, a.note);
  return true;
}

void AnchorManager::associate(const std::vector<Percept>& percepts, double t) {
  std::vector<const Percept*> order;
  for (const Percept& p : percepts) order.push_back(&p);
  std::stable_sort(order.begin(), order.end(), [](const Percept* a, const Percept* b) { return a->confidence > b->confidence; });
  std::set<int> updated;  // anchors that took a percept this frame
  for (const Percept* p : order) {
    if (p->definite) {
      Anchor* a = nullptr;
      for (Anchor& c : anchors_)
        if (c.name == p->name) {
          a = &c;
          break;
        }
      if (!a) {
        updated.insert(create(*p, t).id);
        continue;
      }
      const double d = (p->position - a->position).norm();
      const double gate = options_.conflict_distance + sigma3(a->covariance + p->covariance);
      if (d > gate || updated.count(a->id)) {
        if (d <= 0.3) continue;  // a second percept of the same logo in this frame
        a->note = fmt("%s seen at (%.2f, %.2f), %.2f m from its anchor at (%.2f, %.2f): a definite landmark in two places",
                      p->name.c_str(), p->position.x(), p->position.y(), d, a->position.x(), a->position.y());
        report(AnchorReport::kConflict, a->id, a->symbol, p->confidence, a->note);
        if (!updated.count(a->id) && rival(*a, *p, t)) updated.insert(a->id);  // moved: it took the percept
        continue;
      }
      fuse(*a, *p, t);
      updated.insert(a->id);
    } else {
      Anchor* best = nullptr;
      double best_d = 1e9;
      for (Anchor& c : anchors_) {
        // (An anchor may take several pieces of its landmark in one frame: a patch split by
        // something in front of it.)
        if (c.name != p->name) continue;
        const double d = (p->position - c.position).norm();
        if (d > gateFor(*p) + sigma3(c.covariance + p->covariance)) continue;
        Knoxel k = p->knoxel;
        if (p->truncated) k[kSize] = std::numeric_limits<double>::quiet_NaN();  // a part's size says nothing
        if (knoxelDistance(c.signature, k) > options_.max_signature_distance) continue;
        if (d < best_d) best_d = d, best = &c;
      }
      if (best) {
        fuse(*best, *p, t);
        updated.insert(best->id);
      } else {
        updated.insert(create(*p, t).id);
      }
    }
  }
}

void AnchorManager::ground(const std::vector<Percept>& weak, double t) {
  std::set<int> bound;
  for (const Anchor& a : anchors_)
    if (!a.symbol.empty()) bound.insert(a.id);
  std::set<std::string> waiting;  // indefinite names whose earlier symbol is not grounded yet
  for (size_t si = 0; si < route_.symbols.size(); ++si) {
    const RouteSymbol& s = route_.symbols[si];
    if (forSymbol(s.id)) continue;
    // The anchor of the previous symbol of the same name: the new one lies beyond it.
    const Anchor* previous = nullptr;
    for (size_t k = si; k-- > 0;)
      if (route_.symbols[k].name == s.name) {
        previous = forSymbol(route_.symbols[k].id);
        break;
      }
    if (s.definite) {
      Anchor* a = nullptr;
      for (Anchor& c : anchors_)
        if (c.name == s.name && !bound.count(c.id)) {
          a = &c;
          break;
        }
      if (a) {
        const double side = sideMembership(s.region, a->side_bearing);
        a->symbol = s.id;
        a->choice_confidence = a->confidence * side;
        bound.insert(a->id);
        if (side < 0.5) {
          a->note = fmt("%s (%s) is on the %s, the route says %s", s.id.c_str(), s.name.c_str(), sideOf(a->side_bearing).c_str(),
                        s.region.c_str());
          report(AnchorReport::kChoice, a->id, s.id, a->choice_confidence, a->note);
        }
        continue;
      }
      // Not recognised: when a neighbour of the same place or segment is in view, a weak
      // candidate on the side the route names may be it.
      bool neighbour_seen = false;
      for (const RouteSymbol& o : route_.symbols) {
        if (o.id == s.id || !((!s.place.empty() && o.place == s.place) || o.segment == s.segment)) continue;
        const Anchor* oa = forSymbol(o.id);
        if (oa && oa->state != AnchorState::kLost) neighbour_seen = true;
      }
      if (!neighbour_seen) continue;
      const Percept* best = nullptr;
      double best_score = 0;
      for (const Percept& w : weak) {
        if (w.feature_class != s.feature_class) continue;
        const double score = (w.name == s.name ? 1.0 : 0.5) * std::max(w.confidence, 0.3) * sideMembership(s.region, bearingOf(w.position));
        if (score > best_score) best_score = score, best = &w;
      }
      if (!best || best_score < options_.weak_choice) continue;
      Percept p = *best;
      p.name = s.name;
      p.definite = true;
      p.confidence = best_score;
      Anchor& na = create(p, t);
      na.symbol = s.id;
      na.choice_confidence = best_score;
      na.note = fmt("%s (%s) not recognised; the candidate on the %s (hue %.2f, %.0f SIFT points) is taken by the route's "
                    "relations (%s, next to a landmark of the same place), confidence %.2f",
                    s.id.c_str(), s.name.c_str(), sideOf(na.side_bearing).c_str(), best->knoxel[kHueCorrelation],
                    best->knoxel.has(kSiftMatches) ? best->knoxel[kSiftMatches] : 0.0, s.region.c_str(), best_score);
      bound.insert(na.id);
      report(AnchorReport::kNotRecognised, na.id, s.id, best_score, na.note);
      continue;
    }
    // Indefinite: the first ungrounded symbol of each name is the one the robot meets next,
    // on the street the route puts it on: one of a street the robot has left is passed (no
    // later anchor grounds it), and one of a street still ahead waits for the robot to get there.
    if (waiting.count(s.name)) continue;
    if (street_since_ > t) continue;  // turning: not round yet
    if (s.street >= 0 && s.street < street_) continue;
    // The START's is beside the start: it holds up no later symbol (what lies ahead is theirs),
    // and once the robot has walked away from the start it is passed.
    if (s.at_start && std::abs((robot_.translation() - start_).head<2>().dot(
                          Eigen::Vector2d(std::cos(street_heading_), std::sin(street_heading_)))) > options_.start_radius)
      continue;
    if (!s.at_start) waiting.insert(s.name);
    if (s.street > street_) continue;
    struct Cand {
      Anchor* a;
      double score, bearing, distance;
    };
    std::vector<Cand> cands;
    // Ahead along the street (not the robot's heading of the moment: it steps aside), and seen
    // since the robot is on it: an anchor seen last from a street already left lies on that one.
    const Eigen::Vector3d f(std::cos(street_heading_), std::sin(street_heading_), 0);
    for (Anchor& c : anchors_) {
      if (c.name != s.name || bound.count(c.id) || c.state == AnchorState::kLost) continue;  // in view (lately)
      if (c.last_seen < street_since_) continue;
      const Eigen::Vector3d d = c.position - robot_.translation();
      if (d.head<2>().dot(f.head<2>()) < -options_.behind) continue;  // passed already
      // The START's landmark is beside the start, not the next one of its kind ahead.
      if (s.at_start && std::abs((c.position - start_).head<2>().dot(f.head<2>())) > options_.start_radius) continue;
      if (previous && (c.position - previous->position).norm() < options_.gate) continue;
      const double bearing = bearingOf(c.position);
      const double dist = d.head<2>().norm();
      const double score = c.confidence * sideMembership(s.region, bearing) * std::exp(-dist / 3.0);
      cands.push_back({&c, score, bearing, dist});
    }
    if (cands.empty()) continue;
    std::sort(cands.begin(), cands.end(), [](const Cand& a, const Cand& b) { return a.score > b.score; });
    double total = 0;
    for (const Cand& c : cands) total += c.score;
    const Cand& b = cands[0];
    if (b.score < 0.1) continue;
    b.a->symbol = s.id;
    b.a->choice_confidence = b.score / total * sideMembership(s.region, b.bearing);
    bound.insert(b.a->id);
    if (turn_at_ >= 0) grounded_in_turn_.insert(b.a->id);
    if (cands.size() > 1) {
      b.a->note = fmt("%s (%s%s%s): %zu candidates in view; anchor %d on the %s, %.2f m away (bearing %+.2f rad) chosen, "
                      "confidence %.2f",
                      s.id.c_str(), s.name.c_str(), s.region.empty() ? "" : ", ", s.region.c_str(), cands.size(), b.a->id,
                      sideOf(b.bearing).c_str(), b.distance, b.bearing, b.a->choice_confidence);
      report(AnchorReport::kChoice, b.a->id, s.id, b.a->choice_confidence, b.a->note);
    }
  }
}

// The robot's street: a turn on the spot (or a walk round a corner) changes the heading for good;
// stepping aside round something on the street changes it for a moment. A heading more than
// turn_angle off the street's is taken as a turn at once (the landmarks of the new street are
// looked for from the first view of it), but only for good once it has held for turn_hold: a
// heading back on the street before then undoes it, and what was grounded meanwhile. The robot
// is on the new street from when its heading has come round to the new street's: what it saw
// while turning, before that, lies on the street it left (a building beside it beyond the
// crossroads).
void AnchorManager::trackStreet(double t) {
  const Eigen::Vector3d f = robot_.linear().col(0);
  const double yaw = std::atan2(f.y(), f.x());
  if (!street_known_) {
    street_known_ = true;
    start_ = robot_.translation();
    street_heading_ = yaw;
    street_since_ = t;
    return;
  }
  if (turn_at_ >= 0) {
    if (std::abs(std::remainder(yaw - previous_heading_, 2 * M_PI)) <= options_.turn_angle) {  // no turn after all
      --street_;
      street_heading_ = previous_heading_;
      street_since_ = previous_since_;
      turn_at_ = -1;
      for (Anchor& a : anchors_)
        if (grounded_in_turn_.count(a.id)) a.symbol.clear(), a.choice_confidence = 0;
      grounded_in_turn_.clear();
      return;
    }
    if (t - turn_at_ + 1e-9 >= options_.turn_hold) turn_at_ = -1, grounded_in_turn_.clear();
  }
  const double off = std::remainder(yaw - street_heading_, 2 * M_PI);
  if (street_since_ > t) {  // turned, not yet round
    if (std::abs(off) <= options_.turn_settle) street_since_ = t;
    return;
  }
  if (std::abs(off) <= options_.turn_angle) return;
  previous_heading_ = street_heading_;
  previous_since_ = street_since_;
  street_heading_ = std::remainder(street_heading_ + std::round(off / (M_PI / 2)) * (M_PI / 2), 2 * M_PI);
  street_since_ = std::abs(std::remainder(yaw - street_heading_, 2 * M_PI)) <= options_.turn_settle
                      ? t
                      : std::numeric_limits<double>::infinity();
  ++street_;
  turn_at_ = t;
  grounded_in_turn_.clear();
}

void AnchorManager::update(const std::vector<Percept>& percepts, const StereoFrame& frame, const Eigen::Isometry3d* base) {
  reports_.clear();
  time_ = frame.time;
  if (base) {
    robot_ = *base;
  } else {  // the camera's heading, on the ground
    const Eigen::Vector3d f = frame.left_in_odom.linear().col(2);
    const double yaw = std::atan2(f.y(), f.x());
    robot_ = Eigen::Isometry3d::Identity();
    robot_.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    robot_.translation() = Eigen::Vector3d(frame.left_in_odom.translation().x(), frame.left_in_odom.translation().y(), 0);
  }
  trackStreet(frame.time);
  for (Anchor& a : anchors_) a.seen = false;
  std::vector<Percept> accepted, weak;
  for (const Percept& p : percepts) {
    if (!p.localised || !frame.has_pose) continue;
    (p.weak ? weak : accepted).push_back(p);
  }
  if (options_.merge_same_frame) {
    // Pieces of one indefinite landmark (a patch split by something in front of it) are one
    // percept.
    std::vector<Percept> one_each;
    std::vector<bool> used(accepted.size(), false);
    for (size_t i = 0; i < accepted.size(); ++i) {
      if (used[i]) continue;
      std::vector<const Percept*> pieces{&accepted[i]};
      for (size_t j = i + 1; j < accepted.size() && !accepted[i].definite; ++j) {
        const Percept& q = accepted[j];
        if (used[j] || q.name != accepted[i].name || (q.position - accepted[i].position).norm() > gateFor(accepted[i])) continue;
        pieces.push_back(&q);
        used[j] = true;
      }
      one_each.push_back(merged(pieces));
    }
    accepted.swap(one_each);
  }
  associate(accepted, frame.time);
  for (Anchor& a : anchors_) {
    if (a.seen || a.state == AnchorState::kLost) continue;
    if (frame.time - a.last_seen > options_.lost_after) {
      a.state = AnchorState::kLost;
      ++a.times_lost;
      report(AnchorReport::kLost, a.id, a.symbol, a.confidence,
             fmt("lost %s (anchor %d%s%s): not seen for %.1f s", a.name.c_str(), a.id, a.symbol.empty() ? "" : ", ",
                 a.symbol.c_str(), frame.time - a.last_seen));
    }
  }
  ground(weak, frame.time);
  history_.insert(history_.end(), reports_.begin(), reports_.end());
}

AnchorManager::Query AnchorManager::query(const std::string& key, const std::string& side) const {
  Query q;
  const Anchor* best = nullptr;
  double best_conf = -1;
  const Anchor* any = nullptr;
  for (const Anchor& a : anchors_) {
    if (a.name != key && a.symbol != key) continue;
    any = &a;
    if (a.state == AnchorState::kLost) continue;  // seen within lost_after
    const std::string s = sideOf(a.side_bearing);
    const double m = side.empty() ? 1.0 : sideMembership(side == "AHEAD" ? "AHEAD" : side, a.side_bearing);
    if (!side.empty() && s != (side == "FRONT" || side == "FORWARD" ? "AHEAD" : side)) continue;
    const double c = a.confidence * m;
    if (c > best_conf) best_conf = c, best = &a;
  }
  if (best) {
    q.visible = true;
    q.anchor = best;
    q.confidence = best_conf;
    q.message = fmt("%s (anchor %d%s%s) is visible on the %s, %.2f m away (bearing %+.2f rad), confidence %.2f", best->name.c_str(),
                    best->id, best->symbol.empty() ? "" : ", ", best->symbol.c_str(), sideOf(best->side_bearing).c_str(),
                    (best->position - robot_.translation()).head<2>().norm(), best->side_bearing, best_conf);
  } else if (any) {
    q.anchor = any;
    q.message = any->state != AnchorState::kLost ? fmt("%s is in view, but on the %s, not %s", key.c_str(), sideOf(any->side_bearing).c_str(), side.c_str())
                          : fmt("%s is not in view (last seen %.1f s ago on the %s)", key.c_str(), time_ - any->last_seen,
                                sideOf(bearingOf(any->position)).c_str());
  } else {
    q.message = fmt("no anchor of %s", key.c_str());
  }
  return q;
}

}  // namespace landmark_anchoring
