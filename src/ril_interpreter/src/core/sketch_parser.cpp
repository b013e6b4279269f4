// The sketch parser: JSON text -> typed sketch, checked once (types, references, lexicon
// names); every element that cannot be taken is left out with a diagnostic naming it.
#include <algorithm>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "ril_interpreter/sketch.h"
#include "ril_interpreter/text.h"
#include "sketch_internal.h"

namespace ril_interpreter {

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

using nlohmann::json;
using sketch_detail::addDiagnostic;
using sketch_detail::elementName;
using sketch_detail::joinComma;
using sketch_detail::num;

// A JSON value as a diagnostic quotes it: short, and valid UTF-8.
std::string quoted(const json& v) {
  std::string s = v.dump(-1, ' ', false, json::error_handler_t::replace);
  if (s.size() > 60) s = s.substr(0, 57) + "...";
  return s;
}

std::string landmarkNames(const Lexicon& lexicon) {
  std::vector<std::string> names;
  for (const LandmarkEntry& e : lexicon.landmarks()) names.push_back(e.name);
  return "a landmark of the lexicon: " + joinComma(names);
}

class Parser {
 public:
  Parser(const Lexicon& lexicon, std::vector<SketchDiagnostic>& out) : lexicon_(lexicon), out_(out) {}

  std::optional<Sketch> parse(std::string_view text) {
    const std::optional<json> doc = readDocument(text);
    if (!doc || !knownVersion(*doc)) return std::nullopt;
    return readElements(*doc);
  }

 private:
  // The text as a JSON object, or nullopt with the reason (too long, no JSON, no object).
  std::optional<json> readDocument(std::string_view text) {
    if (text.size() > kMaxSketchBytes) {
      add(Severity::kError, "", "the sketch is " + std::to_string(text.size()) + " bytes long",
          "at most " + std::to_string(kMaxSketchBytes) + " bytes");
      return std::nullopt;
    }
    json doc;
    try {
      doc = json::parse(text.begin(), text.end());
    } catch (const json::parse_error& e) {
      // A syntax error is told by line and column, not by element.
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
    return doc;
  }

  // Only format 1 is read: another version may mean the same keys differently.
  bool knownVersion(const json& doc) {
    const auto version = doc.find("sketch");
    if (version == doc.end() || !version->is_number_integer() || version->get<int>() != 1) {
      add(Severity::kError, "sketch",
          version == doc.end() ? "no format version" : "format version " + quoted(*version),
          "\"sketch\": 1");
      return false;
    }
    return true;
  }

  // The elements in their lists' order: the landmarks before the notifies and the stop that
  // refer to them.
  Sketch readElements(const json& doc) {
    Sketch sketch;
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
  void add(Severity s, const std::string& element, const std::string& message,
           const std::string& expected = "") {
    addDiagnostic(out_, s, element, message, expected);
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
            "unknown key \"" + key + "\": ignored", "one of " + joinComma(known));
    }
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

}  // namespace

std::optional<Sketch> parseSketch(std::string_view json_text, const Lexicon& lexicon,
                                  std::vector<SketchDiagnostic>& out) {
  return Parser(lexicon, out).parse(json_text);
}

}  // namespace ril_interpreter
