// The sketch's map reasoning (the paper's): the moves joined into a path of straight legs,
// the places on it (start, corners, junctions, end) with the landmarks told there or along
// the way, read out as RIL: $START, $GO / $TURN, counts, $BE(AT, CrossRoads), $PASS / $BE,
// $STOP. Each RIL line keeps the sketch elements it was read from.
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "ril_interpreter/sketch.h"
#include "sketch_internal.h"

namespace ril_interpreter {
namespace {

using sketch_detail::addDiagnostic;
using sketch_detail::elementName;
using sketch_detail::joinComma;
using sketch_detail::num;

constexpr double kPi = 3.14159265358979323846;

std::string pointText(const Point2& p) { return "(" + num(p.x) + ", " + num(p.y) + ")"; }

double dist(const Point2& a, const Point2& b) { return std::hypot(a.x - b.x, a.y - b.y); }
double headingOf(const Point2& a, const Point2& b) {
  return std::atan2(b.y - a.y, b.x - a.x) * 180 / kPi;
}
// Angle in (-180, 180].
double normalizeDeg(double a) {
  a = std::fmod(a, 360.0);
  if (a <= -180) a += 360;
  if (a > 180) a -= 360;
  return a;
}

enum class Side { kAt, kLeft, kRight, kAhead, kBehind };

enum class Turn { kNone, kLeft, kRight, kBackward, kUnclear };

const char* turnWord(Turn t) {
  switch (t) {
    case Turn::kLeft: return "LEFT";
    case Turn::kRight: return "RIGHT";
    case Turn::kBackward: return "BACKWARD";
    default: return "FORWARD";
  }
}

struct Leg {
  Point2 a, b;
  double s0 = 0, s1 = 0;
  double heading = 0;
  size_t first_move = 0, last_move = 0;  // indices into Sketch::moves
};

struct Relation {
  int entry = -1;
  Side side = Side::kAt;
  std::string element;
  const SketchLandmark* landmark = nullptr;
};

struct Place {
  double s = 0;
  bool start = false, end = false, corner = false, junction = false;
  Turn turn = Turn::kNone;
  double turn_angle = 0;
  std::vector<Relation> relations;      // positions here ($START, $BE, $STOP)
  std::vector<std::string> elements;    // the junctions (and crossroads notifies) drawn here
  std::string corner_element;           // the move(s) turning here
};

struct MidItem {
  double s = 0;
  bool be = false;
  Relation relation;
};

class Reasoner {
 public:
  Reasoner(const Sketch& sketch, const Lexicon& lexicon, SketchReading& out)
      : sk_(sketch), lex_(lexicon), out_(out), tol_(sketch.tolerances) {}

  void run() {
    snap_ = snapDistance(sk_);
    out_.snap = snap_;
    crossroads_ = lex_.findLandmark("CrossRoads").value_or(-1);
    if (!buildPath()) return;
    buildPlaces();
    placeJunctions();
    placeNotifies();
    placeStop();
    reportUnused();
    emit();
  }

 private:
  void add(Severity s, const std::string& element, const std::string& message,
           const std::string& expected = "") {
    addDiagnostic(out_.diagnostics, s, element, message, expected);
  }

  std::string moveName(size_t m) const { return elementName("moves", sk_.moves[m].index, sk_.moves[m].id); }

  Turn classify(double angle) const {
    const double a = std::fabs(angle);
    if (a <= tol_.straight) return Turn::kNone;
    if (std::fabs(a - 90) <= tol_.right_angle) return angle > 0 ? Turn::kLeft : Turn::kRight;
    if (a >= 180 - tol_.backward) return Turn::kBackward;
    return Turn::kUnclear;
  }

  // A point of the path and the move that draws the line to it.
  struct Vertex {
    Point2 p;
    size_t move;
  };

  // The path: the moves joined end to end from the robot, cut into straight legs at turns.
  bool buildPath() {
    if (sk_.moves.empty()) {
      add(Severity::kError, "moves", "the sketch has no move",
          "moves drawn from the robot's position to the target");
      return false;
    }
    const std::vector<Vertex> v = joinMoves();
    if (v.size() < 2) {
      add(Severity::kError, "moves", "the path has no length",
          "moves longer than the snapping distance " + num(snap_));
      return false;
    }
    makeLegs(v, corners(v));
    return true;
  }

  // The moves' points in order from the robot. A move drawn apart from the path's end is
  // joined to it all the same (with an error), so that one slip does not lose the route.
  std::vector<Vertex> joinMoves() {
    std::vector<Vertex> v{{sk_.robot, 0}};
    Point2 drawn_end = sk_.robot;
    for (size_t m = 0; m < sk_.moves.size(); ++m) {
      const SketchMove& mv = sk_.moves[m];
      checkJoin(m, drawn_end);
      drawn_end = mv.points.back();
      checkLength(m);
      for (size_t k = 1; k < mv.points.size(); ++k) {
        // A piece shorter than the snapping distance is no line of its own.
        if (dist(mv.points[k], v.back().p) <= snap_) continue;
        v.push_back({mv.points[k], m});
      }
    }
    return v;
  }

  // Move m starts where the path drawn so far ends (`end`), within the snapping distance.
  void checkJoin(size_t m, const Point2& end) {
    const SketchMove& mv = sk_.moves[m];
    const double gap = dist(mv.points.front(), end);
    if (gap > snap_) {
      add(Severity::kError, moveName(m),
          "starts at " + pointText(mv.points.front()) + ", " + num(gap) + " away from " +
              (m == 0 ? "the robot" : "the end of " + moveName(m - 1)) + " " + pointText(end) +
              ": joined to it",
          "a move starts where the path ends (within " + num(snap_) + ")");
    }
  }

  // A move within the snapping distance is drawn, but reads as a wobble of the corner.
  void checkLength(size_t m) {
    const SketchMove& mv = sk_.moves[m];
    double length = 0;
    for (size_t k = 1; k < mv.points.size(); ++k) length += dist(mv.points[k - 1], mv.points[k]);
    if (length <= snap_) {
      add(Severity::kWarning, moveName(m),
          "is " + num(length) + " long, within the snapping distance: read as part of the corner",
          "lines longer than " + num(snap_));
    }
  }

  // The vertices that begin and end legs: the path's ends and its corners, where the
  // direction changes by more than the straight tolerance.
  std::vector<size_t> corners(const std::vector<Vertex>& v) const {
    std::vector<size_t> cuts{0};
    for (size_t k = 1; k + 1 < v.size(); ++k) {
      const double change = normalizeDeg(headingOf(v[k].p, v[k + 1].p) - headingOf(v[k - 1].p, v[k].p));
      if (std::fabs(change) > tol_.straight) cuts.push_back(k);
    }
    cuts.push_back(v.size() - 1);
    mergeStraightChords(v, cuts);
    return cuts;
  }

  // A kink at a corner may be a slip of the pen: merge legs whose chords turn out to be
  // straight on, one at a time, since each merge changes the neighbouring chords.
  void mergeStraightChords(const std::vector<Vertex>& v, std::vector<size_t>& cuts) const {
    for (bool merged = true; merged;) {
      merged = false;
      for (size_t c = 1; c + 1 < cuts.size(); ++c) {
        const double h1 = headingOf(v[cuts[c - 1]].p, v[cuts[c]].p);
        const double h2 = headingOf(v[cuts[c]].p, v[cuts[c + 1]].p);
        if (std::fabs(normalizeDeg(h2 - h1)) <= tol_.straight) {
          cuts.erase(cuts.begin() + static_cast<long>(c));
          merged = true;
          break;
        }
      }
    }
  }

  // One leg from each cut to the next, its arc length running on from the leg before.
  void makeLegs(const std::vector<Vertex>& v, const std::vector<size_t>& cuts) {
    double s = 0;
    for (size_t c = 1; c < cuts.size(); ++c) {
      Leg leg;
      leg.a = v[cuts[c - 1]].p;
      leg.b = v[cuts[c]].p;
      leg.s0 = s;
      s += dist(leg.a, leg.b);
      leg.s1 = s;
      leg.heading = headingOf(leg.a, leg.b);
      leg.first_move = v[cuts[c - 1] + 1].move;
      leg.last_move = v[cuts[c]].move;
      checkStraight(leg, v, cuts[c - 1], cuts[c]);
      legs_.push_back(leg);
    }
  }

  // A straight line may be drawn loosely, but not bent: the vertices between the leg's ends
  // (from, to) stay within the bend tolerance of its chord. The farthest names the move.
  void checkStraight(const Leg& leg, const std::vector<Vertex>& v, size_t from, size_t to) {
    const double len = leg.s1 - leg.s0;
    double worst = 0;
    size_t worst_move = leg.first_move;
    for (size_t k = from + 1; k < to; ++k) {
      const double d = lineDistance(v[k].p, leg.a, leg.b);
      if (d > worst) {
        worst = d;
        worst_move = v[k].move;
      }
    }
    if (len > 0 && worst > tol_.bend * len) {
      add(Severity::kError, moveName(worst_move),
          "is bent: it strays " + num(100 * worst / len) + " % of its length from a straight line",
          "straight lines (at most " + num(100 * tol_.bend) + " %); draw a turn as a new line");
    }
  }

  static double lineDistance(const Point2& p, const Point2& a, const Point2& b) {
    const double len = dist(a, b);
    if (len <= 0) return dist(p, a);
    return std::fabs((b.x - a.x) * (a.y - p.y) - (a.x - p.x) * (b.y - a.y)) / len;
  }

  // Nearest point of the path: arc length and distance.
  std::pair<double, double> project(const Point2& p) const {
    double best_d = std::numeric_limits<double>::infinity(), best_s = 0;
    for (const Leg& leg : legs_) {
      const double len = leg.s1 - leg.s0;
      if (len <= 0) continue;
      const double ux = (leg.b.x - leg.a.x) / len, uy = (leg.b.y - leg.a.y) / len;
      double t = (p.x - leg.a.x) * ux + (p.y - leg.a.y) * uy;
      t = std::clamp(t, 0.0, len);
      const Point2 q{leg.a.x + t * ux, leg.a.y + t * uy};
      const double d = dist(p, q);
      if (d < best_d - 1e-9) {
        best_d = d;
        best_s = leg.s0 + t;
      }
    }
    return {best_s, best_d};
  }

  Point2 pointAt(double s) const {
    for (const Leg& leg : legs_) {
      if (s <= leg.s1 + 1e-9 && leg.s1 > leg.s0) {
        const double t = std::clamp((s - leg.s0) / (leg.s1 - leg.s0), 0.0, 1.0);
        return {leg.a.x + t * (leg.b.x - leg.a.x), leg.a.y + t * (leg.b.y - leg.a.y)};
      }
    }
    return legs_.back().b;
  }

  // The robot's heading arriving at arc length s (the start: the robot's own view).
  double headingAt(double s) const {
    if (s <= 1e-9) return sk_.heading;
    for (const Leg& leg : legs_)
      if (s <= leg.s1 + 1e-9) return leg.heading;
    return legs_.back().heading;
  }

  double totalLength() const { return legs_.back().s1; }

  void buildPlaces() {
    Place start;
    start.start = true;
    start.s = 0;
    const double initial = normalizeDeg(legs_.front().heading - sk_.heading);
    start.turn = classify(initial);
    start.turn_angle = initial;
    if (start.turn == Turn::kUnclear)
      add(Severity::kError, moveName(0),
          "leaves the robot at " + num(std::fabs(initial)) + " degrees to its " +
              (initial > 0 ? "left" : "right") + " of the robot's view: no turn read",
          expectedTurn());
    places_.push_back(start);
    for (size_t l = 1; l < legs_.size(); ++l) {
      Place corner;
      corner.s = legs_[l].s0;
      corner.corner = true;
      corner.turn_angle = normalizeDeg(legs_[l].heading - legs_[l - 1].heading);
      corner.turn = classify(corner.turn_angle);
      const std::string where = legs_[l - 1].last_move == legs_[l].first_move
                                    ? moveName(legs_[l].first_move)
                                    : moveName(legs_[l - 1].last_move) + " -> " + moveName(legs_[l].first_move);
      corner.corner_element = where;
      if (corner.turn == Turn::kUnclear)
        add(Severity::kError, where,
            "turns " + num(std::fabs(corner.turn_angle)) + " degrees " +
                (corner.turn_angle > 0 ? "left" : "right") + " at " + pointText(legs_[l].a) +
                ": no turn read",
            expectedTurn());
      places_.push_back(corner);
    }
    Place end;
    end.end = true;
    end.s = totalLength();
    places_.push_back(end);
  }

  std::string expectedTurn() const {
    return "straight on (within " + num(tol_.straight) + " degrees), a right angle (90 +- " +
           num(tol_.right_angle) + ") or back (180 - " + num(tol_.backward) + ")";
  }

  // The place within the snapping distance of arc length s, or a new one (kept in order).
  Place* placeNear(double s, bool create) {
    Place* best = nullptr;
    double best_d = snap_;
    for (Place& p : places_) {
      const double d = std::fabs(p.s - s);
      if (d <= best_d) {
        best = &p;
        best_d = d;
      }
    }
    if (best || !create) return best;
    Place p;
    p.s = s;
    const auto it = std::upper_bound(places_.begin(), places_.end(), s,
                                     [](double v, const Place& q) { return v < q.s; });
    return &*places_.insert(it, p);
  }

  void markJunction(double s, const std::string& element) {
    Place* p = placeNear(s, true);
    p->junction = true;
    p->elements.push_back(element);
  }

  void placeJunctions() {
    for (size_t i = 0; i < sk_.junctions.size(); ++i) {
      const SketchJunction& j = sk_.junctions[i];
      const std::string element = elementName("junctions", j.index, j.id);
      const auto [s, d] = project(j.at);
      if (d > snap_) {
        add(Severity::kError, element,
            "at " + pointText(j.at) + " is " + num(d) + " away from the path: ignored",
            "on the path (within " + num(snap_) + ")");
        continue;
      }
      if (crossroads_ < 0) {
        add(Severity::kError, element, "the lexicon has no CrossRoads landmark: ignored");
        continue;
      }
      markJunction(s, element);
    }
  }

  Side sideOf(const Point2& from, const Point2& to, double heading) const {
    if (dist(from, to) <= snap_) return Side::kAt;
    const double bearing = normalizeDeg(headingOf(from, to) - heading);
    if (std::fabs(bearing) <= tol_.side) return Side::kAhead;
    if (std::fabs(bearing) >= 180 - tol_.side) return Side::kBehind;
    return bearing > 0 ? Side::kLeft : Side::kRight;
  }

  const SketchLandmark* landmark(const std::string& id) const {
    for (const SketchLandmark& lm : sk_.landmarks)
      if (lm.id == id) return &lm;
    return nullptr;
  }

  void placeNotifies() {
    // Junction notifies first: they make places the others may attach to.
    for (int pass = 0; pass < 2; ++pass)
      for (const SketchNotify& n : sk_.notifies) placeNotify(n, pass == 0);
    std::stable_sort(mids_.begin(), mids_.end(), [](const MidItem& a, const MidItem& b) { return a.s < b.s; });
  }

  // One notify, in the pass of its kind: crossroads (junction) notifies or the others.
  void placeNotify(const SketchNotify& n, bool crossroads_pass) {
    const SketchLandmark* lm = landmark(n.landmark);
    if (!lm) return;
    used_.insert(lm->id);
    if (lm->entry < 0) return;  // reported with the landmark
    const bool crossroads = lm->entry == crossroads_;
    if (crossroads_pass != crossroads) return;
    const std::string element = elementName("notifies", n.index, n.id);
    const auto [s, d] = project(n.from);
    if (d > snap_) {
      add(Severity::kError, element,
          "starts at " + pointText(n.from) + ", " + num(d) + " away from the path: ignored",
          "a dashed line from a point of the path (within " + num(snap_) + ") to a landmark");
      return;
    }
    if (crossroads && n.kind != NotifyKind::kPass) {
      markJunction(s, element);
      return;
    }
    Relation r;
    r.entry = lm->entry;
    r.element = element;
    r.landmark = lm;
    r.side = sideOf(pointAt(s), lm->at, headingAt(s));
    attach(r, s, n.kind);
  }

  // A relation at arc length s: a position of the place there (unless told "pass"; an auto
  // notify only at a place the path marks: its start, end, a corner or a junction), otherwise
  // an item along the way.
  void attach(const Relation& r, double s, NotifyKind kind) {
    Place* place = kind == NotifyKind::kPass ? nullptr : placeNear(s, false);
    if (place && kind == NotifyKind::kAuto && !place->start && !place->end && !place->corner &&
        !place->junction)
      place = nullptr;
    if (place) {
      place->relations.push_back(r);
    } else {
      MidItem item;
      item.s = s;
      item.be = kind == NotifyKind::kBe;
      item.relation = r;
      mids_.push_back(item);
    }
  }

  void placeStop() {
    Place& end = places_.back();
    if (!sk_.stop) {
      add(Severity::kWarning, "stop", "the sketch has no stop: the route ends at the end of the path without $STOP",
          "a stop: the target with respect to one or more landmarks");
      return;
    }
    const SketchStop& stop = *sk_.stop;
    const Point2 target = legs_.back().b;
    if (stop.at && dist(*stop.at, target) > snap_) {
      add(Severity::kError, "stop",
          "at " + pointText(*stop.at) + " is " + num(dist(*stop.at, target)) +
              " away from the end of the path " + pointText(target) + ": the end of the path used",
          "the target at the end of the last move (within " + num(snap_) + ")");
    }
    std::vector<Relation> rels;
    for (const std::string& id : stop.landmarks) {
      const SketchLandmark* lm = landmark(id);
      if (!lm) continue;
      used_.insert(lm->id);
      if (lm->entry < 0) continue;
      Relation r;
      r.entry = lm->entry;
      r.element = "stop";
      r.landmark = lm;
      r.side = sideOf(target, lm->at, legs_.back().heading);
      rels.push_back(r);
    }
    if (stop.landmarks.empty())
      add(Severity::kError, "stop", "names no landmark: no $STOP", "the landmarks the target is told by");
    end.relations.insert(end.relations.begin(), rels.begin(), rels.end());
    has_stop_ = !rels.empty();
  }

  void reportUnused() {
    for (size_t i = 0; i < sk_.landmarks.size(); ++i) {
      const SketchLandmark& lm = sk_.landmarks[i];
      if (!used_.count(lm.id) && lm.entry >= 0)
        add(Severity::kWarning, elementName("landmarks", lm.index, lm.id),
            "\"" + lm.name + "\" is connected to nothing: ignored",
            "a notify (dashed line) from the path to it, or the stop naming it");
    }
  }

  // ---- RIL output

  void line(const std::string& ril, const std::string& sources) {
    out_.ril += ril + "\n";
    out_.sources.push_back(sources);
  }

  std::string name(const Relation& r) const { return lex_.landmarks()[static_cast<size_t>(r.entry)].name; }

  const char* sideWord(const Relation& r, bool position) {
    switch (r.side) {
      case Side::kAt: return "AT";
      case Side::kLeft: return "LEFT";
      case Side::kRight: return "RIGHT";
      case Side::kAhead:
        if (position) return "FRONT";
        break;
      case Side::kBehind: break;
    }
    add(Severity::kWarning, r.element,
        "landmark \"" + r.landmark->name + "\" is " + (r.side == Side::kAhead ? "ahead of" : "behind") +
            " the robot, on neither side: read as near it",
        "a landmark to the left or the right of the path (more than " + num(tol_.side) +
            " degrees off the robot's heading)");
    return position ? "NEAR" : "";
  }

  // $START / $BE / $STOP for the relations of one place.
  void position(const char* command, std::vector<Relation> rels, bool extra_after) {
    if (rels.empty()) return;
    std::vector<std::pair<std::string, std::string>> lines;  // ril, sources
    if (rels.size() == 2 && ((rels[0].side == Side::kLeft && rels[1].side == Side::kRight) ||
                             (rels[0].side == Side::kRight && rels[1].side == Side::kLeft))) {
      lines.push_back({std::string("$") + command + "(BETWEEN, " + name(rels[0]) + ", AND, " + name(rels[1]) + ")",
                       rels[0].element + ", " + rels[1].element});
    } else {
      for (size_t i = 0; i < rels.size(); ++i) {
        const char* cmd = i == 0 ? command : "BE";
        lines.push_back({std::string("$") + cmd + "(" + sideWord(rels[i], true) + ", " + name(rels[i]) + ")",
                         rels[i].element});
      }
    }
    if (!extra_after) std::rotate(lines.begin(), lines.begin() + 1, lines.end());  // main last
    for (const auto& [ril, src] : lines) line(ril, src);
  }

  void pass(const Relation& r) {
    const std::string side = sideWord(r, false);
    line("$PASS(" + name(r) + (side.empty() || side == "AT" ? "" : ", " + side) + ")", r.element);
  }

  std::string stretchMoves(size_t k) const {
    // The moves drawn between places k and k + 1.
    const double a = places_[k].s, b = places_[k + 1].s;
    std::set<size_t> moves;
    for (const Leg& leg : legs_) {
      if (leg.s1 <= a + 1e-9 || leg.s0 >= b - 1e-9) continue;
      for (size_t m = leg.first_move; m <= leg.last_move; ++m) moves.insert(m);
    }
    std::vector<std::string> names;
    for (size_t m : moves) names.push_back(moveName(m));
    return joinComma(names);
  }

  std::vector<const MidItem*> itemsIn(size_t k) const {
    std::vector<const MidItem*> items;
    for (const MidItem& item : mids_)
      if ((k == 0 ? item.s >= places_[k].s : item.s > places_[k].s) && item.s <= places_[k + 1].s)
        items.push_back(&item);
    return items;
  }

  bool plainJunction(const Place& p) const {
    return p.junction && !p.end && p.relations.empty() && (p.turn == Turn::kNone);
  }

  void emit() {
    emitStart();
    const size_t last = places_.size() - 1;
    size_t k = 0;
    while (k < last) {
      if (const std::optional<size_t> m = countedTurn(k)) {
        emitCount(k, *m);
        k = *m;
      } else {
        emitStretch(k);
        ++k;
      }
    }
  }

  // The start: where the robot is, then its first turn away from its own view.
  void emitStart() {
    const Place& start = places_.front();
    if (start.relations.empty())
      add(Severity::kWarning, "robot", "no landmark is connected to the robot: no $START",
          "a notify from the robot's position to a landmark");
    position("START", start.relations, true);
    if (start.junction) line("$BE(AT, CrossRoads)", joinComma(start.elements));
    if (start.turn != Turn::kNone && start.turn != Turn::kUnclear)
      line(std::string("$TURN(") + turnWord(start.turn) + ")", moveName(0));
  }

  // Counts: from place k, junctions passed with nothing to note, then a left or right turn at
  // the n-th one (n >= 2): the place of that turn, read as one $GO(n, side).
  std::optional<size_t> countedTurn(size_t k) const {
    const size_t last = places_.size() - 1;
    size_t m = k + 1;
    while (m < last && plainJunction(places_[m]) && itemsIn(m - 1).empty()) ++m;
    const Place& at = places_[m];
    if (m - k >= 2 && m < last && at.junction && at.relations.empty() && itemsIn(m - 1).empty() &&
        (at.turn == Turn::kLeft || at.turn == Turn::kRight))
      return m;
    return std::nullopt;
  }

  // $GO(n, side) from place k to the turn at place m, from all the elements on the way.
  void emitCount(size_t k, size_t m) {
    const Place& at = places_[m];
    std::vector<std::string> src;
    for (size_t q = k; q < m; ++q) src.push_back(stretchMoves(q));
    for (size_t q = k + 1; q <= m; ++q) src.push_back(joinComma(places_[q].elements));
    src.push_back(at.corner_element);
    line("$GO(" + std::to_string(m - k) + ", " + turnWord(at.turn) + ")", joinComma(src));
  }

  // The stretch from place k to the next: the walk, what is passed on the way, where the
  // robot arrives and its turn there.
  void emitStretch(size_t k) {
    const Place& next = places_[k + 1];
    const std::vector<const MidItem*> items = itemsIn(k);
    if (k == 0 && items.empty() && next.junction) {
      line("$GO(FORWARD, CrossRoads)", stretchMoves(k) + ", " + joinComma(next.elements));
    } else {
      line("$GO(FORWARD)", stretchMoves(k));
      for (const MidItem* item : items) {
        if (item->be) position("BE", {item->relation}, true);
        else pass(item->relation);
      }
      if (next.junction) line("$BE(AT, CrossRoads)", joinComma(next.elements));
    }
    if (next.end && has_stop_) {
      position("STOP", next.relations, false);
    } else {
      position("BE", next.relations, true);
    }
    if (next.turn != Turn::kNone && next.turn != Turn::kUnclear)
      line(std::string("$TURN(") + turnWord(next.turn) + ")", next.corner_element);
  }

  const Sketch& sk_;
  const Lexicon& lex_;
  SketchReading& out_;
  const SketchTolerances& tol_;
  double snap_ = 0;
  int crossroads_ = -1;
  std::vector<Leg> legs_;
  std::vector<Place> places_;
  std::vector<MidItem> mids_;
  std::set<std::string> used_;
  bool has_stop_ = false;
};

}  // namespace

double sketchDiagonal(const Sketch& sketch) {
  double x0 = sketch.robot.x, x1 = x0, y0 = sketch.robot.y, y1 = y0;
  const auto grow = [&](const Point2& p) {
    x0 = std::min(x0, p.x);
    x1 = std::max(x1, p.x);
    y0 = std::min(y0, p.y);
    y1 = std::max(y1, p.y);
  };
  for (const SketchMove& m : sketch.moves)
    for (const Point2& p : m.points) grow(p);
  for (const SketchLandmark& l : sketch.landmarks) grow(l.at);
  for (const SketchJunction& j : sketch.junctions) grow(j.at);
  for (const SketchNotify& n : sketch.notifies) grow(n.from);
  return std::hypot(x1 - x0, y1 - y0);
}

double snapDistance(const Sketch& sketch) {
  if (sketch.tolerances.snap > 0) return sketch.tolerances.snap;
  const double d = sketchDiagonal(sketch) * sketch.tolerances.snap_fraction;
  return d > 0 ? d : 1.0;
}

SketchReading readSketch(const Sketch& sketch, const Lexicon& lexicon) {
  SketchReading reading;
  Reasoner(sketch, lexicon, reading).run();
  reading.readable = std::none_of(reading.diagnostics.begin(), reading.diagnostics.end(),
                                  [](const SketchDiagnostic& d) { return d.severity == Severity::kError; });
  return reading;
}

}  // namespace ril_interpreter
