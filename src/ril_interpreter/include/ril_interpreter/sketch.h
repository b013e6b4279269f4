// The paper's graphical route description: a sketch of places and paths (move, notify and
// stop actions) read into RIL, and through the Interpreter into the symbolic script.
// ROS-free. The format, its elements, the tolerances and the diagnostics: docs/ril.md,
// "Sketches".
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ril_interpreter/interpreter.h"
#include "ril_interpreter/lexicon.h"
#include "ril_interpreter/route.h"
#include "ril_interpreter/types.h"

namespace ril_interpreter {

// Drawing coordinates: x to the right, y up the page, any unit (the sketch page uses pixels).
struct Point2 {
  double x = 0;
  double y = 0;
};

// How loosely a sketch may be drawn. Angles in degrees.
struct SketchTolerances {
  double snap = 0;              // distance (drawing units) within which points meet; 0: auto
  double snap_fraction = 0.03;  // auto snap: this fraction of the sketch's diagonal
  double straight = 20;         // a change of direction up to this is no turn
  double right_angle = 30;      // 90 +- this is a LEFT or RIGHT turn
  double backward = 30;         // 180 - this .. 180 is a turn BACKWARD
  double bend = 0.12;           // a straight line may stray this fraction of its length
  double side = 30;             // a landmark within this of ahead / behind is on no side
};

struct SketchLandmark {
  std::string id;
  size_t index = 0;  // position in its JSON list, for diagnostics
  std::string name;  // as written
  int entry = -1;    // index into Lexicon::landmarks(), -1: not in the lexicon
  Point2 at;
};

// A move: solid straight lines; a turn is a line in a new direction.
struct SketchMove {
  std::string id;
  size_t index = 0;  // position in its JSON list, for diagnostics
  std::vector<Point2> points;
};

// A junction (crossroads) drawn on the path.
struct SketchJunction {
  std::string id;
  size_t index = 0;  // position in its JSON list, for diagnostics
  Point2 at;
};

enum class NotifyKind : uint8_t { kAuto, kPass, kBe };

// A notify: a dashed line from a point of the path to a landmark.
struct SketchNotify {
  std::string id;
  size_t index = 0;  // position in its JSON list, for diagnostics
  Point2 from;           // on the path
  std::string landmark;  // id of a SketchLandmark
  NotifyKind kind = NotifyKind::kAuto;
};

// The stop: the target with respect to one or more landmarks.
struct SketchStop {
  std::string id;
  std::optional<Point2> at;  // default: the end of the path
  std::vector<std::string> landmarks;
};

struct Sketch {
  int version = 1;
  std::string title;
  Point2 robot;          // the robot's image: the origin of the route
  double heading = 90;   // the robot's view at the start, degrees from +x (90: up the page)
  std::vector<SketchLandmark> landmarks;
  std::vector<SketchMove> moves;
  std::vector<SketchJunction> junctions;
  std::vector<SketchNotify> notifies;
  std::optional<SketchStop> stop;
  SketchTolerances tolerances;
};

// A finding about a sketch. `element` names it: "notifies[2] \"lidl\"", "moves[0]",
// "" for the sketch as a whole; JSON syntax errors carry the line and column instead.
struct SketchDiagnostic {
  Severity severity = Severity::kError;
  std::string element;
  std::string message;
  std::string expected;
  SourcePos pos;  // JSON syntax errors only
};

constexpr size_t kMaxSketchBytes = 1 << 20;
constexpr size_t kMaxSketchElements = 2000;  // per list, and points per move

// JSON text -> typed sketch, checked once (types, references, lexicon names). nullopt when
// the text is no sketch at all (syntax error, not an object, wrong version); otherwise the
// elements that could not be taken are left out, each with an error.
std::optional<Sketch> parseSketch(std::string_view json, const Lexicon& lexicon,
                                  std::vector<SketchDiagnostic>& out);

// An SVG drawing of the same meaning (docs/ril.md, "Sketches in SVG"): solid lines are moves,
// dashed lines notifies, elements of class robot, landmark, junction, stop the rest; the SVG
// is read into the JSON form and checked as parseSketch does.
std::optional<Sketch> parseSketchSvg(std::string_view svg, const Lexicon& lexicon,
                                     std::vector<SketchDiagnostic>& out);

// JSON or SVG, told by the first character ('<': SVG).
std::optional<Sketch> parseSketchText(std::string_view text, const Lexicon& lexicon,
                                      std::vector<SketchDiagnostic>& out);

// The lexicon landmark a sketch names (canonical name or synonym, case-insensitive, after an
// article); -1 if none.
int findSketchLandmark(const Lexicon& lexicon, const std::string& name);

// The canonical JSON of a sketch (what parseSketch reads back to the same sketch).
std::string sketchToJson(const Sketch& sketch);

// What the map reasoning found: one RIL instruction per line of `ril`, and for each line the
// sketch elements it was read from.
struct SketchReading {
  std::string ril;
  std::vector<std::string> sources;  // sources[i]: elements of line i + 1 of ril
  std::vector<SketchDiagnostic> diagnostics;
  double snap = 0;  // the snapping distance used (drawing units)
  bool readable = false;  // no error: the RIL says all that the sketch says
};

// Map reasoning of the paper: start -> $START, moves -> $GO / $TURN, junctions -> counts and
// $BE(AT, CrossRoads), notifies -> $PASS / $BE, stop -> $STOP.
SketchReading readSketch(const Sketch& sketch, const Lexicon& lexicon);

struct SketchConversion {
  std::optional<Sketch> sketch;
  SketchReading reading;  // diagnostics: parsing and reasoning
  SymbolicRoute route;    // the interpreter's reading of reading.ril
  bool ok() const { return sketch && reading.readable && route.executable; }
};

// parseSketchText + readSketch + Interpreter::interpret (as RIL). The route refers to the
// interpreter's lexicon.
SketchConversion convertSketch(std::string_view json, const Interpreter& interpreter);

// "source: element: severity: message (expected: ...)", or "source:line:column: ..." for JSON
// syntax errors.
std::string formatSketchDiagnostic(const SketchDiagnostic& d, const std::string& source);

// Geometry helpers shared with the renderer.
double sketchDiagonal(const Sketch& sketch);
double snapDistance(const Sketch& sketch);

}  // namespace ril_interpreter
