// Issue 16's bar: routes generated through the city arrive, at least 99 % of them, through the
// grounding harness with the robot walking 0.3 m a frame (its cameras see the way, as the
// robot's do), told in RIL and in English by turns. A fixed set (1000 routes of seed 2026) and
// three fresh seeds of 200 routes every run (drawn and printed; GROUNDING_SEEDS="S1 S2 ..." replays them). Every
// route that does not arrive is printed with its texts, start, destination and the follower's
// log, and how to run it alone.
#include <gtest/gtest.h>

#include <cstdlib>
#include <iostream>
#include <random>
#include <sstream>

#include "landmark_anchoring/lexicon_models.h"
#include "route_grounding/grounding_harness.h"
#include "route_grounding/lexicon_names.h"
#include "test_data.h"

namespace route_grounding {
namespace {

constexpr double kWalkStep = 0.3;  // m a frame
constexpr double kBar = 0.99;

HarnessOptions walking() {
  HarnessOptions o;
  o.walk_step = kWalkStep;
  return o;
}

const GroundingHarness& harness() {
  static const landmark_anchoring::ModelLibrary models = landmark_anchoring::loadLexiconModels(RIL_LEXICON, ANCHORING_MODELS);
  static const GroundingHarness h(city(), interpreter(), models, walking());
  return h;
}

std::string pose(const Pose2D& p) {
  std::ostringstream s;
  s.precision(3);
  s << "(" << p.x << ", " << p.y << ", " << p.yaw * 180 / M_PI << " deg)";
  return s.str();
}

std::string describe(const GeneratedRoute& r, const RunOutcome& o, bool english) {
  const Destination& d = r.destination;
  std::ostringstream s;
  s << "--- seed " << r.seed << " #" << r.index << " (" << (english ? "English" : "RIL") << "): " << o.failure
    << "\n  run alone: devel/lib/route_grounding/grounding_bench --seed " << r.seed << " --routes " << r.index + 1
    << " --only " << r.index << " --step " << kWalkStep << (english ? " --english" : "") << "\n  start " << pose(r.start)
    << ", destination I(" << d.segment.from.x() << "," << d.segment.from.y() << ")-I(" << d.segment.to.x() << ","
    << d.segment.to.y() << ") at (" << d.point.x() << ", " << d.point.y() << ") +-" << d.tolerance << " m, "
    << d.landmark << (d.side.empty() ? "" : " on the " + d.side) << "; ended at " << pose(o.end) << " (" << o.state
    << ")\n  RIL:\n";
  std::istringstream ril(r.ril);
  for (std::string line; std::getline(ril, line);) s << "    " << line << "\n";
  s << "  English: " << r.english << "\n";
  for (const std::string& l : o.log) s << "  log: " << l << "\n";
  return s.str();
}

// Runs `count` routes of `seed` (odd ones told in English) and prints those that fail.
double arrival(uint32_t seed, size_t count) {
  const std::vector<GeneratedRoute> routes = RouteGenerator(city(), lexiconGeneratorOptions(RIL_LEXICON)).generate(seed, count);
  int arrived = 0;
  for (const GeneratedRoute& r : routes) {
    const bool english = r.index % 2 == 1;
    const RunOutcome o = harness().run(r, english);
    arrived += o.arrived;
    if (!o.arrived) std::cout << describe(r, o, english);
  }
  std::cout << "seed " << seed << ": " << arrived << " of " << count << " routes arrived\n";
  return double(arrived) / double(count);
}

TEST(Arrival, OfAThousandRoutesIsAtLeast99Percent) { EXPECT_GE(arrival(2026, 1000), kBar); }

TEST(Arrival, OfFreshRoutesIsAtLeast99Percent) {
  std::vector<uint32_t> seeds;
  if (const char* given = std::getenv("GROUNDING_SEEDS")) {
    std::istringstream in(given);
    for (uint32_t s; in >> s;) seeds.push_back(s);
  } else {
    std::random_device device;
    for (int k = 0; k < 3; ++k) seeds.push_back(device());
  }
  std::cout << "fresh seeds (GROUNDING_SEEDS=\"";
  for (size_t k = 0; k < seeds.size(); ++k) std::cout << (k ? " " : "") << seeds[k];
  std::cout << "\" replays them)\n";
  double sum = 0;
  for (const uint32_t seed : seeds) sum += arrival(seed, 200);
  EXPECT_GE(sum / double(seeds.size()), kBar);
}

}  // namespace
}  // namespace route_grounding
