// roundtrip_bench_node: wall-clock round trip of ril_interpreter_node, from publishing a route
// on `route` to receiving its SymbolicRoute on `symbolic_route` (both relative: run it in the
// interpreter's namespace, launch/roundtrip_bench.launch). One route in flight at a time;
// each text is unique (a trailing RIL comment with its number), so a reply is matched to its
// request by SymbolicRoute.text and stale or latched replies are ignored.
//
// Private parameters:
//   ~count (1000)      measured round trips, after
//   ~warmup (50)       round trips that are not measured
//   ~timeout (2.0)     seconds to wait for each reply; a reply not in time is a timeout
//   ~fig2_every (4)    every n-th route is the Fig. 2 route, the others are generated
//   ~instructions_per_route (18)  length of the generated routes (Fig. 2 has 18)
//   ~seed              seed of the route generator (RouteGenerator::kDefaultSeed)
//   ~connect_timeout (30.0)  seconds to wait for the interpreter node to connect
//   ~lexicon           lexicon for the generator (the package's config/lexicon.yaml)
// Prints the figures to stdout and exits (0; 1 if any reply timed out or was refused).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <ros/callback_queue.h>
#include <ros/package.h>
#include <ros/ros.h>
#include <ril_msgs/SymbolicRoute.h>
#include <std_msgs/String.h>

#include "route_corpus.h"

namespace {

using Clock = std::chrono::steady_clock;

double percentile(const std::vector<double>& sorted, double p) {  // nearest rank
  if (sorted.empty()) return 0;
  size_t rank = static_cast<size_t>(std::ceil(p / 100.0 * sorted.size()));
  rank = std::clamp<size_t>(rank, 1, sorted.size());
  return sorted[rank - 1];
}

void printStats(const char* what, std::vector<double> ms) {
  if (ms.empty()) {
    std::printf("  %-10s no round trips\n", what);
    return;
  }
  std::sort(ms.begin(), ms.end());
  double sum = 0;
  for (double v : ms) sum += v;
  std::printf("  %-10s n=%zu  min %.3f  median %.3f  mean %.3f  p90 %.3f  p99 %.3f  max %.3f ms\n",
              what, ms.size(), ms.front(), percentile(ms, 50), sum / ms.size(),
              percentile(ms, 90), percentile(ms, 99), ms.back());
}

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "roundtrip_bench");
  ros::NodeHandle nh, pnh("~");
  const int count = pnh.param("count", 1000);
  const int warmup = pnh.param("warmup", 50);
  const double timeout = pnh.param("timeout", 2.0);
  const int fig2_every = pnh.param("fig2_every", 4);
  const int per_route = pnh.param("instructions_per_route", 18);
  const int seed = pnh.param("seed", static_cast<int>(ril_bench::RouteGenerator::kDefaultSeed));
  const double connect_timeout = pnh.param("connect_timeout", 30.0);
  const std::string lexicon_path = pnh.param<std::string>(
      "lexicon", ros::package::getPath("ril_interpreter") + "/config/lexicon.yaml");
  if (count <= 0 || warmup < 0 || timeout <= 0 || per_route < 2) {
    ROS_FATAL("~count must be > 0, ~warmup >= 0, ~timeout > 0, ~instructions_per_route >= 2");
    return 2;
  }

  // The routes, made before any timing.
  std::vector<std::string> texts;
  std::vector<bool> is_fig2;
  try {
    const ril_interpreter::Lexicon lexicon = ril_interpreter::Lexicon::fromFile(lexicon_path);
    ril_bench::RouteGenerator generator(lexicon, static_cast<uint32_t>(seed));
    for (int i = 0; i < warmup + count; ++i) {
      const bool fig2 = fig2_every > 0 && i % fig2_every == 0;
      texts.push_back((fig2 ? std::string(ril_bench::kFig2Ril) : generator.rilRoute(per_route)) +
                      "# roundtrip_bench " + std::to_string(i) + "\n");
      is_fig2.push_back(fig2);
    }
  } catch (const std::exception& e) {
    ROS_FATAL("cannot make the routes: %s", e.what());
    return 2;
  }

  const std::string* expected = nullptr;  // the text whose reply is awaited
  bool received = false, executable = false;
  Clock::time_point received_at;
  uint64_t stray = 0;
  ros::Publisher pub = nh.advertise<std_msgs::String>("route", 10);
  ros::Subscriber sub = nh.subscribe<ril_msgs::SymbolicRoute>(
      "symbolic_route", 10,
      [&](const ril_msgs::SymbolicRoute::ConstPtr& msg) {
        const Clock::time_point now = Clock::now();
        if (expected && !received && msg->text == *expected) {
          received = true;
          received_at = now;
          executable = msg->executable;
        } else {
          ++stray;  // the latched reply of an earlier route, or one that came too late
        }
      },
      ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay());

  // Both connections up before the first route.
  const Clock::time_point connect_deadline =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(connect_timeout));
  while (ros::ok() && (pub.getNumSubscribers() == 0 || sub.getNumPublishers() == 0)) {
    if (Clock::now() > connect_deadline) {
      ROS_FATAL("no connection to %s / from %s within %.0f s (is ril_interpreter_node running?)",
                pub.getTopic().c_str(), sub.getTopic().c_str(), connect_timeout);
      return 2;
    }
    ros::getGlobalCallbackQueue()->callAvailable(ros::WallDuration(0.01));
  }
  ros::WallDuration(0.2).sleep();
  ros::getGlobalCallbackQueue()->callAvailable();  // drop the latched reply, if any
  std::printf("roundtrip_bench: %s -> %s, %d warm-up + %d measured routes (every %d-th the Fig. 2 "
              "route, else %d generated instructions; seed %d), timeout %.1f s\n",
              pub.getTopic().c_str(), sub.getTopic().c_str(), warmup, count, fig2_every,
              per_route, seed, timeout);
  std::fflush(stdout);

  std::vector<double> all_ms, fig2_ms, generated_ms;
  int timeouts = 0, refused = 0;
  const auto wait = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout));
  for (size_t i = 0; i < texts.size() && ros::ok(); ++i) {
    std_msgs::String msg;
    msg.data = texts[i];
    expected = &texts[i];
    received = false;
    const Clock::time_point sent_at = Clock::now();
    pub.publish(msg);
    const Clock::time_point deadline = sent_at + wait;
    while (!received && ros::ok()) {
      const Clock::time_point now = Clock::now();
      if (now >= deadline) break;
      const double left = std::chrono::duration<double>(deadline - now).count();
      ros::getGlobalCallbackQueue()->callAvailable(ros::WallDuration(std::min(left, 0.1)));
    }
    expected = nullptr;
    const bool measured = static_cast<int>(i) >= warmup;
    if (!received) {
      if (measured) ++timeouts;
      ROS_WARN("no reply to route %zu within %.1f s", i, timeout);
      continue;
    }
    if (!measured) continue;
    if (!executable) ++refused;
    const double ms = std::chrono::duration<double, std::milli>(received_at - sent_at).count();
    all_ms.push_back(ms);
    (is_fig2[i] ? fig2_ms : generated_ms).push_back(ms);
  }

  std::printf("round trip, publish on %s -> SymbolicRoute received:\n", pub.getTopic().c_str());
  printStats("all", all_ms);
  printStats("Fig. 2", fig2_ms);
  printStats("generated", generated_ms);
  std::printf("  timeouts %d of %d, refused routes %d, stray replies %llu\n", timeouts, count,
              refused, static_cast<unsigned long long>(stray));
  std::fflush(stdout);
  ros::shutdown();
  return timeouts || refused ? 1 : 0;
}
