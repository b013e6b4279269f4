// The sketch front end: the paper's graphical route description read into RIL and the script.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <random>

#include "ril_interpreter/sketch.h"
#include "ril_interpreter/sketch_render.h"
#include "test_util.h"

namespace ril_interpreter {
namespace {

using nlohmann::json;

const std::string kSketches = RIL_SKETCH_DIR;
const std::string kGolden = RIL_GOLDEN_DIR;

json loadJson(const std::string& path) { return json::parse(readFile(path)); }

SketchConversion convert(const std::string& text) { return convertSketch(text, shippedInterpreter()); }
SketchConversion convert(const json& doc) { return convert(doc.dump()); }

std::string fig4(const SketchConversion& c) { return formatFig4(c.route, shippedInterpreter().lexicon()); }

// The diagnostics of a conversion as one text, for failure messages.
std::string listed(const SketchConversion& c) {
  std::string s;
  for (const SketchDiagnostic& d : c.reading.diagnostics) s += formatSketchDiagnostic(d, "sketch") + "\n";
  return s;
}

const SketchDiagnostic* find(const SketchConversion& c, const std::string& element, const std::string& words,
                             Severity severity) {
  for (const SketchDiagnostic& d : c.reading.diagnostics)
    if (d.element == element && d.message.find(words) != std::string::npos && d.severity == severity) return &d;
  return nullptr;
}

#define EXPECT_DIAGNOSTIC(conversion, element, words, severity)                                     \
  EXPECT_NE(find(conversion, element, words, severity), nullptr)                                  \
      << "no " << toString(severity) << " on '" << (element) << "' containing '" << (words)      \
      << "' among:\n"                                                                              \
      << listed(conversion)

const json& fig2() {
  static const json doc = loadJson(kSketches + "/fig2_townhall_to_railway.json");
  return doc;
}
const json& experiment1() {
  static const json doc = loadJson(kSketches + "/experiment1_station_to_mcdonalds.json");
  return doc;
}

// A minimal readable sketch: start at the town hall, go up, turn, stop at the Lidl.
json small() {
  return json::parse(R"({
    "sketch": 1,
    "landmarks": [{"id": "th", "name": "TownHall", "at": [-30, 10]},
                  {"id": "lidl", "name": "Lidl", "at": [130, 130]}],
    "moves": [{"id": "up", "points": [[0, 0], [0, 100]]},
              {"id": "right", "points": [[0, 100], [130, 100]]}],
    "notifies": [{"id": "n1", "from": [0, 0], "landmark": "th"}],
    "stop": {"landmarks": ["lidl"]}
  })");
}

int errors(const SketchConversion& c) {
  int n = 0;
  for (const SketchDiagnostic& d : c.reading.diagnostics) n += d.severity == Severity::kError;
  return n;
}

TEST(Sketch, Fig2SketchGivesFig4) {
  const SketchConversion c = convert(fig2());
  EXPECT_TRUE(c.ok()) << listed(c);
  EXPECT_TRUE(c.reading.diagnostics.empty()) << listed(c);
  EXPECT_EQ(c.reading.ril, readFile(kGolden + "/fig2_townhall_to_railway.ril"));
  EXPECT_EQ(fig4(c), readFile(kGolden + "/fig4_townhall_to_railway.sym"));
  ASSERT_EQ(c.reading.sources.size(), 18u);
  EXPECT_EQ(c.reading.sources[0], "notifies[0] \"start\"");
  EXPECT_EQ(c.reading.sources[1], "moves[0] \"m1\", notifies[1] \"first-crossroads\"");
  EXPECT_EQ(c.reading.sources[4], "notifies[2] \"karstadt\"");
  EXPECT_EQ(c.reading.sources[17], "stop");
}

TEST(Sketch, ExperimentOneSketchGivesItsRilScript) {
  const SketchConversion c = convert(experiment1());
  EXPECT_TRUE(c.ok()) << listed(c);
  EXPECT_TRUE(c.reading.diagnostics.empty()) << listed(c);
  const std::string ril = readFile(kSketches + "/experiment1_station_to_mcdonalds.ril");
  EXPECT_EQ(c.reading.ril, ril);
  EXPECT_EQ(fig4(c), script(ril));
  EXPECT_EQ(fig4(c), script(readFile(kSketches + "/experiment1_station_to_mcdonalds.en")));
}

TEST(Sketch, CanonicalJsonReadsBackToTheSameRoute) {
  std::vector<SketchDiagnostic> diagnostics;
  const std::optional<Sketch> sketch = parseSketch(fig2().dump(), shippedInterpreter().lexicon(), diagnostics);
  ASSERT_TRUE(sketch);
  const std::string again = sketchToJson(*sketch);
  EXPECT_EQ(convert(again).reading.ril, convert(fig2()).reading.ril);
  EXPECT_EQ(sketchToJson(*parseSketch(again, shippedInterpreter().lexicon(), diagnostics)), again);
}

// ---- loose drawing

// Rotates the part of every move after `corner` (a path vertex) by `degrees` around it.
json bendTurn(json doc, const Point2& corner, double degrees) {
  const double a = degrees * 3.14159265358979 / 180;
  const auto rotate = [&](json& p) {
    const double x = p[0].get<double>() - corner.x, y = p[1].get<double>() - corner.y;
    p = json::array({corner.x + x * std::cos(a) - y * std::sin(a), corner.y + x * std::sin(a) + y * std::cos(a)});
  };
  bool after = false;
  for (json& move : doc["moves"]) {
    for (json& p : move["points"]) {
      if (after) rotate(p);
      if (std::hypot(p[0].get<double>() - corner.x, p[1].get<double>() - corner.y) < 1e-9) after = true;
    }
  }
  for (json& l : doc["landmarks"]) {
    if (l["at"][0].get<double>() > corner.x + 1e-9) rotate(l["at"]);
  }
  for (json& n : doc["notifies"])
    if (n["from"][0].get<double>() > corner.x + 1e-9) rotate(n["from"]);
  for (json& j : doc["junctions"])
    if (j["at"][0].get<double>() > corner.x + 1e-9) rotate(j["at"]);
  if (doc["stop"].contains("at")) rotate(doc["stop"]["at"]);
  return doc;
}

TEST(Sketch, NearRightAnglesSnapToTurns) {
  // Fig. 2's first turn drawn 25 degrees off the right angle either way still reads RIGHT.
  for (double off : {-25.0, -10.0, 10.0, 25.0}) {
    const SketchConversion c = convert(bendTurn(fig2(), {0, 130}, off));
    EXPECT_EQ(fig4(c), readFile(kGolden + "/fig4_townhall_to_railway.sym")) << off << "\n" << listed(c);
    EXPECT_TRUE(c.ok()) << off;
  }
}

TEST(Sketch, TurnsBeyondTheToleranceAreDiagnosed) {
  // 45 degrees off: the corner at (0, 130) turns 45 degrees; 90 + 35 = 125 also fails.
  for (double off : {45.0, -35.0}) {
    const SketchConversion c = convert(bendTurn(fig2(), {0, 130}, off));
    EXPECT_FALSE(c.reading.readable) << off;
    EXPECT_DIAGNOSTIC(c, "moves[0] \"m1\" -> moves[1] \"m2\"", "no turn read", Severity::kError);
  }
  // With a wider tolerance the 125-degree corner is a right turn again.
  json wide = bendTurn(fig2(), {0, 130}, -35);
  wide["tolerances"] = {{"right_angle", 40}};
  EXPECT_TRUE(convert(wide).ok()) << listed(convert(wide));
}

TEST(Sketch, SlightlyBentLinesAreStraight) {
  json doc = fig2();
  // m2 drawn freehand: a wobble of 6 % of its length and a 10-degree kink.
  doc["moves"][1]["points"] = json::parse("[[0, 130], [100, 140], [200, 152], [300, 138], [390, 130]]");
  doc["moves"][0]["points"] = json::parse("[[0, 0], [8, 60], [3, 131]]");
  const SketchConversion c = convert(doc);
  EXPECT_TRUE(c.ok()) << listed(c);
  EXPECT_EQ(fig4(c), readFile(kGolden + "/fig4_townhall_to_railway.sym")) << listed(c);
}

TEST(Sketch, BentLinesAreDiagnosed) {
  json doc = fig2();
  // Gentle kinks (each under the straight tolerance) that add up to a curve.
  doc["moves"][1]["points"] = json::parse("[[0, 130], [100, 165], [200, 180], [300, 165], [390, 130]]");
  const SketchConversion c = convert(doc);
  EXPECT_FALSE(c.reading.readable);
  EXPECT_DIAGNOSTIC(c, "moves[1] \"m2\"", "is bent", Severity::kError);
}

TEST(Sketch, ShortPiecesJoinTheCorner) {
  json doc = fig2();
  // A hook of 4 units at the corner, well under the snapping distance.
  doc["moves"][0]["points"] = json::parse("[[0, 0], [0, 128], [-3, 131], [0, 130]]");
  const SketchConversion c = convert(doc);
  EXPECT_TRUE(c.ok()) << listed(c);
  EXPECT_EQ(fig4(c), readFile(kGolden + "/fig4_townhall_to_railway.sym"));
}

TEST(Sketch, SnappingDistanceIsAFractionOfTheDiagonalOrGiven) {
  SketchConversion c = convert(fig2());
  EXPECT_NEAR(c.reading.snap, 0.03 * std::hypot(450 + 60, 190), 1e-6);
  json doc = fig2();
  doc["tolerances"] = {{"snap", 2}};
  doc["junctions"][0]["at"] = json::array({130, 135});  // 5 off the path
  c = convert(doc);
  EXPECT_EQ(c.reading.snap, 2);
  EXPECT_DIAGNOSTIC(c, "junctions[0] \"j2\"", "away from the path", Severity::kError);
}

// ---- map reasoning

std::string rilOf(const json& doc) {
  const SketchConversion c = convert(doc);
  EXPECT_TRUE(c.route.executable) << listed(c);
  return c.reading.ril;
}

TEST(Sketch, JunctionsPassedWithNothingToNoteGiveACount) {
  json doc = small();
  doc["moves"] = json::parse(R"([{"points": [[0, 0], [0, 300]]}, {"points": [[0, 300], [130, 300]]}])");
  doc["junctions"] = json::parse(R"([{"at": [0, 100]}, {"at": [0, 200]}, {"at": [0, 300]}])");
  doc["landmarks"][1]["at"] = json::array({130, 330});
  EXPECT_EQ(rilOf(doc), "$START(LEFT, TownHall)\n$GO(3, RIGHT)\n$GO(FORWARD)\n$STOP(LEFT, Lidl)\n");
  // A landmark seen on the way breaks the count: the walk is told junction by junction.
  doc["landmarks"].push_back(json{{"id", "house"}, {"name", "house"}, {"at", {-40, 150}}});
  doc["notifies"].push_back(json{{"from", {0, 150}}, {"landmark", "house"}});
  EXPECT_EQ(rilOf(doc),
            "$START(LEFT, TownHall)\n$GO(FORWARD, CrossRoads)\n$GO(FORWARD)\n$PASS(Building, LEFT)\n"
            "$BE(AT, CrossRoads)\n$GO(FORWARD)\n$BE(AT, CrossRoads)\n$TURN(RIGHT)\n$GO(FORWARD)\n"
            "$STOP(LEFT, Lidl)\n");
}

TEST(Sketch, TurnsWithoutJunctionsAndTheRobotsOwnView) {
  json doc = small();
  EXPECT_EQ(rilOf(doc), "$START(LEFT, TownHall)\n$GO(FORWARD)\n$TURN(RIGHT)\n$GO(FORWARD)\n$STOP(LEFT, Lidl)\n");
  // The robot looking to the right (heading 0): the first move up the page is a left turn,
  // and the town hall at (-30, 10) is behind it.
  doc["robot"] = {{"heading", 0}};
  const SketchConversion c = convert(doc);
  EXPECT_EQ(c.reading.ril, "$START(NEAR, TownHall)\n$TURN(LEFT)\n$GO(FORWARD)\n$TURN(RIGHT)\n$GO(FORWARD)\n$STOP(LEFT, Lidl)\n");
  EXPECT_DIAGNOSTIC(c, "notifies[0] \"n1\"", "behind the robot", Severity::kWarning);
  // A U-turn.
  doc = small();
  doc["moves"][1]["points"] = json::parse("[[0, 100], [3, 20]]");
  doc["landmarks"][1]["at"] = json::array({-30, 20});
  EXPECT_EQ(rilOf(doc), "$START(LEFT, TownHall)\n$GO(FORWARD)\n$TURN(BACKWARD)\n$GO(FORWARD)\n$STOP(RIGHT, Lidl)\n");
}

TEST(Sketch, PositionsAtPlacesAndAlongTheWay) {
  json doc = small();
  doc["landmarks"].push_back(json{{"id", "kar"}, {"name", "the Karstadt store"}, {"at", {40, 60}}});
  doc["landmarks"].push_back(json{{"id", "bk"}, {"name", "burger king"}, {"at", {-40, 100}}});
  // At the corner (a place): a position; along the way with kind "be": a position too.
  doc["notifies"].push_back(json{{"from", {0, 100}}, {"landmark", "bk"}});
  doc["notifies"].push_back(json{{"from", {0, 60}}, {"landmark", "kar"}, {"kind", "be"}});
  EXPECT_EQ(rilOf(doc),
            "$START(LEFT, TownHall)\n$GO(FORWARD)\n$BE(RIGHT, KarStadt)\n$BE(LEFT, BurgerKing)\n"
            "$TURN(RIGHT)\n$GO(FORWARD)\n$STOP(LEFT, Lidl)\n");
  // kind "pass" at the corner is a pass; a landmark drawn on the path is passed near it.
  doc["notifies"][1]["kind"] = "pass";
  doc["notifies"][2] = {{"from", {0, 60}}, {"landmark", "kar"}};
  doc["landmarks"][2]["at"] = json::array({1, 61});
  EXPECT_EQ(rilOf(doc),
            "$START(LEFT, TownHall)\n$GO(FORWARD)\n$PASS(KarStadt)\n$PASS(BurgerKing, LEFT)\n"
            "$TURN(RIGHT)\n$GO(FORWARD)\n$STOP(LEFT, Lidl)\n");
}

TEST(Sketch, StopBetweenInFrontAndWithMoreLandmarks) {
  json doc = small();
  doc["landmarks"].push_back(json{{"id", "kar"}, {"name", "KarStadt"}, {"at", {130, 70}}});
  doc["stop"]["landmarks"].push_back("kar");
  EXPECT_EQ(rilOf(doc), "$START(LEFT, TownHall)\n$GO(FORWARD)\n$TURN(RIGHT)\n$GO(FORWARD)\n$STOP(BETWEEN, Lidl, AND, KarStadt)\n");
  doc["landmarks"][2]["at"] = json::array({200, 100});  // ahead: the robot is in front of it
  EXPECT_EQ(rilOf(doc), "$START(LEFT, TownHall)\n$GO(FORWARD)\n$TURN(RIGHT)\n$GO(FORWARD)\n$BE(FRONT, KarStadt)\n$STOP(LEFT, Lidl)\n");
  doc["stop"]["landmarks"] = json::array({"kar"});
  doc["notifies"].push_back(json{{"from", {130, 100}}, {"landmark", "lidl"}});
  EXPECT_EQ(rilOf(doc), "$START(LEFT, TownHall)\n$GO(FORWARD)\n$TURN(RIGHT)\n$GO(FORWARD)\n$BE(LEFT, Lidl)\n$STOP(FRONT, KarStadt)\n");
}

TEST(Sketch, TheStartCanBeAtACrossroads) {
  json doc = small();
  doc["junctions"] = json::parse(R"([{"at": [0, 0]}, {"at": [0, 100]}])");
  EXPECT_EQ(rilOf(doc),
            "$START(LEFT, TownHall)\n$BE(AT, CrossRoads)\n$GO(FORWARD, CrossRoads)\n$TURN(RIGHT)\n$GO(FORWARD)\n$STOP(LEFT, Lidl)\n");
}

// ---- diagnostics: every one names its element

TEST(SketchDiagnostics, NotASketch) {
  SketchConversion c = convert(std::string("{\n  \"sketch\": 1,\n  \"moves\": [}\n"));
  ASSERT_EQ(c.reading.diagnostics.size(), 1u);
  EXPECT_FALSE(c.sketch);
  EXPECT_NE(c.reading.diagnostics[0].message.find("not JSON"), std::string::npos);
  EXPECT_EQ(c.reading.diagnostics[0].pos.line, 3u);
  EXPECT_EQ(c.reading.diagnostics[0].pos.column, 13u);
  EXPECT_EQ(formatSketchDiagnostic(c.reading.diagnostics[0], "s.json").rfind("s.json:3:13: error: not JSON", 0), 0u);

  c = convert(std::string("[1, 2]"));
  EXPECT_DIAGNOSTIC(c, "", "the sketch is a JSON array", Severity::kError);
  c = convert(std::string("{\"moves\": []}"));
  EXPECT_DIAGNOSTIC(c, "sketch", "no format version", Severity::kError);
  c = convert(std::string("{\"sketch\": 2}"));
  EXPECT_DIAGNOSTIC(c, "sketch", "format version 2", Severity::kError);
  EXPECT_FALSE(c.ok());
  c = convert(std::string("{\"sketch\": 1, \"robot\": {\"at\": [1e999, 0]}}"));  // found by fuzzing
  EXPECT_DIAGNOSTIC(c, "", "not JSON", Severity::kError);
  c = convert(std::string(kMaxSketchBytes + 1, ' '));
  EXPECT_DIAGNOSTIC(c, "", "bytes long", Severity::kError);
}

TEST(SketchDiagnostics, WrongKeysTypesAndLists) {
  json doc = small();
  doc["colour"] = "red";
  doc["title"] = 3;
  doc["junctions"] = "none";
  doc["moves"].push_back(7);
  doc["moves"][0]["speed"] = 2;
  doc["robot"] = {{"at", "here"}, {"heading", "north"}};
  doc["tolerances"] = {{"straight", 80}, {"bend", -1}, {"fuzz", 1}};
  const SketchConversion c = convert(doc);
  EXPECT_DIAGNOSTIC(c, "colour", "unknown key \"colour\"", Severity::kWarning);
  EXPECT_DIAGNOSTIC(c, "title", "is not a string", Severity::kWarning);
  EXPECT_DIAGNOSTIC(c, "junctions", "is a JSON string", Severity::kError);
  EXPECT_DIAGNOSTIC(c, "moves[2]", "is a JSON number", Severity::kError);
  EXPECT_DIAGNOSTIC(c, "moves[0] \"up\"", "unknown key \"speed\"", Severity::kWarning);
  EXPECT_DIAGNOSTIC(c, "robot", "\"at\" is \"here\"", Severity::kError);
  EXPECT_DIAGNOSTIC(c, "robot", "\"heading\" is \"north\"", Severity::kError);
  EXPECT_DIAGNOSTIC(c, "tolerances.straight", "is 80", Severity::kError);
  EXPECT_DIAGNOSTIC(c, "tolerances.bend", "is -1", Severity::kError);
  EXPECT_DIAGNOSTIC(c, "tolerances", "unknown key \"fuzz\"", Severity::kWarning);
  // The rest is still read.
  EXPECT_EQ(c.reading.ril, rilOf(small()));
  json too_many = small();
  too_many["junctions"] = json::array();
  for (size_t i = 0; i <= kMaxSketchElements; ++i) too_many["junctions"].push_back(json{{"at", {0, 50}}});
  EXPECT_DIAGNOSTIC(convert(too_many), "junctions", "elements; the rest ignored", Severity::kError);
  json overlap = small();
  overlap["tolerances"] = {{"straight", 45}, {"right_angle", 45}};
  EXPECT_DIAGNOSTIC(convert(overlap), "tolerances", "overlaps", Severity::kError);
}

TEST(SketchDiagnostics, Landmarks) {
  json doc = small();
  doc["landmarks"].push_back(json{{"name", "Lidl"}, {"at", {1, 1}}});
  doc["landmarks"].push_back(json{{"id", "x"}, {"at", {1, 1}}});
  doc["landmarks"].push_back(json{{"id", "kiosk"}, {"name", "Kiosk"}, {"at", {1, 1}}});
  doc["landmarks"].push_back(json{{"id", "th"}, {"name", "Saturn"}, {"at", {1, 1}}});
  doc["landmarks"].push_back(json{{"id", "far"}, {"name", "Saturn"}, {"at", {1}}});
  doc["landmarks"].push_back(json{{"id", "alone"}, {"name", "Saturn store"}, {"at", {50, 50}}});
  doc["notifies"].push_back(json{{"from", {0, 50}}, {"landmark", "kiosk"}});
  const SketchConversion c = convert(doc);
  EXPECT_DIAGNOSTIC(c, "landmarks[2]", "has no id", Severity::kError);
  EXPECT_DIAGNOSTIC(c, "landmarks[3] \"x\"", "has no name", Severity::kError);
  const SketchDiagnostic* kiosk = find(c, "landmarks[4] \"kiosk\"", "\"Kiosk\" is not in the lexicon", Severity::kError);
  ASSERT_NE(kiosk, nullptr) << listed(c);
  EXPECT_NE(kiosk->expected.find("TownHall, KarStadt"), std::string::npos);
  EXPECT_DIAGNOSTIC(c, "landmarks[5] \"th\"", "used twice", Severity::kError);
  EXPECT_DIAGNOSTIC(c, "landmarks[6] \"far\"", "\"at\" is [1]", Severity::kError);
  EXPECT_DIAGNOSTIC(c, "landmarks[7] \"alone\"", "\"Saturn store\" is connected to nothing", Severity::kWarning);
  EXPECT_EQ(errors(c), 5) << listed(c);
  EXPECT_FALSE(c.ok());
  EXPECT_EQ(c.reading.ril, rilOf(small()));  // the unknown landmark's notify is left out
}

TEST(SketchDiagnostics, Moves) {
  json doc = small();
  doc["moves"][1]["points"] = json::parse("[[0, 100]]");
  SketchConversion c = convert(doc);
  EXPECT_DIAGNOSTIC(c, "moves[1] \"right\"", "has no line", Severity::kError);
  doc["moves"][1]["points"] = json::parse("[[0, 100], [\"a\", 1]]");
  c = convert(doc);
  EXPECT_DIAGNOSTIC(c, "moves[1] \"right\"", "point 1 is [\"a\",1]", Severity::kError);
  doc["moves"][1] = {{"id", "up"}, {"points", {{0, 100}, {130, 100}}}};
  c = convert(doc);
  EXPECT_DIAGNOSTIC(c, "moves[1] \"up\"", "used twice", Severity::kError);
  doc["moves"][1] = {{"id", "right"}, {"points", {{40, 100}, {130, 100}}}};
  c = convert(doc);
  EXPECT_DIAGNOSTIC(c, "moves[1] \"right\"", "40 away from the end of moves[0] \"up\"", Severity::kError);
  EXPECT_FALSE(c.reading.readable);
  EXPECT_EQ(c.reading.ril, rilOf(small()));  // joined to the path all the same
  doc["moves"][0]["points"] = json::parse("[[0, 40], [0, 100]]");
  c = convert(doc);
  EXPECT_DIAGNOSTIC(c, "moves[0] \"up\"", "away from the robot", Severity::kError);
  doc = small();
  doc["moves"].insert(doc["moves"].begin() + 1, json{{"id", "dot"}, {"points", json::parse("[[0, 100], [1, 101]]")}});
  c = convert(doc);
  EXPECT_DIAGNOSTIC(c, "moves[1] \"dot\"", "within the snapping distance", Severity::kWarning);
  EXPECT_EQ(c.reading.ril, rilOf(small()));
  doc["moves"] = json::array();
  c = convert(doc);
  EXPECT_DIAGNOSTIC(c, "moves", "the sketch has no move", Severity::kError);
  EXPECT_EQ(c.reading.ril, "");
  doc["moves"] = json::parse(R"([{"points": [[0, 0], [0.5, 0.5]]}])");
  doc["tolerances"] = {{"snap", 5}};
  c = convert(doc);
  EXPECT_DIAGNOSTIC(c, "moves", "the path has no length", Severity::kError);
}

TEST(SketchDiagnostics, UnclearFirstTurn) {
  json doc = small();
  doc["robot"] = {{"heading", 45}};  // the first move leaves at 45 degrees to the left
  const SketchConversion c = convert(doc);
  EXPECT_DIAGNOSTIC(c, "moves[0] \"up\"", "leaves the robot at 45 degrees to its left", Severity::kError);
}

TEST(SketchDiagnostics, Notifies) {
  json doc = small();
  doc["notifies"].push_back(json{{"id", "a"}, {"from", "path"}, {"landmark", "th"}});
  doc["notifies"].push_back(json{{"id", "b"}, {"from", {0, 50}}});
  doc["notifies"].push_back(json{{"id", "c"}, {"from", {0, 50}}, {"landmark", "nowhere"}});
  doc["notifies"].push_back(json{{"id", "d"}, {"from", {60, 50}}, {"landmark", "th"}});
  doc["notifies"].push_back(json{{"id", "e"}, {"from", {0, 50}}, {"landmark", {1}}});
  doc["notifies"].push_back(json{{"id", "f"}, {"from", {0, 50}}, {"landmark", "th"}, {"kind", "look"}});
  doc["notifies"].push_back(json{{"id", "a"}, {"from", {0, 50}}, {"landmark", "th"}});
  doc["landmarks"].push_back(json{{"id", "sat"}, {"name", "Saturn"}, {"at", {5, 90}}});
  doc["notifies"].push_back(json{{"from", {0, 50}}, {"landmark", "sat"}});  // ahead
  const SketchConversion c = convert(doc);
  EXPECT_DIAGNOSTIC(c, "notifies[1] \"a\"", "\"from\" is \"path\"", Severity::kError);
  EXPECT_DIAGNOSTIC(c, "notifies[2] \"b\"", "has no landmark", Severity::kError);
  EXPECT_DIAGNOSTIC(c, "notifies[3] \"c\"", "refers to landmark \"nowhere\"", Severity::kError);
  EXPECT_DIAGNOSTIC(c, "notifies[4] \"d\"", "50 away from the path", Severity::kError);
  EXPECT_DIAGNOSTIC(c, "notifies[5] \"e\"", "is not an id", Severity::kError);
  EXPECT_DIAGNOSTIC(c, "notifies[6] \"f\"", "kind \"look\" is unknown", Severity::kWarning);
  EXPECT_DIAGNOSTIC(c, "notifies[7] \"a\"", "used twice", Severity::kError);
  EXPECT_DIAGNOSTIC(c, "notifies[8]", "ahead of the robot, on neither side", Severity::kWarning);
  EXPECT_EQ(errors(c), 6) << listed(c);
  EXPECT_EQ(c.reading.ril,
            "$START(LEFT, TownHall)\n$GO(FORWARD)\n$PASS(TownHall, LEFT)\n$PASS(Saturn)\n$TURN(RIGHT)\n"
            "$GO(FORWARD)\n$STOP(LEFT, Lidl)\n");
}

TEST(SketchDiagnostics, StopAndStart) {
  json doc = small();
  doc["stop"]["at"] = json::array({60, 100});
  SketchConversion c = convert(doc);
  EXPECT_DIAGNOSTIC(c, "stop", "away from the end of the path (130, 100)", Severity::kError);
  doc["stop"] = {{"landmarks", json::array()}};
  c = convert(doc);
  EXPECT_DIAGNOSTIC(c, "stop", "names no landmark", Severity::kError);
  doc["stop"] = {{"landmark", "ghost"}};
  c = convert(doc);
  EXPECT_DIAGNOSTIC(c, "stop", "refers to landmark \"ghost\"", Severity::kError);
  doc["stop"] = {{"landmarks", "lidl"}};
  c = convert(doc);
  EXPECT_DIAGNOSTIC(c, "stop", "\"landmarks\" is not a list", Severity::kError);
  doc["stop"] = 5;
  c = convert(doc);
  EXPECT_DIAGNOSTIC(c, "stop", "is not an object", Severity::kError);
  doc.erase("stop");
  doc["notifies"].push_back(json{{"from", {130, 100}}, {"landmark", "lidl"}});
  c = convert(doc);
  EXPECT_DIAGNOSTIC(c, "stop", "the sketch has no stop", Severity::kWarning);
  EXPECT_TRUE(c.reading.readable);
  EXPECT_EQ(c.reading.ril, "$START(LEFT, TownHall)\n$GO(FORWARD)\n$TURN(RIGHT)\n$GO(FORWARD)\n$BE(LEFT, Lidl)\n");
  doc = small();
  doc["notifies"] = json::array();
  c = convert(doc);
  EXPECT_DIAGNOSTIC(c, "robot", "no landmark is connected to the robot", Severity::kWarning);
  EXPECT_DIAGNOSTIC(c, "landmarks[0] \"th\"", "connected to nothing", Severity::kWarning);
  EXPECT_TRUE(c.ok());
}

TEST(SketchDiagnostics, CrossroadsWithoutLexiconEntry) {
  const std::string yaml = readFile(RIL_DEFAULT_LEXICON);
  // The shipped lexicon without its CrossRoads entry.
  const size_t at = yaml.find("  - name: CrossRoads");
  ASSERT_NE(at, std::string::npos);
  const size_t next = yaml.find("  - name:", at + 5);
  const Interpreter interpreter(Lexicon::fromString(yaml.substr(0, at) + yaml.substr(next), "no-crossroads"));
  json doc = small();
  doc["junctions"] = json::parse(R"([{"id": "j", "at": [0, 100]}])");
  const SketchConversion c = convertSketch(doc.dump(), interpreter);
  EXPECT_NE(find(c, "junctions[0] \"j\"", "no CrossRoads", Severity::kError), nullptr) << listed(c);
}

TEST(SketchDiagnostics, MangledSketchesNeverBreakTheReader) {
  // Points moved, elements dropped and duplicated at random: always an answer, never a crash.
  std::mt19937 random(8);
  std::vector<SketchDiagnostic> diagnostics;
  for (int round = 0; round < 600; ++round) {
    json doc = round % 2 ? fig2() : experiment1();
    for (const char* list : {"landmarks", "moves", "junctions", "notifies"}) {
      json& arr = doc[list];
      for (size_t i = 0; i < arr.size(); ++i) {
        switch (random() % 8) {
          case 0: arr.erase(arr.begin() + static_cast<long>(i)); break;
          case 1: arr.push_back(arr[i]); break;
          case 2:
            for (const char* key : {"at", "from"})
              if (arr[i].contains(key))
                for (json& v : arr[i][key]) v = v.get<double>() + static_cast<double>(random() % 200) - 100;
            break;
          default: break;
        }
      }
    }
    for (json& m : doc["moves"])
      for (json& p : m["points"])
        if (random() % 5 == 0) p = json::array({static_cast<double>(random() % 500) - 250, static_cast<double>(random() % 500)});
    if (random() % 7 == 0) doc["robot"]["heading"] = static_cast<double>(random() % 360);
    const SketchConversion c = convert(doc);
    ASSERT_TRUE(c.sketch) << doc.dump();
    for (const SketchDiagnostic& d : c.reading.diagnostics) ASSERT_FALSE(d.message.empty());
    ASSERT_EQ(c.reading.sources.size(), static_cast<size_t>(std::count(c.reading.ril.begin(), c.reading.ril.end(), '\n')));
    if (c.reading.readable) {
      ASSERT_EQ(c.route.text, c.reading.ril);
    }
  }
}

// ---- SVG

TEST(SketchSvg, HandDrawnFig2GivesFig4) {
  const SketchConversion c = convert(readFile(kSketches + "/fig2_townhall_to_railway.svg"));
  EXPECT_TRUE(c.ok()) << listed(c);
  EXPECT_TRUE(c.reading.diagnostics.empty()) << listed(c);
  EXPECT_EQ(fig4(c), readFile(kGolden + "/fig4_townhall_to_railway.sym"));
  EXPECT_EQ(c.sketch->title, "Town hall - railway station (paper, Fig. 2), in SVG");
}

TEST(SketchSvg, RenderedSketchesReadBack) {
  for (const json* doc : {&fig2(), &experiment1()}) {
    std::vector<SketchDiagnostic> diagnostics;
    const Sketch sketch = *parseSketch(doc->dump(), shippedInterpreter().lexicon(), diagnostics);
    const std::string svg = sketchToSvg(sketch, shippedInterpreter().lexicon());
    const SketchConversion c = convert(svg);
    EXPECT_TRUE(c.ok()) << listed(c);
    EXPECT_EQ(c.reading.ril, convert(*doc).reading.ril);
  }
}

TEST(SketchSvg, Diagnostics) {
  SketchConversion c = convert(std::string("<svg>\n<path d='M0 0'>\n</svg>"));
  ASSERT_FALSE(c.sketch);
  EXPECT_NE(c.reading.diagnostics.at(0).message.find("not SVG"), std::string::npos) << listed(c);
  EXPECT_EQ(c.reading.diagnostics[0].pos.line, 2u);  // the element left open
  c = convert(std::string("<svg><title>Fig\xff\xfe</title><text x='0' y='0'>Lidl\xc3</text></svg>"));  // fuzzing
  ASSERT_TRUE(c.sketch) << listed(c);
  EXPECT_EQ(c.sketch->title, "Fig\xef\xbf\xbd\xef\xbf\xbd");  // replaced, valid UTF-8
  c = convert(std::string("<html/>"));
  EXPECT_DIAGNOSTIC(c, "", "the root element is <html>", Severity::kError);
  c = convert(std::string(R"svg(<svg xmlns="http://www.w3.org/2000/svg">
    <g transform="rotate(30)"><path d="M0,0 L0,-100 Q 50 -150 100 -100"/></g>
    <path d="M100,-100 X 3"/>
    <circle class="robot" cx="0" cy="0"/><circle class="robot" cx="5" cy="5"/>
    <g class="landmark" data-name="Lidl"></g>
    <text x="120" y="-100">Lidl</text>
    <line x1="100" y1="-100" x2="120" y2="-100" stroke-dasharray="3" data-landmark="ghost"/>
  </svg>)svg"));
  ASSERT_TRUE(c.sketch) << listed(c);
  EXPECT_DIAGNOSTIC(c, "<g> line 2", "transform rotate() is not read", Severity::kWarning);
  EXPECT_DIAGNOSTIC(c, "<path> line 2", "curves are read as straight lines", Severity::kWarning);
  EXPECT_DIAGNOSTIC(c, "<path> line 3", "path command 'X' is not read", Severity::kWarning);
  EXPECT_DIAGNOSTIC(c, "<circle> line 4", "a second robot", Severity::kWarning);
  EXPECT_DIAGNOSTIC(c, "<g> line 5", "a landmark without a position", Severity::kError);
  EXPECT_DIAGNOSTIC(c, "notifies[0] \"svg line 7\"", "refers to landmark \"ghost\"", Severity::kError);
  c = convert(std::string(R"svg(<svg><path d="M0,0 V-100 H100"/><text x="100" y="-130">Lidl</text>
    <line class="stop" x1="100" y1="-100" x2="100" y2="-130" stroke-dasharray="2"/></svg>)svg"));
  EXPECT_DIAGNOSTIC(c, "robot", "no element of class robot", Severity::kWarning);
  EXPECT_EQ(c.reading.ril, "$GO(FORWARD)\n$TURN(RIGHT)\n$GO(FORWARD)\n$STOP(LEFT, Lidl)\n") << listed(c);
}

// ---- pictures

TEST(SketchRender, SvgHasThePapersElements) {
  std::vector<SketchDiagnostic> diagnostics;
  const Sketch sketch = *parseSketch(fig2().dump(), shippedInterpreter().lexicon(), diagnostics);
  const std::string svg = sketchToSvg(sketch, shippedInterpreter().lexicon());
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  const auto count = [&](const std::string& what) {
    size_t n = 0;
    for (size_t at = svg.find(what); at != std::string::npos; at = svg.find(what, at + 1)) ++n;
    return n;
  };
  EXPECT_EQ(count("<g class=\"notify\""), 8u);
  EXPECT_EQ(count("<g class=\"landmark\""), 9u);
  EXPECT_EQ(count("<g class=\"junction\""), 4u);  // three junctions and one crossroads notify
  EXPECT_EQ(count("<g class=\"robot\""), 1u);
  EXPECT_EQ(count("<g class=\"stop\""), 1u);
  EXPECT_EQ(count("stroke-dasharray"), 9u);  // eight notifies and the stop's line
  EXPECT_NE(svg.find(">RailwayStation</text>"), std::string::npos);
  EXPECT_NE(svg.find(">robot</text>"), std::string::npos);
}

}  // namespace
}  // namespace ril_interpreter
