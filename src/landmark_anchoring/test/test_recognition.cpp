// Recognition on images the simulator's renderer makes of the miniature city, judged with the
// world's ground truth: every landmark of CITY.md seen from its street at distances along the
// block (city_views.h), per feature class precision and recall >= 0.95, the 3-D position of
// every correct percept within 5 % of its distance, confusions between logos as a matrix.
//
// A percept is correct when the world shows a landmark of its name under its pixel (ray cast
// through the scene's boxes); its position error is the distance from its stereo position to
// that surface point. Recall counts the viewpoints whose target is recognised (a correct
// percept on the target itself). Weak candidates are not recognitions and count for neither.
// The figures are printed (and written to $ANCHORING_REPORT if set): docs/benchmarks.md
// quotes them. Built with GALLIUM_DRIVER defined, the test renders with that Mesa driver
// (anchoring_recognition_softpipe_test). The light and the camera are the world file's and
// exact unless $ANCHORING_LIGHT_SEED (a run's light drawn from it, ode_humanoid_sim's
// LightOptions), $ANCHORING_PIXEL_NOISE (grey levels) or $ANCHORING_EXPOSURE (a gain) say
// otherwise: bench/recognition_lights.py measures with them. $ANCHORING_MODELS_DIR replaces the
// package's models (tests/pytest/test_add_landmark.py: models made from photos).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "city_views.h"
#include "landmark_anchoring/lexicon_models.h"
#include "landmark_anchoring/recognition.h"

namespace landmark_anchoring {
namespace {

using namespace landmark_anchoring::testing;

struct ClassStats {
  int targets = 0, found = 0;       // recall
  int percepts = 0, correct = 0;    // precision
  std::vector<double> rel_errors;   // position error / distance of correct percepts
  std::vector<double> distances;
  std::vector<std::string> misses, false_positives, far_off;
};

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(q * (v.size() - 1) + 0.5))];
}

class RecognitionTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
#ifdef GALLIUM_DRIVER
    setenv("GALLIUM_DRIVER", GALLIUM_DRIVER, 1);  // before the first rendering in the process
#endif
    const char* models = std::getenv("ANCHORING_MODELS_DIR");
    library_ = new ModelLibrary(loadLexiconModels(RIL_LEXICON, models ? models : ANCHORING_MODELS));
  }
  static void TearDownTestSuite() {
    delete library_;
    library_ = nullptr;
  }
  static ModelLibrary* library_;
};
ModelLibrary* RecognitionTest::library_ = nullptr;

const char* classOf(const ModelLibrary& lib, const std::string& name) {
  const AppearanceModel* m = lib.find(name);
  return m ? toString(m->feature_class) : "?";
}

TEST_F(RecognitionTest, EveryLandmarkFromItsStreetPerClassPrecisionRecallAndPosition) {
  const std::vector<View> views = cityViews();
  ASSERT_GT(views.size(), 200u);
  CityCamera camera(320, 240);
  const std::string conditions = setConditionsFromEnvironment(&camera);
  Recognizer rec(*library_);
  const Judge judge;
  std::map<std::string, ClassStats> stats;  // by feature class
  const std::vector<std::string> logos = {"KarStadt", "Lidl", "BurgerKing", "McDonalds", "Saturn"};
  std::map<std::string, std::map<std::string, int>> confusion;  // target logo -> recognised logo / "none"
  int skipped = 0;
  for (const View& v : views) {
    // The viewpoint must show its target at the image centre (nothing in between).
    const StereoFrame frame = camera.shoot(v.pose);
    const Hit centre = judge.cast(v.pose, frame.camera, frame.camera.cx, frame.camera.cy);
    if (centre.model != v.target_model) {
      ++skipped;
      ADD_FAILURE() << v.label << ": the viewpoint does not see its target (" << centre.model << ")";
      continue;
    }
    const std::string target_class = classOf(*library_, v.target);
    ClassStats& ts = stats[target_class];
    ++ts.targets;
    bool found = false;
    std::set<std::string> logo_hits;
    for (const Percept& p : rec.recognise(frame)) {
      if (p.weak) continue;
      ClassStats& ps = stats[toString(p.feature_class)];
      ++ps.percepts;
      const Hit hit = judge.cast(v.pose, frame.camera, p.pixel.x, p.pixel.y);
      if (std::getenv("ANCHORING_VERBOSE"))
        std::printf("  percept %-14s %s conf %.2f hue %.2f sift %.0f size %.3f%s shape %.2f texture %.2f | %s\n", p.name.c_str(),
                    hit.landmark == p.name ? "ok   " : "FALSE", p.confidence, p.knoxel[kHueCorrelation], p.knoxel[kSiftMatches],
                    p.knoxel[kSize], p.truncated ? "(cut)" : "", p.knoxel[kShapeMatch], p.knoxel[kTextureMatch], v.label.c_str());
      char buf[300];
      if (hit.landmark != p.name) {
        std::snprintf(buf, sizeof buf, "%s: %s at (%.0f, %.0f) shows %s (%s), conf %.2f", v.label.c_str(), p.name.c_str(),
                      p.pixel.x, p.pixel.y, hit.landmark.empty() ? "no landmark" : hit.landmark.c_str(), hit.model.c_str(),
                      p.confidence);
        ps.false_positives.push_back(buf);
        if (hit.model == v.target_model && p.feature_class == FeatureClass::kSymbol) logo_hits.insert(p.name);
        continue;
      }
      ++ps.correct;
      const double rel = p.localised ? (p.position - hit.point).norm() / hit.range : 1.0;
      ps.rel_errors.push_back(rel);
      ps.distances.push_back(hit.range);
      if (rel > 0.05) {
        std::snprintf(buf, sizeof buf, "%s: %s at %.2f m off by %.1f %% (pixel (%.0f, %.0f) on %s; stereo at %.2f m)",
                      v.label.c_str(), p.name.c_str(), hit.range, 100 * rel, p.pixel.x, p.pixel.y, hit.model.c_str(),
                      p.distance);
        ps.far_off.push_back(buf);
      }
      if (hit.model == v.target_model) {
        found = true;
        if (p.feature_class == FeatureClass::kSymbol) logo_hits.insert(p.name);
      }
    }
    if (found) ++ts.found;
    else ts.misses.push_back(v.label);
    if (std::find(logos.begin(), logos.end(), v.target) != logos.end()) {
      if (logo_hits.empty()) ++confusion[v.target]["none"];
      for (const std::string& h : logo_hits) ++confusion[v.target][h];
    }
  }
  EXPECT_EQ(skipped, 0);

  // Report.
  std::ostringstream r;
  const char* driver = std::getenv("GALLIUM_DRIVER");
  r << "Renderer: Mesa " << (driver ? driver : "default (llvmpipe)") << "; " << conditions << "\n\n";
  r << "| class | viewpoints | recognised | recall | percepts | correct | precision | distance m (min-max) | "
       "position error % median | p95 | max |\n|---|---|---|---|---|---|---|---|---|---|---|\n";
  char buf[400];
  for (const char* c : {"Symbol", "Color", "Shape", "Texture"}) {
    const ClassStats& s = stats[c];
    const double recall = s.targets ? double(s.found) / s.targets : 0, precision = s.percepts ? double(s.correct) / s.percepts : 0;
    std::snprintf(buf, sizeof buf, "| %s | %d | %d | %.3f | %d | %d | %.3f | %.2f-%.2f | %.2f | %.2f | %.2f |\n", c, s.targets,
                  s.found, recall, s.percepts, s.correct, precision,
                  s.distances.empty() ? 0 : *std::min_element(s.distances.begin(), s.distances.end()),
                  s.distances.empty() ? 0 : *std::max_element(s.distances.begin(), s.distances.end()),
                  100 * percentile(s.rel_errors, 0.5), 100 * percentile(s.rel_errors, 0.95), 100 * percentile(s.rel_errors, 1.0));
    r << buf;
  }
  r << "\nLogo confusions (rows: the logo in view; columns: what was recognised on it):\n\n| in view |";
  for (const std::string& l : logos) r << " " << l << " |";
  r << " none |\n|---|";
  for (size_t i = 0; i <= logos.size(); ++i) r << "---|";
  r << "\n";
  for (const std::string& t : logos) {
    r << "| " << t << " |";
    for (const std::string& l : logos) r << " " << confusion[t][l] << " |";
    r << " " << confusion[t]["none"] << " |\n";
  }
  std::printf("%s\n", r.str().c_str());
  if (const char* path = std::getenv("ANCHORING_REPORT")) std::ofstream(path) << r.str();

  for (const char* c : {"Symbol", "Color", "Shape", "Texture"}) {
    const ClassStats& s = stats[c];
    ASSERT_GT(s.targets, 0) << c;
    EXPECT_GE(double(s.found) / s.targets, 0.95) << c << " recall";
    EXPECT_GE(s.percepts ? double(s.correct) / s.percepts : 0.0, 0.95) << c << " precision";
    EXPECT_TRUE(s.far_off.empty()) << c << ": " << s.far_off.size() << " correct percepts off by more than 5 %";
    for (const std::string& m : s.misses) std::printf("  miss [%s] %s\n", c, m.c_str());
    for (const std::string& m : s.false_positives) std::printf("  false [%s] %s\n", c, m.c_str());
    for (const std::string& m : s.far_off) std::printf("  far [%s] %s\n", c, m.c_str());
  }
  for (const std::string& t : logos)
    for (const std::string& l : logos) {
      if (l != t) {
        EXPECT_EQ(confusion[t][l], 0) << t << " recognised as " << l;
      }
    }
}

}  // namespace
}  // namespace landmark_anchoring
