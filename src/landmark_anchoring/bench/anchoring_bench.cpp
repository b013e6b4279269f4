// anchoring_bench: per stereo frame processing time of the anchoring pipeline (recognition of
// every feature class + stereo localisation + anchoring), single thread, on the frames of the
// recognition test (every landmark of CITY.md from its street, test/city_views.h) rendered by
// the simulator's renderer at the given sizes. Not a test: prints figures.
//   anchoring_bench [--repetitions N] [--size WxH]...   (default: 5 repetitions, 320x240 640x480)
#include <opencv2/core.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "../test/city_views.h"
#include "landmark_anchoring/anchoring.h"
#include "landmark_anchoring/lexicon_models.h"
#include "landmark_anchoring/recognition.h"

using namespace landmark_anchoring;
using namespace landmark_anchoring::testing;

namespace {

double pct(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(q * (v.size() - 1) + 0.5))];
}

}  // namespace

int main(int argc, char** argv) {
  int reps = 5;
  std::vector<std::pair<int, int>> sizes;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--repetitions") reps = std::atoi(argv[i + 1]);
    else if (a == "--size") {
      int w, h;
      if (std::sscanf(argv[i + 1], "%dx%d", &w, &h) == 2) sizes.emplace_back(w, h);
    } else {
      std::fprintf(stderr, "usage: %s [--repetitions N] [--size WxH]...\n", argv[0]);
      return 2;
    }
  }
  if (sizes.empty()) sizes = {{320, 240}, {640, 480}};
  cv::setNumThreads(1);
  const ModelLibrary lib = loadLexiconModels(RIL_LEXICON, ANCHORING_MODELS);
  const std::vector<View> views = cityViews();
  std::printf("%zu frames (every landmark of CITY.md from its street), %d repetitions, single thread\n", views.size(), reps);
  for (const auto& [w, h] : sizes) {
    CityCamera camera(w, h);
    std::vector<StereoFrame> frames;
    for (const View& v : views) frames.push_back(camera.shoot(v.pose));
    Recognizer rec(lib);
    AnchorManager anchors;
    std::vector<double> total, recog, symbol, color, shape, texture, anchor_ms;
    size_t percepts = 0;
    for (int r = 0; r < reps + 1; ++r) {
      for (size_t i = 0; i < frames.size(); ++i) {
        StereoFrame& f = frames[i];
        f.time = (r * frames.size() + i) * 0.1;
        const auto t0 = std::chrono::steady_clock::now();
        const std::vector<Percept> ps = rec.recognise(f);
        const auto t1 = std::chrono::steady_clock::now();
        anchors.update(ps, f);
        const auto t2 = std::chrono::steady_clock::now();
        if (r == 0) continue;  // warm-up
        percepts += ps.size();
        const double a = std::chrono::duration<double, std::milli>(t1 - t0).count();
        const double b = std::chrono::duration<double, std::milli>(t2 - t1).count();
        total.push_back(a + b);
        recog.push_back(a);
        anchor_ms.push_back(b);
        symbol.push_back(rec.timing().symbol_ms);
        color.push_back(rec.timing().color_ms);
        shape.push_back(rec.timing().shape_ms);
        texture.push_back(rec.timing().texture_ms);
      }
    }
    std::printf("\n%dx%d: %.1f percepts per frame\n", w, h, double(percepts) / total.size());
    std::printf("| stage | median ms | p90 ms | p99 ms | max ms |\n|---|---|---|---|---|\n");
    const std::vector<std::pair<const char*, std::vector<double>*>> rows = {
        {"whole frame", &total}, {"recognition", &recog}, {"  Symbol", &symbol}, {"  Color", &color},
        {"  Shape", &shape},     {"  Texture", &texture}, {"anchoring", &anchor_ms}};
    for (const auto& [name, v] : rows)
      std::printf("| %s | %.2f | %.2f | %.2f | %.2f |\n", name, pct(*v, 0.5), pct(*v, 0.9), pct(*v, 0.99), pct(*v, 1.0));
  }
  return 0;
}
