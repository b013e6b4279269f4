// Sketches drawn in SVG: solid lines are moves, dashed lines notifies (docs/ril.md,
// "Sketches in SVG"). The SVG is read into the JSON form and checked by parseSketch.
#include <tinyxml2.h>

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "ril_interpreter/sketch.h"

namespace ril_interpreter {
namespace {

using nlohmann::ordered_json;
using tinyxml2::XMLElement;

enum class Role { kNone, kRobot, kMove, kNotify, kLandmark, kJunction, kStop, kIgnore };

Role roleOf(const char* cls) {
  if (!cls) return Role::kNone;
  std::istringstream in(cls);
  std::string token;
  while (in >> token) {
    if (token == "robot") return Role::kRobot;
    if (token == "move" || token == "moves") return Role::kMove;
    if (token == "notify") return Role::kNotify;
    if (token == "landmark") return Role::kLandmark;
    if (token == "junction") return Role::kJunction;
    if (token == "stop") return Role::kStop;
    if (token == "target" || token == "ignore") return Role::kIgnore;  // drawing only
  }
  return Role::kNone;
}

std::string localName(const XMLElement* e) {
  const std::string n = e->Name();
  const size_t colon = n.find(':');
  return colon == std::string::npos ? n : n.substr(colon + 1);
}

struct Context {
  Role role = Role::kNone;
  double dx = 0, dy = 0;
  bool dashed = false;
};

struct Line {
  std::vector<Point2> points;  // SVG coordinates
  int line = 0;                // in the SVG text
  std::string id, landmark, kind;
};

struct Unit {
  Point2 at;
  bool has_at = false;
  std::string name, id;
  int line = 0;
  std::vector<Line> dashed;  // the stop's lines to its landmarks
  std::string landmarks;     // data-landmarks
  double heading = 90;
};

class SvgReader {
 public:
  SvgReader(const Lexicon& lexicon, std::vector<SketchDiagnostic>& out) : lexicon_(lexicon), out_(out) {}

  std::optional<std::string> read(std::string_view text) {
    tinyxml2::XMLDocument xml;
    if (xml.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS) {
      SketchDiagnostic d;
      d.message = std::string("not SVG: ") + (xml.ErrorStr() ? xml.ErrorStr() : "XML error");
      d.expected = "an SVG drawing (docs/ril.md, \"Sketches in SVG\")";
      d.pos.line = static_cast<uint32_t>(std::max(1, xml.ErrorLineNum()));
      d.pos.column = 1;
      out_.push_back(d);
      return std::nullopt;
    }
    const XMLElement* root = xml.RootElement();
    if (!root || localName(root) != "svg") {
      add(Severity::kError, "", "the root element is <" + std::string(root ? root->Name() : "") + ">",
          "<svg>");
      return std::nullopt;
    }
    for (const XMLElement* c = root->FirstChildElement(); c; c = c->NextSiblingElement()) walk(c, Context{});
    return assemble(root);
  }

 private:
  void add(Severity s, const std::string& element, const std::string& message, const std::string& expected = "") {
    SketchDiagnostic d;
    d.severity = s;
    d.element = element;
    d.message = message;
    d.expected = expected;
    out_.push_back(std::move(d));
  }
  std::string where(const XMLElement* e) const {
    return "<" + std::string(e->Name()) + "> line " + std::to_string(e->GetLineNum());
  }

  static std::string attr(const XMLElement* e, const char* name) {
    const char* v = e->Attribute(name);
    return v ? v : "";
  }
  static double num(const XMLElement* e, const char* name) {
    const char* v = e->Attribute(name);
    return v ? std::strtod(v, nullptr) : 0.0;
  }

  bool dashed(const XMLElement* e, bool inherited) const {
    std::string dash = attr(e, "stroke-dasharray");
    const std::string style = attr(e, "style");
    const size_t at = style.find("stroke-dasharray");
    if (at != std::string::npos) {
      const size_t colon = style.find(':', at), end = style.find(';', at);
      if (colon != std::string::npos) dash = style.substr(colon + 1, end == std::string::npos ? std::string::npos : end - colon - 1);
    }
    while (!dash.empty() && std::isspace(static_cast<unsigned char>(dash.front()))) dash.erase(dash.begin());
    if (dash.empty()) return inherited;
    return dash.rfind("none", 0) != 0 && dash != "0";
  }

  void transform(const XMLElement* e, Context& ctx) {
    const std::string t = attr(e, "transform");
    if (t.empty()) return;
    size_t at = 0;
    while ((at = t.find_first_not_of(" ,\t\n", at)) != std::string::npos) {
      const size_t open = t.find('(', at), close = t.find(')', at);
      if (open == std::string::npos || close == std::string::npos) break;
      const std::string fn = t.substr(at, open - at);
      const std::vector<double> args = numbers(t.substr(open + 1, close - open - 1));
      if (fn.find("translate") != std::string::npos && !args.empty()) {
        ctx.dx += args[0];
        ctx.dy += args.size() > 1 ? args[1] : 0;
      } else {
        add(Severity::kWarning, where(e), "transform " + fn + "() is not read: ignored", "translate() only");
      }
      at = close + 1;
    }
  }

  static std::vector<double> numbers(const std::string& s) {
    std::vector<double> v;
    const char* p = s.c_str();
    while (*p) {
      if (std::isdigit(static_cast<unsigned char>(*p)) || *p == '-' || *p == '+' || *p == '.') {
        char* end = nullptr;
        const double d = std::strtod(p, &end);
        if (end == p) {
          ++p;
          continue;
        }
        v.push_back(d);
        p = end;
      } else {
        ++p;
      }
    }
    return v;
  }

  // The vertices of a line-like element, in SVG coordinates.
  std::vector<Point2> vertices(const XMLElement* e, const Context& ctx) {
    const std::string tag = localName(e);
    std::vector<Point2> pts;
    if (tag == "line") {
      pts = {{num(e, "x1"), num(e, "y1")}, {num(e, "x2"), num(e, "y2")}};
    } else if (tag == "polyline" || tag == "polygon") {
      const std::vector<double> v = numbers(attr(e, "points"));
      for (size_t i = 0; i + 1 < v.size(); i += 2) pts.push_back({v[i], v[i + 1]});
      if (tag == "polygon" && !pts.empty()) pts.push_back(pts.front());
    } else if (tag == "path") {
      pts = pathVertices(e);
    }
    for (Point2& p : pts) p = {p.x + ctx.dx, p.y + ctx.dy};
    return pts;
  }

  std::vector<Point2> pathVertices(const XMLElement* e) {
    const std::string d = attr(e, "d");
    std::vector<Point2> pts;
    Point2 cur, start;
    char cmd = 0;
    bool curved = false;
    size_t i = 0;
    const auto next = [&](double* v) {
      while (i < d.size() && (std::isspace(static_cast<unsigned char>(d[i])) || d[i] == ',')) ++i;
      if (i >= d.size() || std::isalpha(static_cast<unsigned char>(d[i]))) return false;
      char* end = nullptr;
      *v = std::strtod(d.c_str() + i, &end);
      if (end == d.c_str() + i) return false;
      i = static_cast<size_t>(end - d.c_str());
      return true;
    };
    while (i < d.size()) {
      while (i < d.size() && (std::isspace(static_cast<unsigned char>(d[i])) || d[i] == ',')) ++i;
      if (i >= d.size()) break;
      if (std::isalpha(static_cast<unsigned char>(d[i]))) cmd = d[i++];
      const bool rel = std::islower(static_cast<unsigned char>(cmd));
      const char c = static_cast<char>(std::toupper(static_cast<unsigned char>(cmd)));
      // Arguments per segment and which of them is the end point.
      int n = 0;
      switch (c) {
        case 'M': case 'L': case 'T': n = 2; break;
        case 'H': case 'V': n = 1; break;
        case 'C': n = 6; break;
        case 'S': case 'Q': n = 4; break;
        case 'A': n = 7; break;
        case 'Z':
          cur = start;
          pts.push_back(cur);
          cmd = 0;
          continue;
        default:
          add(Severity::kWarning, where(e), std::string("path command '") + cmd + "' is not read: the rest of the path ignored");
          return pts;
      }
      double a[7];
      bool ok = true;
      for (int k = 0; k < n && ok; ++k) ok = next(&a[k]);
      if (!ok) break;
      Point2 p = cur;
      if (c == 'H') p.x = rel ? cur.x + a[0] : a[0];
      else if (c == 'V') p.y = rel ? cur.y + a[0] : a[0];
      else p = rel ? Point2{cur.x + a[n - 2], cur.y + a[n - 1]} : Point2{a[n - 2], a[n - 1]};
      if (c == 'C' || c == 'S' || c == 'Q' || c == 'T' || c == 'A') curved = true;
      if (c == 'M') {
        start = p;
        cmd = rel ? 'l' : 'L';  // further pairs are lines
      }
      cur = p;
      pts.push_back(p);
    }
    if (curved)
      add(Severity::kWarning, where(e), "curves are read as straight lines between their ends",
          "straight lines (M, L, H, V, Z)");
    return pts;
  }

  // A point standing for an element: a circle's centre, a shape's box centre, a text's anchor.
  bool position(const XMLElement* e, const Context& ctx, Point2* at, bool allow_text) {
    const std::string tag = localName(e);
    Context inner = ctx;
    transform(e, inner);
    if (tag == "circle" || tag == "ellipse") {
      *at = {num(e, "cx") + inner.dx, num(e, "cy") + inner.dy};
      return true;
    }
    if (tag == "rect" || tag == "image" || tag == "use") {
      *at = {num(e, "x") + num(e, "width") / 2 + inner.dx, num(e, "y") + num(e, "height") / 2 + inner.dy};
      return true;
    }
    if (tag == "polygon" || tag == "polyline" || tag == "path" || tag == "line") {
      const std::vector<Point2> pts = vertices(e, inner);
      if (pts.empty()) return false;
      double x0 = pts[0].x, x1 = x0, y0 = pts[0].y, y1 = y0;
      for (const Point2& p : pts) x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
      *at = {(x0 + x1) / 2, (y0 + y1) / 2};
      return true;
    }
    if (tag == "text" && allow_text) {
      *at = {num(e, "x") + inner.dx, num(e, "y") + inner.dy};
      return true;
    }
    for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement())
      if (position(c, inner, at, allow_text)) return true;
    return false;
  }

  static std::string textOf(const XMLElement* e) {
    std::string s;
    if (localName(e) == "text" || localName(e) == "tspan") {
      for (const tinyxml2::XMLNode* n = e->FirstChild(); n; n = n->NextSibling()) {
        if (n->ToText()) s += n->Value();
        else if (n->ToElement()) s += textOf(n->ToElement());
      }
      return s;
    }
    for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
      if (localName(c) == "title") continue;
      s = textOf(c);
      if (!s.empty()) return s;
    }
    return s;
  }

  static std::string trim(std::string s) {
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
    size_t b = 0;
    while (b < s.size() && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
    return s.substr(b);
  }

  void collectDashed(const XMLElement* e, Context ctx, std::vector<Line>& out) {
    transform(e, ctx);
    ctx.dashed = dashed(e, ctx.dashed);
    const std::string tag = localName(e);
    if ((tag == "line" || tag == "polyline" || tag == "path") && ctx.dashed) {
      Line l;
      l.points = vertices(e, Context{Role::kNone, ctx.dx, ctx.dy, true});
      l.line = e->GetLineNum();
      l.landmark = attr(e, "data-landmark");
      if (l.points.size() >= 2) out.push_back(l);
    }
    for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) collectDashed(c, ctx, out);
  }

  void unit(const XMLElement* e, const Context& ctx, Role role) {
    Unit u;
    u.line = e->GetLineNum();
    u.id = attr(e, "data-id");
    if (u.id.empty()) u.id = attr(e, "id");
    u.name = attr(e, "data-name");
    if (u.name.empty() && role == Role::kLandmark) u.name = trim(textOf(e));
    u.landmarks = attr(e, "data-landmarks");
    if (e->Attribute("data-heading")) u.heading = num(e, "data-heading");
    Context inner = ctx;
    u.has_at = position(e, inner, &u.at, false) || position(e, inner, &u.at, true);
    if (!u.has_at) add(Severity::kError, where(e), "a " + roleName(role) + " without a position: ignored",
                       "a circle, shape or text inside it");
    if (role == Role::kStop) collectDashed(e, ctx, u.dashed);
    switch (role) {
      case Role::kRobot:
        if (robot_) add(Severity::kWarning, where(e), "a second robot: ignored", "one robot");
        else robot_ = u;
        break;
      case Role::kLandmark: landmarks_.push_back(u); break;
      case Role::kJunction: junctions_.push_back(u); break;
      case Role::kStop:
        if (stop_) add(Severity::kWarning, where(e), "a second stop: ignored", "one stop");
        else stop_ = u;
        break;
      default: break;
    }
  }

  static std::string roleName(Role r) {
    switch (r) {
      case Role::kRobot: return "robot";
      case Role::kLandmark: return "landmark";
      case Role::kJunction: return "junction";
      case Role::kStop: return "stop";
      case Role::kMove: return "move";
      case Role::kNotify: return "notify";
      default: return "element";
    }
  }

  void walk(const XMLElement* e, Context ctx) {
    const std::string tag = localName(e);
    if (tag == "defs" || tag == "title" || tag == "desc" || tag == "metadata" || tag == "style") return;
    const Role own = roleOf(e->Attribute("class"));
    if (own != Role::kNone) ctx.role = own;
    if (ctx.role == Role::kIgnore) return;
    if (ctx.role == Role::kRobot || ctx.role == Role::kLandmark || ctx.role == Role::kJunction ||
        ctx.role == Role::kStop) {
      unit(e, ctx, ctx.role);  // reads the element's own transform itself
      return;
    }
    transform(e, ctx);
    ctx.dashed = dashed(e, ctx.dashed);
    if (tag == "line" || tag == "polyline" || tag == "path") {
      Line l;
      l.points = vertices(e, ctx);
      l.line = e->GetLineNum();
      l.id = attr(e, "id");
      l.landmark = attr(e, "data-landmark");
      if (l.landmark.empty() && e->Parent() && e->Parent()->ToElement())
        l.landmark = attr(e->Parent()->ToElement(), "data-landmark");
      l.kind = attr(e, "data-kind");
      const Role role = ctx.role != Role::kNone ? ctx.role : ctx.dashed ? Role::kNotify : Role::kMove;
      if (l.points.size() < 2) {
        add(Severity::kWarning, where(e), "a line without two points: ignored");
      } else if (role == Role::kMove) {
        moves_.push_back(l);
      } else {
        notifies_.push_back(l);
      }
      return;
    }
    if (tag == "text" && ctx.role == Role::kNone) {
      // A label naming a landmark of the lexicon is that landmark.
      const std::string name = trim(textOf(e));
      if (!name.empty() && findSketchLandmark(lexicon_, name) >= 0) {
        Unit u;
        u.name = name;
        u.line = e->GetLineNum();
        u.id = attr(e, "id");
        u.at = {num(e, "x") + ctx.dx, num(e, "y") + ctx.dy};
        u.has_at = true;
        landmarks_.push_back(u);
      }
      return;
    }
    for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) walk(c, ctx);
  }

  // SVG (y down) to sketch coordinates (y up).
  static ordered_json pt(const Point2& p) { return ordered_json::array({p.x, -p.y}); }
  static double d2(const Point2& a, const Point2& b) { return std::hypot(a.x - b.x, a.y - b.y); }

  // The landmark a dashed line points at (its data-landmark, else the landmark nearest to
  // either end); *from gets the other end.
  const Unit* nearestLandmark(const Line& l, Point2* from) const {
    const Point2 a = l.points.front(), b = l.points.back();
    const Unit* best = nullptr;
    double best_d = std::numeric_limits<double>::infinity();
    for (const Unit& u : landmarks_) {
      if (!u.has_at) continue;
      const double da = d2(a, u.at), db = d2(b, u.at);
      if (!l.landmark.empty()) {
        if (u.id != l.landmark) continue;
        *from = da > db ? a : b;
        return &u;
      }
      if (std::min(da, db) < best_d) {
        best_d = std::min(da, db);
        best = &u;
        *from = da < db ? b : a;
      }
    }
    return best;
  }

  std::string assemble(const XMLElement* root) {
    ordered_json doc;
    doc["sketch"] = 1;
    if (const XMLElement* t = root->FirstChildElement("title"); t && t->GetText()) doc["title"] = t->GetText();
    if (const char* tol = root->Attribute("data-tolerances")) {
      try {
        doc["tolerances"] = ordered_json::parse(tol);
      } catch (const ordered_json::parse_error&) {
        add(Severity::kError, "<svg> data-tolerances", "is not JSON: defaults used", "{\"straight\": 20, ...}");
      }
    }
    if (robot_) {
      doc["robot"] = {{"at", pt(robot_->at)}, {"heading", robot_->heading}};
    } else if (!moves_.empty()) {
      add(Severity::kWarning, "robot", "the SVG has no element of class robot: the robot stands at the start of the first move",
          "a circle (or group) with class=\"robot\"");
      doc["robot"] = {{"at", pt(moves_.front().points.front())}, {"heading", 90}};
    }
    doc["landmarks"] = ordered_json::array();
    int n = 0;
    for (Unit& u : landmarks_) {
      if (!u.has_at) continue;
      if (u.id.empty()) u.id = "svg-" + std::to_string(u.line) + (n ? "-" + std::to_string(n) : "");
      ++n;
      doc["landmarks"].push_back({{"id", u.id}, {"name", u.name}, {"at", pt(u.at)}});
    }
    doc["moves"] = ordered_json::array();
    for (const Line& l : moves_) {
      ordered_json m;
      m["id"] = l.id.empty() ? "svg line " + std::to_string(l.line) : l.id;
      m["points"] = ordered_json::array();
      for (const Point2& p : l.points) m["points"].push_back(pt(p));
      doc["moves"].push_back(m);
    }
    doc["junctions"] = ordered_json::array();
    for (const Unit& u : junctions_)
      if (u.has_at) doc["junctions"].push_back({{"id", u.id.empty() ? "svg line " + std::to_string(u.line) : u.id}, {"at", pt(u.at)}});
    doc["notifies"] = ordered_json::array();
    for (const Line& l : notifies_) {
      ordered_json e;
      e["id"] = l.id.empty() ? "svg line " + std::to_string(l.line) : l.id;
      Point2 from = l.points.front();
      const Unit* lm = nearestLandmark(l, &from);
      e["from"] = pt(from);
      if (lm) e["landmark"] = lm->id;
      else if (!l.landmark.empty()) e["landmark"] = l.landmark;  // the parser names the missing one
      if (!l.kind.empty()) e["kind"] = l.kind;
      doc["notifies"].push_back(e);
    }
    if (stop_) {
      ordered_json s;
      s["id"] = stop_->id.empty() ? "svg line " + std::to_string(stop_->line) : stop_->id;
      if (stop_->has_at) s["at"] = pt(stop_->at);
      s["landmarks"] = ordered_json::array();
      std::istringstream ids(stop_->landmarks);
      for (std::string id; ids >> id;) s["landmarks"].push_back(id);
      for (const Line& l : stop_->dashed) {
        Point2 from;
        if (const Unit* lm = nearestLandmark(l, &from)) s["landmarks"].push_back(lm->id);
      }
      doc["stop"] = s;
    }
    return doc.dump(-1, ' ', false, ordered_json::error_handler_t::replace);
  }

  const Lexicon& lexicon_;
  std::vector<SketchDiagnostic>& out_;
  std::optional<Unit> robot_, stop_;
  std::vector<Unit> landmarks_, junctions_;
  std::vector<Line> moves_, notifies_;
};

}  // namespace

std::optional<Sketch> parseSketchSvg(std::string_view svg, const Lexicon& lexicon,
                                     std::vector<SketchDiagnostic>& out) {
  if (svg.size() > kMaxSketchBytes) {
    SketchDiagnostic d;
    d.message = "the sketch is " + std::to_string(svg.size()) + " bytes long";
    d.expected = "at most " + std::to_string(kMaxSketchBytes) + " bytes";
    out.push_back(d);
    return std::nullopt;
  }
  const std::optional<std::string> json = SvgReader(lexicon, out).read(svg);
  if (!json) return std::nullopt;
  return parseSketch(*json, lexicon, out);
}

}  // namespace ril_interpreter
