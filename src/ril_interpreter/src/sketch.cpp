// Sketch front end: JSON -> typed sketch (checked once) -> map reasoning -> RIL -> Interpreter.
#include "ril_interpreter/sketch.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "ril_interpreter/text.h"

namespace ril_interpreter {
namespace {

using nlohmann::json;
using nlohmann::ordered_json;

constexpr double kPi = 3.14159265358979323846;

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}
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

// A JSON value as a diagnostic quotes it: short, and valid UTF-8.
std::string quoted(const json& v) {
  std::string s = v.dump(-1, ' ', false, json::error_handler_t::replace);
  if (s.size() > 60) s = s.substr(0, 57) + "...";
  return s;
}

std::string elementName(const char* list, size_t index, const std::string& id) {
  std::string s = std::string(list) + "[" + std::to_string(index) + "]";
  if (!id.empty()) s += " \"" + (id.size() > 40 ? id.substr(0, 37) + "..." : id) + "\"";
  return s;
}

// ---------------------------------------------------------------------------------------------
// Parsing and checking.

}  // namespace

int findSketchLandmark(const Lexicon& lexicon, const std::string& name) {
  if (auto i = lexicon.findLandmark(name)) return *i;
  std::vector<Word> all, words;
  PositionCursor cursor(name);
  tokenize(name, TextSpan{0, static_cast<uint32_t>(name.size())}, cursor, all);
  for (Word& w : all)
    if (!w.punct) words.push_back(std::move(w));
  // The whole name is one lexicon phrase, perhaps after an article ("the Karstadt store").
  for (size_t begin = 0; begin < words.size(); ++begin) {
    const Meaning* m = nullptr;
    const size_t n = lexicon.match(words, begin, words.size(), &m);
    if (n == words.size() - begin && m && m->landmark >= 0) return m->landmark;
    const std::string& w = words[begin].norm;
    if (w != "the" && w != "a" && w != "an") break;
  }
  return -1;
}

namespace {

std::string landmarkNames(const Lexicon& lexicon) {
  std::string s;
  for (const LandmarkEntry& e : lexicon.landmarks()) s += (s.empty() ? "" : ", ") + e.name;
  return "a landmark of the lexicon: " + s;
}

class Parser {
 public:
  Parser(const Lexicon& lexicon, std::vector<SketchDiagnostic>& out) : lexicon_(lexicon), out_(out) {}

  std::optional<Sketch> parse(std::string_view text) {
    if (text.size() > kMaxSketchBytes) {
      add(Severity::kError, "", "the sketch is " + std::to_string(text.size()) + " bytes long",
          "at most " + std::to_string(kMaxSketchBytes) + " bytes");
      return std::nullopt;
    }
    json doc;
    try {
      doc = json::parse(text.begin(), text.end());
    } catch (const json::parse_error& e) {
      SketchDiagnostic d;
      d.severity = Severity::kError;
      d.message = "not JSON: " + std::string(e.what());
      d.expected = "a sketch in JSON (docs/ril.md, \"Sketches\")";
      d.pos = positionOf(text, e.byte);
      out_.push_back(d);
      return std::nullopt;
    } catch (const json::exception& e) {  // e.g. a number beyond double
      add(Severity::kError, "", "not JSON: " + std::string(e.what()), "a sketch in JSON (docs/ril.md, \"Sketches\")");
      return std::nullopt;
    }
    if (!doc.is_object()) {
      add(Severity::kError, "", "the sketch is a JSON " + std::string(doc.type_name()),
          "a JSON object with \"sketch\": 1, \"moves\", \"notifies\", ...");
      return std::nullopt;
    }
    Sketch sketch;
    const auto version = doc.find("sketch");
    if (version == doc.end() || !version->is_number_integer() || version->get<int>() != 1) {
      add(Severity::kError, "sketch",
          version == doc.end() ? "no format version" : "format version " + quoted(*version),
          "\"sketch\": 1");
      return std::nullopt;
    }
    static const std::set<std::string> kTop = {"sketch", "title", "robot", "tolerances", "landmarks",
                                               "moves", "junctions", "notifies", "stop"};
    unknownKeys(doc, kTop, "");
    if (doc.contains("title")) {
      if (doc["title"].is_string()) sketch.title = doc["title"].get<std::string>();
      else add(Severity::kWarning, "title", "is not a string: ignored", "a string");
    }
    if (doc.contains("robot")) parseRobot(doc["robot"], sketch);
    if (doc.contains("tolerances")) parseTolerances(doc["tolerances"], sketch.tolerances);
    forEach(doc, "landmarks", [&](const json& e, size_t i) { parseLandmark(e, i, sketch); });
    forEach(doc, "moves", [&](const json& e, size_t i) { parseMove(e, i, sketch); });
    forEach(doc, "junctions", [&](const json& e, size_t i) { parseJunction(e, i, sketch); });
    forEach(doc, "notifies", [&](const json& e, size_t i) { parseNotify(e, i, sketch); });
    if (doc.contains("stop") && !doc["stop"].is_null()) parseStop(doc["stop"], sketch);
    return sketch;
  }

 private:
  void add(Severity s, const std::string& element, const std::string& message,
           const std::string& expected = "") {
    SketchDiagnostic d;
    d.severity = s;
    d.element = element;
    d.message = message;
    d.expected = expected;
    out_.push_back(std::move(d));
  }

  static SourcePos positionOf(std::string_view text, size_t byte) {
    // nlohmann reports the byte after the offending character (1-based count).
    const size_t end = std::min(text.size(), byte > 0 ? byte - 1 : 0);
    PositionCursor cursor(text);
    return cursor.at(static_cast<uint32_t>(end));
  }

  void unknownKeys(const json& obj, const std::set<std::string>& known, const std::string& element) {
    for (const auto& [key, value] : obj.items()) {
      (void)value;
      if (!known.count(key))
        add(Severity::kWarning, element.empty() ? key : element,
            "unknown key \"" + key + "\": ignored", "one of " + joinKeys(known));
    }
  }
  static std::string joinKeys(const std::set<std::string>& keys) {
    std::string s;
    for (const std::string& k : keys) s += (s.empty() ? "" : ", ") + k;
    return s;
  }

  template <typename F>
  void forEach(const json& doc, const char* list, F f) {
    if (!doc.contains(list)) return;
    const json& arr = doc[list];
    if (!arr.is_array()) {
      add(Severity::kError, list, "is a JSON " + std::string(arr.type_name()) + ": ignored",
          "a list of elements");
      return;
    }
    if (arr.size() > kMaxSketchElements) {
      add(Severity::kError, list, "has " + std::to_string(arr.size()) + " elements; the rest ignored",
          "at most " + std::to_string(kMaxSketchElements));
    }
    for (size_t i = 0; i < arr.size() && i < kMaxSketchElements; ++i) {
      if (!arr[i].is_object()) {
        add(Severity::kError, elementName(list, i, ""),
            "is a JSON " + std::string(arr[i].type_name()) + ": ignored", "an object");
        continue;
      }
      f(arr[i], i);
    }
  }

  std::string idOf(const json& e) {
    const auto it = e.find("id");
    if (it == e.end()) return "";
    if (it->is_string()) return it->get<std::string>();
    if (it->is_number_integer()) return std::to_string(it->get<long long>());
    return "";
  }

  bool point(const json& v, Point2* p) {
    if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number()) return false;
    p->x = v[0].get<double>();
    p->y = v[1].get<double>();
    return std::isfinite(p->x) && std::isfinite(p->y) && std::fabs(p->x) < 1e9 &&
           std::fabs(p->y) < 1e9;
  }

  bool requirePoint(const json& e, const char* key, const std::string& element, Point2* p) {
    if (!e.contains(key)) {
      add(Severity::kError, element, "has no \"" + std::string(key) + "\": ignored", "\"" +
          std::string(key) + "\": [x, y]");
      return false;
    }
    if (!point(e[key], p)) {
      add(Severity::kError, element, "\"" + std::string(key) + "\" is " + quoted(e[key]) + ": ignored",
          "[x, y], two numbers");
      return false;
    }
    return true;
  }

  bool claimId(const char* list, const std::string& id, const std::string& element) {
    if (id.empty()) return true;
    if (!ids_[list].insert(id).second) {
      add(Severity::kError, element, "id \"" + id + "\" is used twice: ignored",
          std::string("ids unique among the ") + list);
      return false;
    }
    return true;
  }

  void parseRobot(const json& r, Sketch& sketch) {
    if (!r.is_object()) {
      add(Severity::kError, "robot", "is not an object: the default robot is used",
          "{\"at\": [x, y], \"heading\": degrees}");
      return;
    }
    unknownKeys(r, {"at", "heading"}, "robot");
    if (r.contains("at") && !point(r["at"], &sketch.robot)) {
      add(Severity::kError, "robot", "\"at\" is " + quoted(r["at"]) + ": (0, 0) used", "[x, y]");
      sketch.robot = {};
    }
    if (r.contains("heading")) {
      if (r["heading"].is_number() && std::isfinite(r["heading"].get<double>()))
        sketch.heading = r["heading"].get<double>();
      else
        add(Severity::kError, "robot", "\"heading\" is " + quoted(r["heading"]) + ": 90 used",
            "degrees from the x axis, 90 = up the page");
    }
  }

  void parseTolerances(const json& t, SketchTolerances& tol) {
    if (!t.is_object()) {
      add(Severity::kError, "tolerances", "is not an object: defaults used");
      return;
    }
    struct Field {
      const char* key;
      double* value;
      double lo, hi;
    };
    const Field fields[] = {{"snap", &tol.snap, 0, 1e9},
                            {"snap_fraction", &tol.snap_fraction, 0.001, 0.2},
                            {"straight", &tol.straight, 0, 45},
                            {"right_angle", &tol.right_angle, 0, 45},
                            {"backward", &tol.backward, 0, 45},
                            {"bend", &tol.bend, 0, 0.5},
                            {"side", &tol.side, 0, 60}};
    std::set<std::string> known;
    for (const Field& f : fields) known.insert(f.key);
    unknownKeys(t, known, "tolerances");
    for (const Field& f : fields) {
      if (!t.contains(f.key)) continue;
      const json& v = t[f.key];
      if (v.is_number() && v.get<double>() >= f.lo && v.get<double>() <= f.hi)
        *f.value = v.get<double>();
      else
        add(Severity::kError, std::string("tolerances.") + f.key, "is " + quoted(v) + ": default used",
            "a number from " + num(f.lo) + " to " + num(f.hi));
    }
    if (tol.straight >= 90 - tol.right_angle)
      add(Severity::kError, "tolerances", "straight overlaps the right angle",
          "straight < 90 - right_angle");
  }

  void parseLandmark(const json& e, size_t i, Sketch& sketch) {
    SketchLandmark lm;
    lm.index = i;
    lm.id = idOf(e);
    const std::string element = elementName("landmarks", i, lm.id);
    unknownKeys(e, {"id", "name", "at"}, element);
    if (lm.id.empty()) {
      add(Severity::kError, element, "has no id: ignored", "\"id\": a name notifies and the stop refer to");
      return;
    }
    if (!e.contains("name") || !e["name"].is_string()) {
      add(Severity::kError, element, "has no name: ignored", landmarkNames(lexicon_));
      return;
    }
    lm.name = e["name"].get<std::string>();
    if (!requirePoint(e, "at", element, &lm.at) || !claimId("landmarks", lm.id, element)) return;
    lm.entry = findSketchLandmark(lexicon_, lm.name);
    if (lm.entry < 0)
      add(Severity::kError, element, "landmark \"" + lm.name + "\" is not in the lexicon: ignored",
          landmarkNames(lexicon_));
    sketch.landmarks.push_back(std::move(lm));
  }

  void parseMove(const json& e, size_t i, Sketch& sketch) {
    SketchMove mv;
    mv.index = i;
    mv.id = idOf(e);
    const std::string element = elementName("moves", i, mv.id);
    unknownKeys(e, {"id", "points"}, element);
    if (!claimId("moves", mv.id, element)) return;
    if (!e.contains("points") || !e["points"].is_array() || e["points"].size() < 2) {
      add(Severity::kError, element, "has no line: ignored",
          "\"points\": [[x, y], [x, y], ...], at least two points");
      return;
    }
    const json& pts = e["points"];
    if (pts.size() > kMaxSketchElements) {
      add(Severity::kError, element, "has " + std::to_string(pts.size()) + " points: ignored",
          "at most " + std::to_string(kMaxSketchElements));
      return;
    }
    for (size_t k = 0; k < pts.size(); ++k) {
      Point2 p;
      if (!point(pts[k], &p)) {
        add(Severity::kError, element, "point " + std::to_string(k) + " is " + quoted(pts[k]) +
            ": the move is ignored", "[x, y], two numbers");
        return;
      }
      mv.points.push_back(p);
    }
    sketch.moves.push_back(std::move(mv));
  }

  void parseJunction(const json& e, size_t i, Sketch& sketch) {
    SketchJunction j;
    j.index = i;
    j.id = idOf(e);
    const std::string element = elementName("junctions", i, j.id);
    unknownKeys(e, {"id", "at"}, element);
    if (!claimId("junctions", j.id, element) || !requirePoint(e, "at", element, &j.at)) return;
    sketch.junctions.push_back(std::move(j));
  }

  bool landmarkRef(const json& v, const std::string& element, const Sketch& sketch, std::string* id) {
    if (!v.is_string() && !v.is_number_integer()) {
      add(Severity::kError, element, "landmark reference " + quoted(v) + " is not an id: ignored",
          "the id of one of the sketch's landmarks");
      return false;
    }
    *id = v.is_string() ? v.get<std::string>() : std::to_string(v.get<long long>());
    for (const SketchLandmark& lm : sketch.landmarks)
      if (lm.id == *id) return true;
    add(Severity::kError, element, "refers to landmark \"" + *id + "\", which the sketch does not have: ignored",
        "the id of one of the sketch's landmarks");
    return false;
  }

  void parseNotify(const json& e, size_t i, Sketch& sketch) {
    SketchNotify n;
    n.index = i;
    n.id = idOf(e);
    const std::string element = elementName("notifies", i, n.id);
    unknownKeys(e, {"id", "from", "landmark", "kind"}, element);
    if (!claimId("notifies", n.id, element) || !requirePoint(e, "from", element, &n.from)) return;
    if (!e.contains("landmark")) {
      add(Severity::kError, element, "has no landmark: ignored", "\"landmark\": a landmark id");
      return;
    }
    if (!landmarkRef(e["landmark"], element, sketch, &n.landmark)) return;
    if (e.contains("kind")) {
      const std::string kind = e["kind"].is_string() ? e["kind"].get<std::string>() : quoted(e["kind"]);
      if (kind == "pass") n.kind = NotifyKind::kPass;
      else if (kind == "be") n.kind = NotifyKind::kBe;
      else if (kind != "auto")
        add(Severity::kWarning, element, "kind \"" + kind + "\" is unknown: auto used", "pass, be or auto");
    }
    sketch.notifies.push_back(std::move(n));
  }

  void parseStop(const json& e, Sketch& sketch) {
    if (!e.is_object()) {
      add(Severity::kError, "stop", "is not an object: ignored",
          "{\"landmarks\": [ids], \"at\": [x, y]}");
      return;
    }
    SketchStop s;
    s.id = idOf(e);
    const std::string element = "stop";
    unknownKeys(e, {"id", "at", "landmarks", "landmark"}, element);
    if (e.contains("at")) {
      Point2 p;
      if (point(e["at"], &p)) s.at = p;
      else add(Severity::kError, element, "\"at\" is " + quoted(e["at"]) + ": the end of the path used", "[x, y]");
    }
    json refs = json::array();
    if (e.contains("landmark")) refs.push_back(e["landmark"]);
    if (e.contains("landmarks")) {
      if (e["landmarks"].is_array()) {
        for (const json& r : e["landmarks"]) refs.push_back(r);
      } else {
        add(Severity::kError, element, "\"landmarks\" is not a list", "[landmark ids]");
      }
    }
    for (const json& r : refs) {
      std::string id;
      if (landmarkRef(r, element, sketch, &id)) s.landmarks.push_back(id);
    }
    sketch.stop = std::move(s);
  }

  const Lexicon& lexicon_;
  std::vector<SketchDiagnostic>& out_;
  std::map<std::string, std::set<std::string>> ids_;
};

// ---------------------------------------------------------------------------------------------
// Map reasoning.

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
    SketchDiagnostic d;
    d.severity = s;
    d.element = element;
    d.message = message;
    d.expected = expected;
    out_.diagnostics.push_back(std::move(d));
  }

  std::string moveName(size_t m) const { return elementName("moves", sk_.moves[m].index, sk_.moves[m].id); }

  Turn classify(double angle) const {
    const double a = std::fabs(angle);
    if (a <= tol_.straight) return Turn::kNone;
    if (std::fabs(a - 90) <= tol_.right_angle) return angle > 0 ? Turn::kLeft : Turn::kRight;
    if (a >= 180 - tol_.backward) return Turn::kBackward;
    return Turn::kUnclear;
  }

  // The path: the moves joined end to end from the robot, cut into straight legs at turns.
  bool buildPath() {
    if (sk_.moves.empty()) {
      add(Severity::kError, "moves", "the sketch has no move",
          "moves drawn from the robot's position to the target");
      return false;
    }
    struct Vertex {
      Point2 p;
      size_t move;
    };
    std::vector<Vertex> v{{sk_.robot, 0}};
    Point2 drawn_end = sk_.robot;
    for (size_t m = 0; m < sk_.moves.size(); ++m) {
      const SketchMove& mv = sk_.moves[m];
      const Point2 end = drawn_end;
      drawn_end = mv.points.back();
      const double gap = dist(mv.points.front(), end);
      if (gap > snap_) {
        add(Severity::kError, moveName(m),
            "starts at " + pointText(mv.points.front()) + ", " + num(gap) + " away from " +
                (m == 0 ? "the robot" : "the end of " + moveName(m - 1)) + " " + pointText(end) +
                ": joined to it",
            "a move starts where the path ends (within " + num(snap_) + ")");
      }
      double length = 0;
      for (size_t k = 1; k < mv.points.size(); ++k) length += dist(mv.points[k - 1], mv.points[k]);
      if (length <= snap_) {
        add(Severity::kWarning, moveName(m),
            "is " + num(length) + " long, within the snapping distance: read as part of the corner",
            "lines longer than " + num(snap_));
      }
      for (size_t k = 1; k < mv.points.size(); ++k) {
        // A piece shorter than the snapping distance is no line of its own.
        if (dist(mv.points[k], v.back().p) <= snap_) continue;
        v.push_back({mv.points[k], m});
      }
    }
    if (v.size() < 2) {
      add(Severity::kError, "moves", "the path has no length",
          "moves longer than the snapping distance " + num(snap_));
      return false;
    }
    // Corners: vertices where the direction changes by more than the straight tolerance.
    std::vector<size_t> cuts{0};
    for (size_t k = 1; k + 1 < v.size(); ++k) {
      const double change = normalizeDeg(headingOf(v[k].p, v[k + 1].p) - headingOf(v[k - 1].p, v[k].p));
      if (std::fabs(change) > tol_.straight) cuts.push_back(k);
    }
    cuts.push_back(v.size() - 1);
    // Merge legs whose chords turn out to be straight on.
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
      // A straight line may be drawn loosely, but not bent.
      const double len = leg.s1 - leg.s0;
      double worst = 0;
      size_t worst_move = leg.first_move;
      for (size_t k = cuts[c - 1] + 1; k < cuts[c]; ++k) {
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
      legs_.push_back(leg);
    }
    return true;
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
    for (int pass = 0; pass < 2; ++pass) {
      for (size_t i = 0; i < sk_.notifies.size(); ++i) {
        const SketchNotify& n = sk_.notifies[i];
        const SketchLandmark* lm = landmark(n.landmark);
        if (!lm) continue;
        used_.insert(lm->id);
        if (lm->entry < 0) continue;  // reported with the landmark
        const bool crossroads = lm->entry == crossroads_;
        if ((pass == 0) != crossroads) continue;
        const std::string element = elementName("notifies", n.index, n.id);
        const auto [s, d] = project(n.from);
        if (d > snap_) {
          add(Severity::kError, element,
              "starts at " + pointText(n.from) + ", " + num(d) + " away from the path: ignored",
              "a dashed line from a point of the path (within " + num(snap_) + ") to a landmark");
          continue;
        }
        if (crossroads && n.kind != NotifyKind::kPass) {
          markJunction(s, element);
          continue;
        }
        Relation r;
        r.entry = lm->entry;
        r.element = element;
        r.landmark = lm;
        r.side = sideOf(pointAt(s), lm->at, headingAt(s));
        Place* place = n.kind == NotifyKind::kPass ? nullptr : placeNear(s, false);
        if (place && n.kind == NotifyKind::kAuto && !place->start && !place->end && !place->corner &&
            !place->junction)
          place = nullptr;
        if (place) {
          place->relations.push_back(r);
        } else {
          MidItem item;
          item.s = s;
          item.be = n.kind == NotifyKind::kBe;
          item.relation = r;
          mids_.push_back(item);
        }
      }
    }
    std::stable_sort(mids_.begin(), mids_.end(), [](const MidItem& a, const MidItem& b) { return a.s < b.s; });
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
    std::string s;
    for (size_t m : moves) s += (s.empty() ? "" : ", ") + moveName(m);
    return s;
  }

  std::vector<const MidItem*> itemsIn(size_t k) const {
    std::vector<const MidItem*> items;
    for (const MidItem& item : mids_)
      if ((k == 0 ? item.s >= places_[k].s : item.s > places_[k].s) && item.s <= places_[k + 1].s)
        items.push_back(&item);
    return items;
  }

  std::string join(const std::vector<std::string>& v) const {
    std::string s;
    for (const std::string& e : v) s += (s.empty() ? "" : ", ") + e;
    return s;
  }

  bool plainJunction(const Place& p) const {
    return p.junction && !p.end && p.relations.empty() && (p.turn == Turn::kNone);
  }

  void emit() {
    const Place& start = places_.front();
    if (start.relations.empty())
      add(Severity::kWarning, "robot", "no landmark is connected to the robot: no $START",
          "a notify from the robot's position to a landmark");
    position("START", start.relations, true);
    if (start.junction) line("$BE(AT, CrossRoads)", join(start.elements));
    if (start.turn != Turn::kNone && start.turn != Turn::kUnclear)
      line(std::string("$TURN(") + turnWord(start.turn) + ")", moveName(0));

    const size_t last = places_.size() - 1;
    size_t k = 0;
    while (k < last) {
      // Counts: junctions passed with nothing to note, then a turn at the n-th one.
      size_t m = k + 1;
      while (m < last && plainJunction(places_[m]) && itemsIn(m - 1).empty()) ++m;
      const Place& at = places_[m];
      if (m - k >= 2 && m < last && at.junction && at.relations.empty() && itemsIn(m - 1).empty() &&
          (at.turn == Turn::kLeft || at.turn == Turn::kRight)) {
        std::vector<std::string> src;
        for (size_t q = k; q < m; ++q) src.push_back(stretchMoves(q));
        for (size_t q = k + 1; q <= m; ++q) src.push_back(join(places_[q].elements));
        src.push_back(at.corner_element);
        line("$GO(" + std::to_string(m - k) + ", " + turnWord(at.turn) + ")", join(src));
        k = m;
        continue;
      }
      const Place& next = places_[k + 1];
      const std::vector<const MidItem*> items = itemsIn(k);
      std::vector<Relation> arriving = next.relations;
      if (k == 0 && items.empty() && next.junction) {
        line("$GO(FORWARD, CrossRoads)", stretchMoves(k) + ", " + join(next.elements));
      } else {
        line("$GO(FORWARD)", stretchMoves(k));
        for (const MidItem* item : items) {
          if (item->be) position("BE", {item->relation}, true);
          else pass(item->relation);
        }
        if (next.junction) line("$BE(AT, CrossRoads)", join(next.elements));
      }
      if (next.end && has_stop_) {
        position("STOP", arriving, false);
      } else {
        position("BE", arriving, true);
      }
      if (next.turn != Turn::kNone && next.turn != Turn::kUnclear)
        line(std::string("$TURN(") + turnWord(next.turn) + ")", next.corner_element);
      ++k;
    }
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

std::optional<Sketch> parseSketch(std::string_view json_text, const Lexicon& lexicon,
                                  std::vector<SketchDiagnostic>& out) {
  return Parser(lexicon, out).parse(json_text);
}

std::string sketchToJson(const Sketch& sketch) {
  const auto pt = [](const Point2& p) { return ordered_json::array({p.x, p.y}); };
  ordered_json doc;
  doc["sketch"] = sketch.version;
  if (!sketch.title.empty()) doc["title"] = sketch.title;
  doc["robot"] = {{"at", pt(sketch.robot)}, {"heading", sketch.heading}};
  const SketchTolerances defaults;
  ordered_json tol = ordered_json::object();
  const auto tolField = [&](const char* key, double v, double d) {
    if (v != d) tol[key] = v;
  };
  tolField("snap", sketch.tolerances.snap, defaults.snap);
  tolField("snap_fraction", sketch.tolerances.snap_fraction, defaults.snap_fraction);
  tolField("straight", sketch.tolerances.straight, defaults.straight);
  tolField("right_angle", sketch.tolerances.right_angle, defaults.right_angle);
  tolField("backward", sketch.tolerances.backward, defaults.backward);
  tolField("bend", sketch.tolerances.bend, defaults.bend);
  tolField("side", sketch.tolerances.side, defaults.side);
  if (!tol.empty()) doc["tolerances"] = tol;
  doc["landmarks"] = ordered_json::array();
  for (const SketchLandmark& l : sketch.landmarks)
    doc["landmarks"].push_back({{"id", l.id}, {"name", l.name}, {"at", pt(l.at)}});
  doc["moves"] = ordered_json::array();
  for (const SketchMove& m : sketch.moves) {
    ordered_json e;
    if (!m.id.empty()) e["id"] = m.id;
    e["points"] = ordered_json::array();
    for (const Point2& p : m.points) e["points"].push_back(pt(p));
    doc["moves"].push_back(e);
  }
  doc["junctions"] = ordered_json::array();
  for (const SketchJunction& j : sketch.junctions) {
    ordered_json e;
    if (!j.id.empty()) e["id"] = j.id;
    e["at"] = pt(j.at);
    doc["junctions"].push_back(e);
  }
  doc["notifies"] = ordered_json::array();
  for (const SketchNotify& n : sketch.notifies) {
    ordered_json e;
    if (!n.id.empty()) e["id"] = n.id;
    e["from"] = pt(n.from);
    e["landmark"] = n.landmark;
    if (n.kind != NotifyKind::kAuto) e["kind"] = n.kind == NotifyKind::kPass ? "pass" : "be";
    doc["notifies"].push_back(e);
  }
  if (sketch.stop) {
    ordered_json e;
    if (!sketch.stop->id.empty()) e["id"] = sketch.stop->id;
    if (sketch.stop->at) e["at"] = pt(*sketch.stop->at);
    e["landmarks"] = sketch.stop->landmarks;
    doc["stop"] = e;
  }
  return doc.dump(2, ' ', false, ordered_json::error_handler_t::replace) + "\n";
}

std::optional<Sketch> parseSketchText(std::string_view text, const Lexicon& lexicon,
                                      std::vector<SketchDiagnostic>& out) {
  const size_t first = text.find_first_not_of(" \t\r\n");
  if (first != std::string_view::npos && text[first] == '<') return parseSketchSvg(text, lexicon, out);
  return parseSketch(text, lexicon, out);
}

SketchReading readSketch(const Sketch& sketch, const Lexicon& lexicon) {
  SketchReading reading;
  Reasoner(sketch, lexicon, reading).run();
  reading.readable = std::none_of(reading.diagnostics.begin(), reading.diagnostics.end(),
                                  [](const SketchDiagnostic& d) { return d.severity == Severity::kError; });
  return reading;
}

SketchConversion convertSketch(std::string_view json_text, const Interpreter& interpreter) {
  SketchConversion c;
  std::vector<SketchDiagnostic> parse_diagnostics;
  c.sketch = parseSketchText(json_text, interpreter.lexicon(), parse_diagnostics);
  if (c.sketch) c.reading = readSketch(*c.sketch, interpreter.lexicon());
  c.reading.diagnostics.insert(c.reading.diagnostics.begin(), parse_diagnostics.begin(),
                               parse_diagnostics.end());
  c.reading.readable = c.sketch && std::none_of(c.reading.diagnostics.begin(), c.reading.diagnostics.end(),
                                                [](const SketchDiagnostic& d) { return d.severity == Severity::kError; });
  c.route = interpreter.interpret(c.reading.ril, Language::kRil);
  return c;
}

std::string formatSketchDiagnostic(const SketchDiagnostic& d, const std::string& source) {
  std::string s = source;
  if (d.pos.line > 0) s += ":" + std::to_string(d.pos.line) + ":" + std::to_string(d.pos.column);
  if (!d.element.empty()) s += ": " + d.element;
  s += std::string(": ") + toString(d.severity) + ": " + d.message;
  if (!d.expected.empty()) s += " (expected: " + d.expected + ")";
  return s;
}

}  // namespace ril_interpreter
