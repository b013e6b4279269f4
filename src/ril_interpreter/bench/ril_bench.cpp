// ril_bench: throughput of the ROS-free interpreter on a seeded random route corpus.
//   ril_bench [--routes N] [--instructions-per-route N] [--english-routes N]
//             [--repetitions N] [--seed S] [--lexicon PATH]
// Single-threaded; run it pinned to one core: taskset -c 0 ril_bench (docs/benchmarks.md).
// Reports the best and the median wall-clock time of the repetitions, and the median CPU time.
// A benchmark, not a test: it prints figures and checks only that the corpus is valid.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <functional>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "route_corpus.h"
#include "ril_interpreter/format.h"
#include "ril_interpreter/interpreter.h"

namespace {

using namespace ril_interpreter;
using Clock = std::chrono::steady_clock;

constexpr const char* kUsage =
    "usage: ril_bench [--routes N] [--instructions-per-route N] [--english-routes N]\n"
    "                 [--repetitions N] [--seed S] [--lexicon PATH]\n";

struct Corpus {
  std::vector<std::string> texts;
  uint64_t bytes = 0;
  uint64_t instructions = 0;  // as the interpreter analyses them
  uint64_t actions = 0;
};

struct Times {
  double best = 0, median = 0;
};

Times summarize(std::vector<double> seconds) {
  std::sort(seconds.begin(), seconds.end());
  const size_t n = seconds.size();
  return {seconds.front(), n % 2 ? seconds[n / 2] : (seconds[n / 2 - 1] + seconds[n / 2]) / 2};
}

double threadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + ts.tv_nsec * 1e-9;
}

struct Runs {
  std::vector<double> wall, cpu;  // seconds of each repetition
};

// Runs body over the whole corpus `repetitions` times.
Runs timeRuns(const Corpus& corpus, int repetitions,
              const std::function<size_t(const std::string&)>& body, uint64_t* sink) {
  Runs runs;
  for (int r = 0; r < repetitions; ++r) {
    uint64_t local = 0;
    const double c0 = threadCpuSeconds();
    const auto t0 = Clock::now();
    for (const std::string& text : corpus.texts) local += body(text);
    const auto t1 = Clock::now();
    const double c1 = threadCpuSeconds();
    *sink += local;
    runs.wall.push_back(std::chrono::duration<double>(t1 - t0).count());
    runs.cpu.push_back(c1 - c0);
  }
  return runs;
}

// Wall-clock best and median; the median of the thread's CPU time too, which leaves out the
// time other processes had the core (the machine may be shared).
void report(const char* what, const Corpus& corpus, const Runs& runs) {
  const Times wall = summarize(runs.wall), cpu = summarize(runs.cpu);
  const auto line = [&](const char* which, double s) {
    std::printf("  %-10s %9.3f ms  %10.0f instructions/s  %7.2f MB/s  %8.0f routes/s  %7.2f us/route\n",
                which, s * 1e3, corpus.instructions / s, corpus.bytes / s / 1e6,
                corpus.texts.size() / s, s / corpus.texts.size() * 1e6);
  };
  std::printf("%s (%zu repetitions)\n", what, runs.wall.size());
  line("best", wall.best);
  line("median", wall.median);
  line("cpu median", cpu.median);
}

// Interprets every route once: the check that the corpus is what it should be, and warm-up.
bool check(const char* what, const Interpreter& interpreter, Corpus& corpus,
           uint64_t expected_instructions) {
  uint64_t refused = 0, diagnostics = 0;
  std::string first_problem;
  corpus.instructions = corpus.actions = corpus.bytes = 0;
  for (const std::string& text : corpus.texts) {
    const SymbolicRoute route = interpreter.interpret(text);
    corpus.bytes += text.size();
    corpus.instructions += route.instructions.size();
    corpus.actions += route.actions.size();
    refused += !route.executable;
    diagnostics += route.diagnostics.size();
    if (first_problem.empty() && !route.diagnostics.empty())
      first_problem = formatDiagnostic(route.diagnostics.front(), "route") + "\n    in: " +
                      text.substr(0, 200);
  }
  std::printf("%s corpus: %zu routes, %llu bytes, %llu instructions, %llu script actions, "
              "%llu refused, %llu diagnostics\n",
              what, corpus.texts.size(), static_cast<unsigned long long>(corpus.bytes),
              static_cast<unsigned long long>(corpus.instructions),
              static_cast<unsigned long long>(corpus.actions),
              static_cast<unsigned long long>(refused),
              static_cast<unsigned long long>(diagnostics));
  if (!first_problem.empty()) std::printf("  first diagnostic: %s\n", first_problem.c_str());
  if (expected_instructions && corpus.instructions != expected_instructions)
    std::printf("  WARNING: generated %llu instructions, the interpreter read %llu\n",
                static_cast<unsigned long long>(expected_instructions),
                static_cast<unsigned long long>(corpus.instructions));
  return refused == 0 && diagnostics == 0;
}

bool parseCount(const std::string& v, long long min, long long* out) {
  char* end = nullptr;
  const long long n = std::strtoll(v.c_str(), &end, 10);
  if (v.empty() || *end || n < min) return false;
  *out = n;
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  long long routes = 20000, per_route = 20, english_routes = -1, repetitions = 7;
  long long seed = ril_bench::RouteGenerator::kDefaultSeed;
  std::string lexicon_path = RIL_DEFAULT_LEXICON;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const auto value = [&]() -> std::string { return i + 1 < argc ? argv[++i] : ""; };
    bool ok = true;
    if (arg == "--routes") ok = parseCount(value(), 1, &routes);
    else if (arg == "--instructions-per-route") ok = parseCount(value(), 2, &per_route);
    else if (arg == "--english-routes") ok = parseCount(value(), 0, &english_routes);
    else if (arg == "--repetitions") ok = parseCount(value(), 1, &repetitions);
    else if (arg == "--seed") ok = parseCount(value(), 0, &seed) && seed <= 0xffffffffLL;
    else if (arg == "--lexicon") lexicon_path = value();
    else if (arg == "-h" || arg == "--help") {
      std::cout << kUsage;
      return 0;
    } else {
      std::cerr << "ril_bench: unknown option " << arg << "\n" << kUsage;
      return 2;
    }
    if (!ok) {
      std::cerr << "ril_bench: bad value for " << arg << "\n" << kUsage;
      return 2;
    }
  }
  if (english_routes < 0) english_routes = routes / 10;

  std::optional<Interpreter> interpreter;
  try {
    interpreter.emplace(Lexicon::fromFile(lexicon_path));
  } catch (const LexiconError& e) {
    std::cerr << "ril_bench: bad lexicon: " << e.what() << "\n";
    return 2;
  }
  const Lexicon& lexicon = interpreter->lexicon();

  // The corpus.
  const auto g0 = Clock::now();
  ril_bench::RouteGenerator generator(lexicon, static_cast<uint32_t>(seed));
  Corpus ril, english, fig2_ril, fig2_en;
  ril.texts.reserve(routes);
  for (long long i = 0; i < routes; ++i) ril.texts.push_back(generator.rilRoute(per_route));
  const size_t ril_forms_used = generator.formsUsed();
  for (long long i = 0; i < english_routes; ++i)
    english.texts.push_back(generator.englishRoute(per_route));
  const size_t fig2_copies = std::max<size_t>(1, ril.texts.size() / 20);
  fig2_ril.texts.assign(fig2_copies, ril_bench::kFig2Ril);
  fig2_en.texts.assign(fig2_copies, ril_bench::kFig2English);
  const double gen_s = std::chrono::duration<double>(Clock::now() - g0).count();

  size_t max_bytes = 0;
  for (const auto* c : {&ril, &english})
    for (const std::string& t : c->texts) max_bytes = std::max(max_bytes, t.size());
  if (max_bytes > interpreter->options().max_text_bytes) {
    std::cerr << "ril_bench: a route has " << max_bytes << " bytes, more than the interpreter's "
              << interpreter->options().max_text_bytes << "; use fewer --instructions-per-route\n";
    return 2;
  }

  std::printf("ril_bench: lexicon %s\n", lexicon_path.c_str());
  std::printf("parameters: --routes %lld --instructions-per-route %lld --english-routes %lld "
              "--repetitions %lld --seed %lld\n",
              routes, per_route, english_routes, repetitions, seed);
  std::printf("generated in %.2f s: %zu of %zu RIL argument forms used, %llu draws rejected "
              "by the check and drawn again\n",
              gen_s, ril_forms_used, generator.formCount(),
              static_cast<unsigned long long>(generator.rejected()));
  bool ok = check("RIL", *interpreter, ril, static_cast<uint64_t>(routes * per_route));
  if (english_routes > 0) ok &= check("English", *interpreter, english, 0);  // discourse rules may merge clauses
  ok &= check("Fig. 2 RIL", *interpreter, fig2_ril, 0);
  ok &= check("Fig. 2 English", *interpreter, fig2_en, 0);
  std::printf("\n");

  uint64_t sink = 0;
  const int reps = static_cast<int>(repetitions);
  const auto interpret = [&](const std::string& text) {
    return interpreter->interpret(text).actions.size();
  };
  const auto interpret_fig4 = [&](const std::string& text) {
    const SymbolicRoute route = interpreter->interpret(text);
    return formatFig4(route, lexicon).size();
  };
  report("RIL interpret()", ril, timeRuns(ril, reps, interpret, &sink));
  report("RIL interpret() + formatFig4()", ril, timeRuns(ril, reps, interpret_fig4, &sink));
  if (english_routes > 0) {
    report("English interpret()", english, timeRuns(english, reps, interpret, &sink));
    report("English interpret() + formatFig4()", english,
           timeRuns(english, reps, interpret_fig4, &sink));
  }
  report("Fig. 2 RIL route, interpret()", fig2_ril, timeRuns(fig2_ril, reps, interpret, &sink));
  report("Fig. 2 English route, interpret()", fig2_en, timeRuns(fig2_en, reps, interpret, &sink));
  std::printf("(checksum %llu)\n", static_cast<unsigned long long>(sink));
  if (!ok) {
    std::printf("WARNING: the corpus is not entirely valid (see the diagnostics above)\n");
    return 1;
  }
  return 0;
}
