// generate_route_runs --seed S --pick N --out DIR [--tests DIR] [--candidates C] [--max-length M]
//   [--world W --lexicon L --models D]: writes N generated routes as route rostests' data
// (issue 16: "10 generated routes of new shapes walked for real"). Of the seed's first C
// routes (default 1000) it keeps those that end at a definite landmark beside them, walk at
// most M m (default 4) and arrive in the grounding harness in all four modes (RIL and English,
// teleported and walking 0.1 m a frame); of those it picks, one at a time, the route whose
// forms (with their side) add most to what the routes picked so far use, then their contexts,
// the shorter of equals. Each route k goes to DIR/gen_S_k.{ril,en,yaml} (the metadata of
// tests/data/routes/README.md; the judge's destination) and, with --tests, to DIR2/gen_S_k.test,
// told in English for every second route picked. Not a test: its output is committed.
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <set>
#include <string>
#include <vector>

#include "landmark_anchoring/lexicon_models.h"
#include "route_grounding/grounding_harness.h"
#include "route_grounding/lexicon_names.h"
#include "route_grounding/route_generator.h"

namespace rg = route_grounding;

namespace {

struct Args {
  uint32_t seed = 0;
  size_t pick = 0, candidates = 1000;
  double max_length = 4.0;  // m: a route rostest walks about 0.1 m per s of wall time
  std::string out, tests;
  std::string world = CITY_WORLD, lexicon = RIL_LEXICON, models = ANCHORING_MODELS;
};

[[noreturn]] void usage(const std::string& why) {
  std::cerr << "generate_route_runs: " << why
            << "\nusage: generate_route_runs --seed S --pick N --out DIR [--tests DIR] [--candidates C] "
               "[--max-length M] [--world FILE] [--lexicon FILE] [--models DIR]\n";
  std::exit(2);
}

Args parse(int argc, char** argv) {
  Args a;
  bool seeded = false;
  for (int i = 1; i < argc; ++i) {
    const std::string k = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) usage(k + " needs a value");
      return argv[++i];
    };
    try {
      if (k == "--seed") a.seed = uint32_t(std::stoul(value())), seeded = true;
      else if (k == "--pick") a.pick = std::stoul(value());
      else if (k == "--candidates") a.candidates = std::stoul(value());
      else if (k == "--max-length") a.max_length = std::stod(value());
      else if (k == "--out") a.out = value();
      else if (k == "--tests") a.tests = value();
      else if (k == "--world") a.world = value();
      else if (k == "--lexicon") a.lexicon = value();
      else if (k == "--models") a.models = value();
      else usage("unknown argument " + k);
    } catch (const std::logic_error&) {
      usage(k + " needs a number");
    }
  }
  if (!seeded || a.pick == 0 || a.out.empty()) usage("--seed, --pick and --out are required");
  return a;
}

double pathLength(const rg::GeneratedRoute& r) {
  double m = 0;
  for (size_t i = 1; i < r.waypoints.size(); ++i) m += (r.waypoints[i] - r.waypoints[i - 1]).norm();
  return m;
}

std::string crossroads(const Eigen::Vector2i& n) { return "I(" + std::to_string(n.x()) + "," + std::to_string(n.y()) + ")"; }

// The side the destination's landmark stands on, walking its segment: the STOP's, or the
// route's claim of it beside that segment; "" if neither says.
std::string destinationSide(const rg::GeneratedRoute& r) {
  const rg::Destination& d = r.destination;
  if (!d.side.empty()) return d.side;
  for (const rg::LandmarkClaim& c : r.claims)
    if (c.kind == rg::LandmarkClaim::Kind::kBeside && c.landmark == d.landmark && !c.side.empty() &&
        c.segment.from == d.segment.from && c.segment.to == d.segment.to)
      return c.side;
  return "";
}

bool definite(const std::string& name) { return name != "CrossRoads" && name != "Building"; }

std::string lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// The shapes a route uses: each form with its side ("PASS(Landmark,Direction) LEFT"), and each
// of those in its context (FormUse::label).
std::set<std::string> forms(const rg::GeneratedRoute& r) {
  std::set<std::string> s;
  for (const rg::FormUse& f : r.forms) s.insert(f.form + (f.side.empty() ? "" : " " + f.side));
  return s;
}
std::set<std::string> labels(const rg::GeneratedRoute& r) {
  std::set<std::string> s;
  for (const rg::FormUse& f : r.forms) s.insert(f.label());
  return s;
}

// What a route adds to the shapes `used` already: a form new to them outweighs any number of
// contexts new to them.
long novelty(const rg::GeneratedRoute& r, const std::set<std::string>& used) {
  long n = 0;
  for (const std::string& f : forms(r)) n += 1000 * !used.count(f);
  for (const std::string& l : labels(r)) n += !used.count(l);
  return n;
}

void write(const std::string& path, const std::string& text) {
  std::ofstream f(path);
  f << text;
  if (!f) throw std::runtime_error("cannot write " + path);
}

// The obstacles the walk passes: those on a street segment whose middle a leg of it crosses
// (tests/data/routes/README.md's `obstacles`).
std::vector<std::string> obstaclesPassed(const rg::GeneratedRoute& r, const ode_humanoid_sim::WorldModel& world) {
  std::vector<std::string> out;
  for (const ode_humanoid_sim::Obstacle& o : world.obstacles()) {
    const Eigen::Vector2d middle = (o.between[0] + o.between[1]).cast<double>() * world.pitch() / 2;
    for (size_t i = 1; i < r.waypoints.size(); ++i) {
      const Eigen::Vector2d a = r.waypoints[i - 1], b = r.waypoints[i];
      const double along = (middle - a).dot(b - a) / (b - a).squaredNorm();
      if (along > 0 && along < 1 && (a + along * (b - a) - middle).norm() < 1e-6) {
        out.push_back(o.name);
        break;
      }
    }
  }
  return out;
}

std::string metadata(const rg::GeneratedRoute& r, const std::string& stem, const ode_humanoid_sim::WorldModel& world,
                     const Args& args) {
  const rg::Destination& d = r.destination;
  const bool along_x = d.segment.from.x() == d.segment.to.x();  // a street x = i runs along y
  char buf[256];
  std::string m = "# generate_route_runs --seed " + std::to_string(args.seed) + " (route " + std::to_string(r.index) +
                  " of its stream): do not edit, generate again\n";
  m += "route: tests/data/routes/generated/" + stem + ".ril\n";
  m += "english: tests/data/routes/generated/" + stem + ".en\n";
  std::snprintf(buf, sizeof buf, "start: {x: %.6g, y: %.6g, yaw: %.6f}\n", r.start.x, r.start.y, r.start.yaw);
  m += buf;
  m += "waypoints: [";
  for (size_t i = 0; i < r.waypoints.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%s[%.6g, %.6g]", i ? ", " : "", r.waypoints[i].x(), r.waypoints[i].y());
    m += buf;
  }
  std::snprintf(buf, sizeof buf, "]\nlength_m: %.6g\n", pathLength(r));
  m += buf;
  m += "destination: {landmark: " + d.landmark + ", side: " + lower(destinationSide(r)) + ", street: \"" +
       (along_x ? "x=" + std::to_string(d.segment.from.x()) : "y=" + std::to_string(d.segment.from.y())) +
       "\", between: [\"" + crossroads(d.segment.from) + "\", \"" + crossroads(d.segment.to) + "\"]}\n";
  m += "expect: arrive\nobstacles: [";
  const std::vector<std::string> passed = obstaclesPassed(r, world);
  for (size_t i = 0; i < passed.size(); ++i) m += (i ? ", " : "") + passed[i];
  m += "]\nreports: []\nforms:\n";
  for (const rg::FormUse& f : r.forms) m += "  - \"" + f.label() + "\"\n";
  m += "notes: >\n  Generated: route " + std::to_string(r.index) + " of seed " + std::to_string(args.seed) +
       "'s stream, picked for the forms above; no sketch (the generator draws none).\n";
  return m;
}

std::string rostest(const rg::GeneratedRoute& r, const std::string& stem, bool english) {
  char start[160];
  std::snprintf(start, sizeof start,
                "    <arg name=\"start_x\" value=\"%.6g\"/>\n    <arg name=\"start_y\" value=\"%.6g\"/>\n"
                "    <arg name=\"start_yaw\" value=\"%.6f\"/>\n",
                r.start.x, r.start.y, r.start.yaw);
  return "<launch>\n"
         "  <!-- Issue 16: a generated route (src/route_grounding/tools/generate_route_runs.cpp; do not edit), told in " +
         std::string(english ? "English" : "RIL") +
         ", walked by the whole stack and judged from the ground truth (launch/route_run.launch). -->\n"
         "  <arg name=\"output_dir\" default=\"/tmp/route_run_" + stem + "\"/>\n"
         "  <include file=\"$(dirname)/../launch/route_run.launch\">\n"
         "    <arg name=\"name\" value=\"route_" + stem + "\"/>\n"
         "    <arg name=\"route\" value=\"$(dirname)/../data/routes/generated/" + stem + (english ? ".en" : ".ril") + "\"/>\n"
         "    <arg name=\"meta\" value=\"tests/data/routes/generated/" + stem + ".yaml\"/>\n" +
         start +
         "    <arg name=\"output_dir\" value=\"$(arg output_dir)\"/>\n"
         "  </include>\n"
         "</launch>\n";
}

}  // namespace

int main(int argc, char** argv) {
  const Args args = parse(argc, argv);
  try {
    const auto world = ode_humanoid_sim::WorldModel::fromSdfFile(args.world);
    const ril_interpreter::Interpreter interpreter(ril_interpreter::Lexicon::fromFile(args.lexicon));
    const landmark_anchoring::ModelLibrary models = landmark_anchoring::loadLexiconModels(args.lexicon, args.models);
    const rg::RouteGenerator generator(world, rg::lexiconGeneratorOptions(args.lexicon));
    rg::HarnessOptions walking;
    walking.walk_step = 0.1;
    const rg::GroundingHarness teleported(world, interpreter, models), walked(world, interpreter, models, walking);

    std::vector<rg::GeneratedRoute> kept;
    for (const rg::GeneratedRoute& r : generator.generate(args.seed, args.candidates)) {
      if (!definite(r.destination.landmark) || destinationSide(r).empty() || pathLength(r) > args.max_length) continue;
      bool all = true;
      for (const rg::GroundingHarness* h : {&teleported, &walked})
        for (const bool english : {false, true}) all = all && h->run(r, english).arrived;
      if (all) kept.push_back(r);
    }
    std::set<std::string> used;
    std::vector<rg::GeneratedRoute> picked;
    while (picked.size() < args.pick && !kept.empty()) {
      size_t best = 0;
      long best_new = -1;
      for (size_t i = 0; i < kept.size(); ++i) {
        const long fresh = novelty(kept[i], used);
        if (fresh > best_new || (fresh == best_new && pathLength(kept[i]) < pathLength(kept[best])))
          best = i, best_new = fresh;
      }
      for (const std::string& s : forms(kept[best])) used.insert(s);
      for (const std::string& s : labels(kept[best])) used.insert(s);
      picked.push_back(kept[best]);
      kept.erase(kept.begin() + long(best));
    }
    if (picked.size() < args.pick)
      throw std::runtime_error("only " + std::to_string(picked.size()) + " of the first " +
                               std::to_string(args.candidates) + " routes qualify; give more --candidates");
    for (size_t k = 0; k < picked.size(); ++k) {
      const rg::GeneratedRoute& r = picked[k];
      const std::string stem = "gen_" + std::to_string(args.seed) + "_" + std::to_string(r.index);
      write(args.out + "/" + stem + ".ril", r.ril);
      write(args.out + "/" + stem + ".en", r.english + "\n");
      write(args.out + "/" + stem + ".yaml", metadata(r, stem, world, args));
      if (!args.tests.empty()) write(args.tests + "/" + stem + ".test", rostest(r, stem, k % 2 == 1));
      std::printf("%s: %.1f m, %zu forms, to %s; %s\n", stem.c_str(), pathLength(r), r.forms.size(),
                  r.destination.landmark.c_str(), k % 2 == 1 ? "English" : "RIL");
    }
    std::set<std::string> all_forms;
    for (const rg::GeneratedRoute& r : picked)
      for (const std::string& f : forms(r)) all_forms.insert(f);
    std::printf("%zu forms (with their side), %zu with their context, in the %zu routes picked\n", all_forms.size(),
                used.size() - all_forms.size(), picked.size());
  } catch (const std::exception& e) {
    std::cerr << "generate_route_runs: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
