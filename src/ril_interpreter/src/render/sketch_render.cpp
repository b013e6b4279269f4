// Sketch pictures: one drawing routine, two back ends (SVG text, cairo PNG).
#include "ril_interpreter/sketch_render.h"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>
#include <vector>

namespace ril_interpreter {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct Rgb {
  double r = 0, g = 0, b = 0;
};

Rgb hex(const char* h) {
  unsigned v = 0;
  std::sscanf(h + 1, "%x", &v);
  return {((v >> 16) & 255) / 255.0, ((v >> 8) & 255) / 255.0, (v & 255) / 255.0};
}

struct Style {
  const char* stroke = "#000000";
  const char* fill = nullptr;  // nullptr: none
  double width = 1;
  bool dashed = false;
};

enum class Anchor { kStart, kMiddle, kEnd };

class Canvas {
 public:
  virtual ~Canvas() = default;
  virtual void path(const std::vector<Point2>& pts, const Style& style, bool closed) = 0;
  virtual void circle(const Point2& c, double r, const Style& style) = 0;
  virtual void text(const Point2& p, const std::string& s, double size, const char* color, bool bold,
                    Anchor anchor) = 0;
  virtual void group(const std::string& cls, const std::string& data) { (void)cls, (void)data; }
  virtual void endGroup() {}
};

std::string xmlEscape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '&': out += "&amp;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  std::string s = buf;
  while (!s.empty() && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s == "-0" ? "0" : s;
}

class SvgCanvas : public Canvas {
 public:
  SvgCanvas(int w, int h, const std::string& title) {
    out_ << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
         << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << w << "\" height=\"" << h
         << "\" viewBox=\"0 0 " << w << " " << h << "\" font-family=\"DejaVu Sans, sans-serif\">\n";
    if (!title.empty()) out_ << "<title>" << xmlEscape(title) << "</title>\n";
    out_ << "<rect width=\"" << w << "\" height=\"" << h << "\" fill=\"#ffffff\"/>\n";
  }
  std::string finish() {
    out_ << "</svg>\n";
    return out_.str();
  }
  void path(const std::vector<Point2>& pts, const Style& style, bool closed) override {
    out_ << (closed ? "<polygon" : "<polyline") << " points=\"";
    for (size_t i = 0; i < pts.size(); ++i) out_ << (i ? " " : "") << fmt(pts[i].x) << "," << fmt(pts[i].y);
    out_ << "\"" << attrs(style) << "/>\n";
  }
  void circle(const Point2& c, double r, const Style& style) override {
    out_ << "<circle cx=\"" << fmt(c.x) << "\" cy=\"" << fmt(c.y) << "\" r=\"" << fmt(r) << "\""
         << attrs(style) << "/>\n";
  }
  void text(const Point2& p, const std::string& s, double size, const char* color, bool bold,
            Anchor anchor) override {
    out_ << "<text x=\"" << fmt(p.x) << "\" y=\"" << fmt(p.y) << "\" font-size=\"" << fmt(size)
         << "\" fill=\"" << color << "\"" << (bold ? " font-weight=\"bold\"" : "")
         << " text-anchor=\"" << (anchor == Anchor::kStart ? "start" : anchor == Anchor::kMiddle ? "middle" : "end")
         << "\">" << xmlEscape(s) << "</text>\n";
  }
  void group(const std::string& cls, const std::string& data) override {
    out_ << "<g class=\"" << cls << "\"" << data << ">\n";
  }
  void endGroup() override { out_ << "</g>\n"; }

 private:
  static std::string attrs(const Style& s) {
    std::string a = " fill=\"" + std::string(s.fill ? s.fill : "none") + "\" stroke=\"" + s.stroke +
                    "\" stroke-width=\"" + fmt(s.width) + "\" stroke-linejoin=\"round\" stroke-linecap=\"round\"";
    if (s.dashed) a += " stroke-dasharray=\"" + fmt(3 * s.width + 4) + "," + fmt(2 * s.width + 4) + "\"";
    return a;
  }
  std::ostringstream out_;
};

class CairoCanvas : public Canvas {
 public:
  CairoCanvas(int w, int h)
      : surface_(cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h)), cr_(cairo_create(surface_)) {
    cairo_set_source_rgb(cr_, 1, 1, 1);
    cairo_paint(cr_);
    cairo_set_line_join(cr_, CAIRO_LINE_JOIN_ROUND);
    cairo_set_line_cap(cr_, CAIRO_LINE_CAP_ROUND);
  }
  ~CairoCanvas() override {
    cairo_destroy(cr_);
    cairo_surface_destroy(surface_);
  }
  bool write(const std::string& path, std::string* error) {
    cairo_surface_flush(surface_);
    const cairo_status_t st = cairo_surface_write_to_png(surface_, path.c_str());
    if (st != CAIRO_STATUS_SUCCESS) {
      *error = "cannot write " + path + ": " + cairo_status_to_string(st);
      return false;
    }
    return true;
  }
  void path(const std::vector<Point2>& pts, const Style& style, bool closed) override {
    if (pts.empty()) return;
    cairo_new_path(cr_);
    cairo_move_to(cr_, pts[0].x, pts[0].y);
    for (size_t i = 1; i < pts.size(); ++i) cairo_line_to(cr_, pts[i].x, pts[i].y);
    if (closed) cairo_close_path(cr_);
    paint(style);
  }
  void circle(const Point2& c, double r, const Style& style) override {
    cairo_new_path(cr_);
    cairo_arc(cr_, c.x, c.y, r, 0, 2 * kPi);
    paint(style);
  }
  void text(const Point2& p, const std::string& s, double size, const char* color, bool bold,
            Anchor anchor) override {
    cairo_select_font_face(cr_, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL,
                           bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr_, size);
    cairo_text_extents_t ext;
    cairo_text_extents(cr_, s.c_str(), &ext);
    double x = p.x;
    if (anchor == Anchor::kMiddle) x -= ext.x_advance / 2;
    if (anchor == Anchor::kEnd) x -= ext.x_advance;
    const Rgb c = hex(color);
    cairo_set_source_rgb(cr_, c.r, c.g, c.b);
    cairo_move_to(cr_, x, p.y);
    cairo_show_text(cr_, s.c_str());
  }

 private:
  void paint(const Style& style) {
    if (style.fill) {
      const Rgb f = hex(style.fill);
      cairo_set_source_rgb(cr_, f.r, f.g, f.b);
      cairo_fill_preserve(cr_);
    }
    const Rgb s = hex(style.stroke);
    cairo_set_source_rgb(cr_, s.r, s.g, s.b);
    cairo_set_line_width(cr_, style.width);
    if (style.dashed) {
      const double dashes[] = {3 * style.width + 4, 2 * style.width + 4};
      cairo_set_dash(cr_, dashes, 2, 0);
    } else {
      cairo_set_dash(cr_, nullptr, 0, 0);
    }
    cairo_stroke(cr_);
  }
  cairo_surface_t* surface_;
  cairo_t* cr_;
};

// Icon colours by feature class (the paper's four classes).
const char* classColour(FeatureClass c) {
  switch (c) {
    case FeatureClass::kShape: return "#7b5ea7";
    case FeatureClass::kColor: return "#2e8b57";
    case FeatureClass::kSymbol: return "#d2691e";
    case FeatureClass::kTexture: return "#8a8a8a";
  }
  return "#555555";
}

class Painter {
 public:
  Painter(const Sketch& sketch, const Lexicon& lexicon, const SketchRenderOptions& options)
      : sk_(sketch), lex_(lexicon) {
    double x0 = sketch.robot.x, x1 = x0, y0 = sketch.robot.y, y1 = y0;
    const auto grow = [&](const Point2& p) {
      x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
    };
    for (const SketchMove& m : sketch.moves)
      for (const Point2& p : m.points) grow(p);
    for (const SketchLandmark& l : sketch.landmarks) grow(l.at);
    for (const SketchJunction& j : sketch.junctions) grow(j.at);
    for (const SketchNotify& n : sketch.notifies) grow(n.from);
    if (sketch.stop && sketch.stop->at) grow(*sketch.stop->at);
    const double span_x = std::max(x1 - x0, 1.0), span_y = std::max(y1 - y0, 1.0);
    width = options.width;
    const double inner = width - 2 * options.margin;
    scale_ = inner / std::max(span_x, span_y * 0.75);
    height = static_cast<int>(std::ceil(span_y * scale_ + 2 * options.margin + 30));
    height = std::max(height, 200);
    ox_ = options.margin + (inner - span_x * scale_) / 2 - x0 * scale_;
    oy_ = options.margin + 30 + y1 * scale_;  // 30: the title
    unit_ = std::clamp(width / 80.0, 6.0, 30.0);
  }

  int width = 0, height = 0;

  void draw(Canvas& c) {
    if (!sk_.title.empty()) c.text({14, 26}, sk_.title, unit_ * 1.5, "#222222", true, Anchor::kStart);
    // Dashed notify lines under everything else.
    for (const SketchNotify& n : sk_.notifies) {
      const SketchLandmark* lm = landmark(n.landmark);
      if (!lm) continue;
      c.group("notify", " data-landmark=\"" + xmlEscape(n.landmark) + "\"");
      c.path({map(n.from), map(lm->at)}, Style{"#3060c0", nullptr, unit_ * 0.25, true}, false);
      c.circle(map(n.from), unit_ * 0.35, Style{"#3060c0", "#3060c0", 1, false});
      c.endGroup();
    }
    const Point2 target = sk_.moves.empty() ? sk_.robot : sk_.moves.back().points.back();
    // The path: solid straight lines as drawn.
    std::vector<Point2> path{map(sk_.robot)};
    for (const SketchMove& m : sk_.moves)
      for (size_t k = 1; k < m.points.size(); ++k) path.push_back(map(m.points[k]));
    c.group("moves", "");
    c.path(path, Style{"#111111", nullptr, unit_ * 0.6, false}, false);
    c.endGroup();
    for (const SketchJunction& j : sk_.junctions) junction(c, map(j.at));
    for (const SketchNotify& n : sk_.notifies) {
      const SketchLandmark* lm = landmark(n.landmark);
      if (lm && lm->entry >= 0 && lex_.landmarks()[static_cast<size_t>(lm->entry)].name == "CrossRoads")
        junction(c, map(n.from));
    }
    for (const SketchLandmark& lm : sk_.landmarks) icon(c, lm);
    robot(c);
    if (!sk_.moves.empty()) flag(c, map(target));
    if (sk_.stop) {
      // The stop's dashed lines to its landmarks (a group of their own: an SVG reader takes the
      // target from the flag, the landmarks from these lines).
      c.group("stop", "");
      c.circle(map(target), unit_ * 0.6, Style{"#c03030", "#c03030", 1, false});
      for (const std::string& id : sk_.stop->landmarks) {
        const SketchLandmark* lm = landmark(id);
        if (lm) c.path({map(target), map(lm->at)}, Style{"#c03030", nullptr, unit_ * 0.25, true}, false);
      }
      c.endGroup();
    }
  }

 private:
  Point2 map(const Point2& p) const { return {ox_ + p.x * scale_, oy_ - p.y * scale_}; }

  const SketchLandmark* landmark(const std::string& id) const {
    for (const SketchLandmark& lm : sk_.landmarks)
      if (lm.id == id) return &lm;
    return nullptr;
  }

  void junction(Canvas& c, const Point2& p) {
    const double r = unit_ * 0.9;
    c.group("junction", "");
    c.path({{p.x - r, p.y - r}, {p.x + r, p.y - r}, {p.x + r, p.y + r}, {p.x - r, p.y + r}},
           Style{"#444444", "#f2d64b", unit_ * 0.15, false}, true);
    c.path({{p.x - r, p.y}, {p.x + r, p.y}}, Style{"#444444", nullptr, unit_ * 0.15, false}, false);
    c.path({{p.x, p.y - r}, {p.x, p.y + r}}, Style{"#444444", nullptr, unit_ * 0.15, false}, false);
    c.endGroup();
  }

  void icon(Canvas& c, const SketchLandmark& lm) {
    const Point2 p = map(lm.at);
    const double r = unit_ * 1.4;
    const bool known = lm.entry >= 0;
    const FeatureClass fc = known ? lex_.landmarks()[static_cast<size_t>(lm.entry)].feature_class : FeatureClass::kShape;
    const char* colour = known ? classColour(fc) : "#cc0000";
    const Style outline{"#222222", colour, unit_ * 0.15, false};
    c.group("landmark", " data-id=\"" + xmlEscape(lm.id) + "\" data-name=\"" + xmlEscape(lm.name) + "\"");
    switch (fc) {
      case FeatureClass::kShape:  // a building with a roof (town hall, station)
        c.path({{p.x - r, p.y + r}, {p.x - r, p.y - r * 0.2}, {p.x, p.y - r}, {p.x + r, p.y - r * 0.2},
                {p.x + r, p.y + r}},
               outline, true);
        break;
      case FeatureClass::kSymbol: {  // a logo board with the initial
        c.path({{p.x - r, p.y - r}, {p.x + r, p.y - r}, {p.x + r, p.y + r}, {p.x - r, p.y + r}}, outline, true);
        const std::string initial = lm.name.empty() ? "?" : std::string(1, lm.name[0]);
        c.text({p.x, p.y + r * 0.45}, initial, r * 1.2, "#ffffff", true, Anchor::kMiddle);
        break;
      }
      case FeatureClass::kColor:  // a coloured patch
        c.circle(p, r, outline);
        break;
      case FeatureClass::kTexture: {  // a textured facade
        c.path({{p.x - r, p.y - r}, {p.x + r, p.y - r}, {p.x + r, p.y + r}, {p.x - r, p.y + r}}, outline, true);
        for (double k = -0.5; k <= 0.51; k += 0.5)
          c.path({{p.x - r, p.y + k * r}, {p.x + r, p.y + k * r}}, Style{"#ffffff", nullptr, unit_ * 0.12, false}, false);
        break;
      }
    }
    c.text({p.x, p.y + r + unit_ * 1.4}, lm.name, unit_ * 1.1, "#111111", false, Anchor::kMiddle);
    c.endGroup();
  }

  void robot(Canvas& c) {
    const Point2 p = map(sk_.robot);
    const double r = unit_ * 1.5;
    const double h = -sk_.heading * kPi / 180;  // screen y points down
    const auto at = [&](double angle, double radius) {
      return Point2{p.x + radius * std::cos(h + angle), p.y + radius * std::sin(h + angle)};
    };
    c.group("robot", " data-heading=\"" + fmt(sk_.heading) + "\"");
    c.circle(p, r, Style{"#111111", "#ffffff", unit_ * 0.2, false});
    c.path({at(0, r * 0.9), at(2.4, r * 0.7), at(-2.4, r * 0.7)}, Style{"#111111", "#111111", 1, false}, true);
    c.text({p.x, p.y + r + unit_ * 1.4}, "robot", unit_ * 1.1, "#111111", true, Anchor::kMiddle);
    c.endGroup();
  }

  void flag(Canvas& c, const Point2& p) {
    const double r = unit_ * 1.6;
    c.group("target", "");
    c.circle(p, unit_ * 0.6, Style{"#c03030", "#c03030", 1, false});
    c.path({p, {p.x, p.y - 2 * r}}, Style{"#c03030", nullptr, unit_ * 0.25, false}, false);
    c.path({{p.x, p.y - 2 * r}, {p.x + r * 1.2, p.y - 1.6 * r}, {p.x, p.y - 1.2 * r}},
           Style{"#c03030", "#c03030", 1, false}, true);
    c.text({p.x + r * 1.4, p.y - 1.2 * r}, "target", unit_ * 1.1, "#c03030", true, Anchor::kStart);
    c.endGroup();
  }

  const Sketch& sk_;
  const Lexicon& lex_;
  double scale_ = 1, ox_ = 0, oy_ = 0, unit_ = 10;
};

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

std::string sketchToSvg(const Sketch& sketch, const Lexicon& lexicon, const SketchRenderOptions& options) {
  Painter painter(sketch, lexicon, options);
  SvgCanvas canvas(painter.width, painter.height, sketch.title);
  painter.draw(canvas);
  return canvas.finish();
}

bool renderSketch(const Sketch& sketch, const Lexicon& lexicon, const std::string& path,
                  const SketchRenderOptions& options, std::string* error) {
  if (endsWith(path, ".png")) {
    Painter painter(sketch, lexicon, options);
    CairoCanvas canvas(painter.width, painter.height);
    painter.draw(canvas);
    return canvas.write(path, error);
  }
  std::ofstream out(path, std::ios::binary);
  out << sketchToSvg(sketch, lexicon, options);
  if (!out) {
    *error = "cannot write " + path;
    return false;
  }
  return true;
}

}  // namespace ril_interpreter
