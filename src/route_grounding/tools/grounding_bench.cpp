// grounding_bench --routes N --seed S [--english] [--world W --lexicon L --models M]: runs N
// generated routes of seed S through the grounding harness (RIL, or the English with
// --english; --only K: route K alone, its whole log and anchors; --step M: the robot walks M m a
// frame instead of teleporting; --log: every failure's whole log and anchors) and prints arrival
// overall and per form and context (FormUse::label()), every failure with its route text and
// why, and the routes per minute. --table M: the same routes in RIL and English, teleported and
// walking M m a frame, as Markdown tables of arrival per form and per command and context
// (docs/benchmarks.md), and each failure on one line.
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
  double table = 0;    // --table M: all four modes (RIL, English; teleport, walking M m a frame) as Markdown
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
    else if (k == "--table") a.table = std::stod(value());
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
  for (const route_follower::ViewOutcome& v : o.views) std::cout << "    expectation: " << v.text() << "\n";
  for (const std::string& a : o.anchors) std::cout << "    " << a << "\n";
}

// What one mode's run of the routes gives.
struct Results {
  Tally all;
  // Per FormUse::label(), per form (with its side), per command and context ("CMD|context"),
  // and the route's expectations confirmed ("arrived") of all, per landmark and per kind.
  std::map<std::string, Tally> per_label, per_form, per_context, views, view_kinds;
  std::vector<std::string> failures;  // one line each
  double seconds = 0;
};

// START, PASS of a Building or a definite landmark, or a GO's PAST: what an expectation is.
std::string viewKind(const rg::RunOutcome& o, const route_follower::ViewOutcome& v) {
  const std::string& command = o.actions[v.action].command;
  if (command == "PASS") return v.name == "Building" ? "PASS of a Building" : "PASS of a definite landmark";
  return command == "START" ? "START" : command + "(..., PAST, Landmark)";
}

// `print`: each failure in full (and, with --only, the route alone whatever its outcome).
Results runRoutes(const rg::GroundingHarness& harness, const std::vector<rg::GeneratedRoute>& routes, bool english,
                  const Args& args, bool print) {
  Results res;
  const auto t0 = std::chrono::steady_clock::now();
  for (const rg::GeneratedRoute& r : routes) {
    if (args.only >= 0 && long(r.index) != args.only) continue;
    const rg::RunOutcome o = harness.run(r, english);
    ++res.all.routes;
    res.all.arrived += o.arrived;
    std::set<std::string> labels, forms, contexts;
    for (const rg::FormUse& f : r.forms) {
      labels.insert(f.label());
      forms.insert(f.form + (f.side.empty() ? "" : " " + f.side));
      contexts.insert(f.command + "|" + f.context);
    }
    count(labels, o.arrived, &res.per_label);
    count(forms, o.arrived, &res.per_form);
    count(contexts, o.arrived, &res.per_context);
    if (o.arrived)  // (a route that fails never comes to its later expectations)
      for (const route_follower::ViewOutcome& v : o.views) {
        count({v.name, "(all)"}, v.confirmed, &res.views);
        count({viewKind(o, v)}, v.confirmed, &res.view_kinds);
      }
    if (!o.arrived)
      res.failures.push_back("seed " + std::to_string(r.seed) + " #" + std::to_string(r.index) + ": " + o.failure);
    if (print && (!o.arrived || args.only >= 0)) printFailure(r, o, english, args.only >= 0 || args.full_log);
  }
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

std::string modeName(bool english, double step) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%s, %s", english ? "English" : "RIL", step > 0 ? "walking" : "teleport");
  if (step > 0) std::snprintf(buf + std::strlen(buf), sizeof buf - std::strlen(buf), " %.2g m a frame", step);
  return buf;
}

std::string cell(const std::map<std::string, Tally>& tallies, const std::string& key) {
  const auto t = tallies.find(key);
  if (t == tallies.end()) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f %%", 100 * t->second.rate());
  return buf;
}

// One Markdown table: a row per key of the first mode's tallies (keys "a|b" fill two columns),
// how many it counts (`counted`: routes, expectations), and its rate in each mode.
void printMarkdown(const std::string& heads, const char* counted, const std::vector<std::pair<std::string, Results>>& modes,
                   std::map<std::string, Tally> Results::*tallies) {
  std::printf("\n| %s | %s |", heads.c_str(), counted);
  for (const auto& m : modes) std::printf(" %s |", m.first.c_str());
  const size_t columns = std::count(heads.begin(), heads.end(), '|') + 2 + modes.size();
  std::printf("\n|");
  for (size_t k = 0; k < columns; ++k) std::printf("---|");
  std::printf("\n");
  for (const auto& [key, t] : modes.front().second.*tallies) {
    std::string row = key;
    for (size_t bar = row.find('|'); bar != std::string::npos; bar = row.find('|', bar + 3)) row.replace(bar, 1, " | ");
    std::printf("| %s | %d |", row.c_str(), t.routes);
    for (const auto& m : modes) std::printf(" %s |", cell(m.second.*tallies, key).c_str());
    std::printf("\n");
  }
}

void printTables(const rg::GroundingHarness& teleport, const rg::GroundingHarness& walking,
                 const std::vector<rg::GeneratedRoute>& routes, const Args& args) {
  std::vector<std::pair<std::string, Results>> modes;
  for (const bool english : {false, true})
    for (const rg::GroundingHarness* h : {&teleport, &walking})
      modes.emplace_back(modeName(english, h == &walking ? args.table : 0), runRoutes(*h, routes, english, args, false));
  std::printf("| mode | arrived | routes per minute |\n|---|---|---|\n");
  for (const auto& [name, r] : modes)
    std::printf("| %s | %d of %d (%.1f %%) | %.0f |\n", name.c_str(), r.all.arrived, r.all.routes, 100 * r.all.rate(),
                r.seconds > 0 ? 60 * r.all.routes / r.seconds : 0.0);
  printMarkdown("form", "routes", modes, &Results::per_form);
  printMarkdown("command | context", "routes", modes, &Results::per_context);
  printMarkdown("expectation (confirmed, of the routes that arrived)", "expectations", modes, &Results::view_kinds);
  for (const auto& [name, r] : modes)
    for (const std::string& f : r.failures) std::printf("\n%s: %s", name.c_str(), f.c_str());
  std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
  const Args args = parse(argc, argv);
  try {
    const auto world = ode_humanoid_sim::WorldModel::fromSdfFile(args.world);
    const ril_interpreter::Interpreter interpreter(ril_interpreter::Lexicon::fromFile(args.lexicon));
    const landmark_anchoring::ModelLibrary models = landmark_anchoring::loadLexiconModels(args.lexicon, args.models);
    const rg::RouteGenerator generator(world, rg::lexiconGeneratorOptions(args.lexicon));
    const std::vector<rg::GeneratedRoute> routes = generator.generate(args.seed, args.routes);
    rg::HarnessOptions options;
    options.walk_step = args.table > 0 ? args.table : args.step;
    const rg::GroundingHarness harness(world, interpreter, models, options);
    if (args.table > 0) {
      printTables(rg::GroundingHarness(world, interpreter, models), harness, routes, args);
      return 0;
    }
    const Results res = runRoutes(harness, routes, args.english, args, true);
    printTable("arrival per form and context (routes using it), worst first", res.per_label);
    printTable("arrival per form (routes using it), worst first", res.per_form);
    printTable("expectations (START, PASS, PAST) of the routes that arrived, confirmed, per landmark", res.views);
    printTable("the same per kind of expectation", res.view_kinds);
    std::printf("\n%s, seed %u: %d of %d routes arrived (%.1f %%); %.1f s, %.0f routes per minute\n",
                modeName(args.english, args.step).c_str(), args.seed, res.all.arrived, res.all.routes, 100 * res.all.rate(),
                res.seconds, res.seconds > 0 ? 60 * res.all.routes / res.seconds : 0.0);
  } catch (const std::exception& e) {
    std::cerr << "grounding_bench: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
