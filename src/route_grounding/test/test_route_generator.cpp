// The route generator on the miniature city: the same seed gives the same routes; every
// route reads in RIL and in English into one script without a finding (the real interpreter);
// the forms of Table 1 and the contexts of issue 16 are all covered; every claim holds in the
// world, and a wrong one is caught.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "ril_interpreter/format.h"
#include "ril_interpreter/interpreter.h"
#include "route_grounding/lexicon_names.h"
#include "route_grounding/route_generator.h"
#include "test_data.h"

namespace route_grounding {
namespace {

using ode_humanoid_sim::WorldModel;
namespace ril = ril_interpreter;

constexpr uint32_t kSeeds[] = {1, 2, 3, 4, 5};
constexpr size_t kRoutesPerSeed = 240;  // 1200 routes

// The lexicon's synonyms, so that the English uses the words a person would.
GeneratorOptions lexiconOptions() { return lexiconGeneratorOptions(RIL_LEXICON); }

const std::vector<GeneratedRoute>& routes() {
  static const std::vector<GeneratedRoute> all = [] {
    const RouteGenerator generator(city(), lexiconOptions());
    std::vector<GeneratedRoute> out;
    for (uint32_t seed : kSeeds) {
      std::vector<GeneratedRoute> r = generator.generate(seed, kRoutesPerSeed);
      out.insert(out.end(), r.begin(), r.end());
    }
    return out;
  }();
  return all;
}

std::string describe(const GeneratedRoute& r) {
  return "route seed " + std::to_string(r.seed) + " #" + std::to_string(r.index) + "\n--- RIL:\n" + r.ril +
         "--- English:\n" + r.english + "\n";
}

// The findings of the interpreter about `text`, one per line ("" when there is none).
std::string findings(const ril::SymbolicRoute& route) {
  std::string out;
  for (const ril::Diagnostic& d : route.diagnostics)
    if (d.severity != ril::Severity::kInfo) out += ril::formatDiagnostic(d, "route") + "\n";
  return out;
}

TEST(RouteGenerator, SameSeedSameRoutes) {
  const RouteGenerator generator(city(), lexiconOptions());
  const std::vector<GeneratedRoute> a = generator.generate(42, 60), b = generator.generate(42, 60);
  const std::vector<GeneratedRoute> c = generator.generate(43, 60);
  ASSERT_EQ(a.size(), b.size());
  size_t differ = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].ril, b[i].ril);
    EXPECT_EQ(a[i].english, b[i].english);
    EXPECT_EQ(a[i].start.x, b[i].start.x);
    EXPECT_EQ(a[i].start.yaw, b[i].start.yaw);
    EXPECT_EQ(a[i].destination.point, b[i].destination.point);
    differ += a[i].ril != c[i].ril;
  }
  EXPECT_GT(differ, a.size() / 2) << "another seed should give other routes";
}

TEST(RouteGenerator, RilAndEnglishGiveOneScriptWithoutFindings) {
  ASSERT_GE(routes().size(), 1000u);
  int failures = 0;
  for (const GeneratedRoute& r : routes()) {
    const ril::SymbolicRoute as_ril = interpreter().interpret(r.ril, ril::Language::kRil);
    const ril::SymbolicRoute as_english = interpreter().interpret(r.english, ril::Language::kEnglish);
    const std::string ril_script = ril::formatFig4(as_ril, interpreter().lexicon());
    const std::string english_script = ril::formatFig4(as_english, interpreter().lexicon());
    const bool ok = as_ril.executable && as_english.executable && findings(as_ril).empty() &&
                    findings(as_english).empty() && ril_script == english_script;
    if (!ok && ++failures <= 5)
      ADD_FAILURE() << describe(r) << "--- RIL findings:\n" << findings(as_ril) << "--- English findings:\n"
                    << findings(as_english) << "--- script of the RIL:\n" << ril_script
                    << "--- script of the English:\n" << english_script << "--- English read as:\n"
                    << ril::formatRil(as_english, interpreter().lexicon());
  }
  EXPECT_EQ(failures, 0) << "of " << routes().size() << " routes";
}

TEST(RouteGenerator, EveryCommandAndFormIsCovered) {
  std::set<std::string> commands, forms, labels;
  for (const GeneratedRoute& r : routes())
    for (const FormUse& f : r.forms) {
      commands.insert(f.command);
      forms.insert(f.form);
      labels.insert(f.label());
    }
  for (const char* c : {"START", "STOP", "BE", "GO", "CROSS", "PASS", "FOLLOW", "ROTATE", "TURN"})
    EXPECT_TRUE(commands.count(c)) << "no $" << c;
  // Issue 16's list: GO with and without count, direction and landmark; CROSS with and
  // without Pre and landmarks; PASS on either side; FOLLOW; TURN with count and landmark;
  // ROTATE; BE; STOP with its relations.
  const char* const expected[] = {
      "START(Direction,Landmark)", "START(Direction,Building)", "START(Landmark)",
      "START(BETWEEN,Landmark,AND,Landmark)", "START(Direction,Landmark,NEAR,Landmark)",
      "START(Direction,Landmark,FRONT,Building)",
      "GO()", "GO(FORWARD)", "GO(Direction)", "GO(Count,Direction)", "GO(FORWARD,CrossRoads)",
      "GO(FORWARD,CrossRoads,PAST,Landmark)", "GO(TO,Landmark)", "GO(FORWARD,Landmark)",
      "GO(FROM,Landmark,TO,Landmark)",
      "CROSS(Street,AT,CrossRoads)", "CROSS(ACROSS,Street,AT,CrossRoads)", "CROSS(CrossRoads)",
      "CROSS(ACROSS,CrossRoads)",
      "PASS(Landmark)", "PASS(Landmark,Direction)", "PASS(BY,Landmark,Direction)",
      "PASS(Building,Direction)", "PASS(BY,Building,Direction)", "PASS(BETWEEN,Landmark,AND,Landmark)",
      "FOLLOW(Street,TO,CrossRoads)", "FOLLOW(Street,TO,Landmark)",
      "ROTATE(Direction,AROUND,Landmark)",
      "TURN(Direction)", "TURN(TO,Direction)", "TURN(Count,Direction)", "TURN(Direction,INTO,Street)",
      "TURN(Direction,AT,CrossRoads)",
      "BE(AT,CrossRoads)", "BE(AT,Landmark)", "BE(Direction,Landmark)", "BE(BETWEEN,Landmark,AND,Landmark)",
      "BE(Direction,Landmark,NEAR,Landmark)", "BE(Direction,Landmark,FRONT,Building)",
      "STOP(AT,CrossRoads)", "STOP(AT,Landmark)", "STOP(Direction,Landmark)",
      "STOP(BETWEEN,Landmark,AND,Landmark)", "STOP(Direction,Landmark,NEAR,Landmark)",
      "STOP(Direction,Landmark,FRONT,Building)"};
  for (const char* f : expected) EXPECT_TRUE(forms.count(f)) << "form never generated: " << f;
  // Contexts the follower got wrong or never saw (issue 16).
  const char* const contexts[] = {
      "CROSS(Street,AT,CrossRoads) on a new street after a left turn, at a crossroads, just turned",
      "CROSS(CrossRoads) on a new street after a right turn, at a crossroads, just turned",
      "CROSS(Street,AT,CrossRoads) on the start street, at a crossroads",
      "PASS(Landmark,Direction) RIGHT on a new street after a left turn",
      "PASS(Landmark,Direction) LEFT on a new street after a right turn",
      "PASS(Landmark,Direction) LEFT after a crossing",
      "GO(TO,Landmark) on a new street after a right turn, at a crossroads, just turned",
      "TURN(Direction,AT,CrossRoads) LEFT after a crossing, mid-block"};
  for (const char* c : contexts) EXPECT_TRUE(labels.count(c)) << "context never generated: " << c;
  std::cout << routes().size() << " routes, " << forms.size() << " forms, " << labels.size()
            << " form-context pairs\n";
}

TEST(RouteGenerator, EveryClaimAndDestinationHoldsInTheWorld) {
  int failures = 0;
  for (const GeneratedRoute& r : routes()) {
    const std::vector<std::string> problems = validateRoute(city(), r);
    if (!problems.empty() && ++failures <= 5) ADD_FAILURE() << describe(r) << problems.front();
    EXPECT_EQ(r.forms.size(), size_t(std::count(r.ril.begin(), r.ril.end(), '\n')));
  }
  EXPECT_EQ(failures, 0);
}

// The robot is put at the start: no box of the world but the ground within the start
// clearance of it (the barrier O1 stands on the centre line of y=1 beside a landmark's place).
TEST(RouteGenerator, NoRouteStartsInAnObstacle) {
  const double clearance = GeneratorOptions().start_clearance;
  std::set<std::pair<double, double>> starts;
  for (const GeneratedRoute& r : routes()) {
    starts.insert({r.start.x, r.start.y});
    for (const ode_humanoid_sim::WorldBox& b : city().staticBoxes()) {
      if (b.bounds().max().z() <= kGroundTop) continue;
      // The start in the box's frame, against the box grown by the clearance (corners rounded).
      const Eigen::Vector3d q = b.pose.inverse() * Eigen::Vector3d(r.start.x, r.start.y, b.pose.translation().z());
      const double dx = std::max(0.0, std::abs(q.x()) - b.size.x() / 2), dy = std::max(0.0, std::abs(q.y()) - b.size.y() / 2);
      EXPECT_GE(std::hypot(dx, dy), clearance) << describe(r) << "starts beside " << b.name;
    }
  }
  EXPECT_GE(starts.size(), 15u);  // still starting at most of the landmarks' places
}

// A route whose STOP names a side, and one that passes a landmark on a side.
const GeneratedRoute& firstWith(const std::function<bool(const GeneratedRoute&)>& want) {
  for (const GeneratedRoute& r : routes())
    if (want(r)) return r;
  throw std::runtime_error("no such route");
}

TEST(RouteGenerator, AWrongClaimIsCaught) {
  const auto flip = [](std::string& side) { side = side == "LEFT" ? "RIGHT" : "LEFT"; };
  GeneratedRoute stop = firstWith([](const GeneratedRoute& r) { return !r.destination.side.empty(); });
  ASSERT_TRUE(validateRoute(city(), stop).empty());
  flip(stop.destination.side);
  EXPECT_FALSE(validateRoute(city(), stop).empty()) << "the STOP's landmark on the other side";

  GeneratedRoute pass = firstWith([](const GeneratedRoute& r) {
    return std::any_of(r.forms.begin(), r.forms.end(), [](const FormUse& f) { return f.form == "PASS(Landmark,Direction)"; });
  });
  for (LandmarkClaim& c : pass.claims)
    if (pass.forms[c.instruction].form == "PASS(Landmark,Direction)") flip(c.side);
  EXPECT_FALSE(validateRoute(city(), pass).empty()) << "a PASS on the other side";

  GeneratedRoute moved = routes().front();
  const Eigen::Vector2d sideways(-std::sin(moved.start.yaw), std::cos(moved.start.yaw));
  moved.start.x += 0.3 * sideways.x();
  moved.start.y += 0.3 * sideways.y();
  moved.waypoints.front() += 0.3 * sideways;
  EXPECT_FALSE(validateRoute(city(), moved).empty()) << "a start off the street's centre line";

  GeneratedRoute far = firstWith([](const GeneratedRoute& r) { return !r.destination.side.empty(); });
  Destination& d = far.destination;
  const Eigen::Vector2d u = (d.segment.to - d.segment.from).cast<double>();
  d.along = d.along > city().pitch() / 2 ? 0.1 * city().pitch() : 0.9 * city().pitch();
  d.point = d.segment.from.cast<double>() * city().pitch() + d.along * u;
  far.waypoints.back() = d.point;
  EXPECT_FALSE(validateRoute(city(), far).empty()) << "a destination away from its landmark's facade";
}

// A world that is not the city: three crossroads in a row and one shop (a Lidl); and worlds that lack
// what a route needs.
std::string tinyWorld(bool crossroads, bool shop) {
  std::string models;
  const auto box = [](const std::string& name, const std::string& pose, const std::string& meta,
                      const std::string& visual_pose) {
    return "<model name='" + name + "'><static>true</static><pose>" + pose + "</pose>" + meta +
           "<link name='link'><visual name='front'><pose>" + visual_pose +
           "</pose><geometry><box><size>0.6 0.02 0.5</size></box></geometry></visual></link></model>";
  };
  for (int i = 0; crossroads && i < 3; ++i)
    models += box("x" + std::to_string(i), std::to_string(2 * i) + " 0 0 0 0 0",
                  "<ril:landmark name='CrossRoads' class='Color' definite='false' at='I(" + std::to_string(i) + ",0)'/>",
                  "0 0 0 0 0 0");
  if (shop)
    models += box("shop", "1 0.9 0 0 0 0",
                  "<ril:landmark name='Lidl' class='Symbol' definite='true' block='0 0' faces='y=0' "
                  "between='I(0,0) I(1,0)' facade='front'/>",
                  "0 0 0.4 0 0 0");
  return "<?xml version='1.0'?><sdf version='1.7' xmlns:ril='urn:ril-nav:miniature-city'><world name='tiny'>"
         "<ril:city pitch='2' street_width='0.8'/>" + models + "</world></sdf>";
}

TEST(RouteGenerator, AnyWorldWithAStreetGrid) {
  const WorldModel w = WorldModel::fromSdfString(tinyWorld(true, true), "tiny");
  const RouteGenerator generator(w);
  for (const GeneratedRoute& r : generator.generate(9, 50)) {
    EXPECT_TRUE(validateRoute(w, r).empty()) << describe(r) << validateRoute(w, r).front();
    const ril::SymbolicRoute as_english = interpreter().interpret(r.english, ril::Language::kEnglish);
    EXPECT_EQ(ril::formatFig4(interpreter().interpret(r.ril), interpreter().lexicon()),
              ril::formatFig4(as_english, interpreter().lexicon()))
        << describe(r);
  }
}

TEST(RouteGenerator, AWorldWithoutWhatRoutesNeedIsNamed) {
  const auto error = [](bool crossroads, bool shop) {
    try {
      RouteGenerator g(WorldModel::fromSdfString(tinyWorld(crossroads, shop), "tiny"));
    } catch (const GeneratorError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error(false, true).find("no crossroads"), std::string::npos) << error(false, true);
  EXPECT_NE(error(true, false).find("no definite landmark"), std::string::npos) << error(true, false);
}

}  // namespace
}  // namespace route_grounding
