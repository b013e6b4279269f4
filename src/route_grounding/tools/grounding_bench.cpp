// grounding_bench --routes N --seed S [--english] [--world W --lexicon L --models M]: runs N
// generated routes of seed S through the grounding harness (RIL, or the English with
// --english; --only K: route K alone, its whole log and anchors; --step M: the robot walks M m a frame
// instead of teleporting; --log: every failure's whole log and anchors) and prints arrival overall and per form and context (FormUse::label()), every
// failure with its route text and why, and the routes per minute.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <map>
#include <set>
#include <string>

#include "landmark_anchoring/lexicon_models.h"
#include "route_grounding/grounding_harness.h"
#include "route_grounding/lexicon_names.h"

namespace rg = route_grounding;

namespace {

struct Args {
  size_t routes = 1000;
  uint32_t seed = 1;
  bool english = false;
  double step = 0;     // --step M: walk M a frame instead of teleporting
  long only = -1;      // --only K: the route of index K alone, with its whole log and anchors
  bool full_log = false;  // --log: every failure with its whole log and anchors
  std::string world = CITY_WORLD, lexicon = RIL_LEXICON, models = ANCHORING_MODELS;
};

[[noreturn]] void usage(const char* why) {
  std::cerr << "grounding_bench: " << why << "\nusage: grounding_bench --routes N --seed S [--english] [--only K] [--step M] [--log] "
            << "[--world FILE] [--lexicon FILE] [--models DIR]\n";
  std::exit(2);
}

Args parse(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string k = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) usage(("no value for " + k).c_str());
      return argv[++i];
    };
    if (k == "--routes") a.routes = std::stoul(value());
    else if (k == "--seed") a.seed = uint32_t(std::stoul(value()));
    else if (k == "--english") a.english = true;
    else if (k == "--only") a.only = std::stol(value());
    else if (k == "--step") a.step = std::stod(value());
    else if (k == "--log") a.full_log = true;
    else if (k == "--world") a.world = value();
    else if (k == "--lexicon") a.lexicon = value();
    else if (k == "--models") a.models = value();
    else usage(("unknown argument " + k).c_str());
  }
  return a;
}

struct Tally {
  int routes = 0, arrived = 0;
  double rate() const { return routes ? double(arrived) / routes : 0; }
};

std::string pose(const rg::Pose2D& p) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "(%.2f, %.2f, %.0f deg)", p.x, p.y, p.yaw * 180 / M_PI);
  return buf;
}

// Each key a route used counts the route once.
void count(const std::set<std::string>& keys, bool arrived, std::map<std::string, Tally>* tallies) {
  for (const std::string& k : keys) {
    ++(*tallies)[k].routes;
    (*tallies)[k].arrived += arrived;
  }
}

void printTable(const char* title, const std::map<std::string, Tally>& tallies) {
  std::vector<std::pair<std::string, Tally>> rows(tallies.begin(), tallies.end());
  std::stable_sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) { return a.second.rate() < b.second.rate(); });
  std::printf("\n%s:\n", title);
  for (const auto& [key, t] : rows) std::printf("  %6.1f %%  %4d/%-4d  %s\n", 100 * t.rate(), t.arrived, t.routes, key.c_str());
}

void printFailure(const rg::GeneratedRoute& r, const rg::RunOutcome& o, bool english, bool everything) {
  std::cout << (o.arrived ? "--- ARRIVED: seed " : "--- FAILED: seed ") << r.seed << " #" << r.index << ": " << o.failure << "\n"
            << "    task: " << o.state << "\n    end " << pose(o.end) << ", last goal "
            << (o.last_goal ? pose(*o.last_goal) : "none") << ", start " << pose(r.start) << ", destination ("
            << r.destination.point.x() << ", " << r.destination.point.y() << ")\n";
  std::cout << (english ? r.english + "\n" : r.ril);
  const size_t from = o.log.size() > 6 && !everything ? o.log.size() - 6 : 0;  // the follower's last words
  for (size_t i = from; i < o.log.size(); ++i) std::cout << "    log: " << o.log[i] << "\n";
  if (!everything) return;
  for (const footstep_planner::ViewOutcome& v : o.views) std::cout << "    expectation: " << v.text() << "\n";
  for (const std::string& a : o.anchors) std::cout << "    " << a << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  const Args args = parse(argc, argv);
  try {
    const auto world = ode_humanoid_sim::WorldModel::fromSdfFile(args.world);
    const ril_interpreter::Interpreter interpreter(ril_interpreter::Lexicon::fromFile(args.lexicon));
    const landmark_anchoring::ModelLibrary models = landmark_anchoring::loadLexiconModels(args.lexicon, args.models);
    const rg::RouteGenerator generator(world, rg::lexiconGeneratorOptions(args.lexicon));
    rg::HarnessOptions options;
    options.walk_step = args.step;
    const rg::GroundingHarness harness(world, interpreter, models, options);
    const std::vector<rg::GeneratedRoute> routes = generator.generate(args.seed, args.routes);

    Tally all;
    std::map<std::string, Tally> views;  // the route's expectations per landmark: confirmed ("arrived") of all
    std::map<std::string, Tally> per_label, per_form;
    const auto t0 = std::chrono::steady_clock::now();
    for (const rg::GeneratedRoute& r : routes) {
      if (args.only >= 0 && long(r.index) != args.only) continue;
      const rg::RunOutcome o = harness.run(r, args.english);
      ++all.routes;
      all.arrived += o.arrived;
      std::set<std::string> labels, forms;
      for (const rg::FormUse& f : r.forms) labels.insert(f.label()), forms.insert(f.form);
      count(labels, o.arrived, &per_label);
      count(forms, o.arrived, &per_form);
      if (o.arrived)  // (a route that fails never comes to its later expectations)
        for (const footstep_planner::ViewOutcome& v : o.views) count({v.name, "(all)"}, v.confirmed, &views);
      if (!o.arrived || args.only >= 0) printFailure(r, o, args.english, args.only >= 0 || args.full_log);
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    printTable("arrival per form and context (routes using it), worst first", per_label);
    printTable("arrival per form (routes using it), worst first", per_form);
    printTable("expectations (START, PASS, PAST) of the routes that arrived, confirmed, per landmark", views);
    char mode[64] = "teleport";
    if (args.step > 0) std::snprintf(mode, sizeof mode, "walking %.2f m a frame", args.step);
    std::printf("\n%s, seed %u, %s: %d of %d routes arrived (%.1f %%); %.1f s, %.0f routes per minute\n",
                args.english ? "English" : "RIL", args.seed, mode, all.arrived, all.routes, 100 * all.rate(), seconds,
                seconds > 0 ? 60 * all.routes / seconds : 0.0);
  } catch (const std::exception& e) {
    std::cerr << "grounding_bench: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
