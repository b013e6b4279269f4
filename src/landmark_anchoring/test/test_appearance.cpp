// Appearance models: every landmark of the lexicon resolves to a model file of its class, the
// descriptors in the files are what this library computes from the model images, bad files
// are refused naming the file and the fault.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

#include "landmark_anchoring/appearance.h"
#include "landmark_anchoring/conceptual_space.h"
#include "landmark_anchoring/lexicon_models.h"

namespace landmark_anchoring {
namespace {

TEST(Appearance, EveryLexiconLandmarkHasAModelOfItsClass) {
  const ModelLibrary lib = loadLexiconModels(RIL_LEXICON, ANCHORING_MODELS);
  ASSERT_EQ(lib.models().size(), 11u);  // the lexicon's landmarks, Street included
  for (const char* name : {"TownHall", "KarStadt", "Lidl", "BurgerKing", "Parking", "RailwayStation", "McDonalds",
                           "Saturn", "Building", "CrossRoads"}) {
    const AppearanceModel* m = lib.find(name);
    ASSERT_NE(m, nullptr) << name;
    EXPECT_TRUE(m->recognise) << name;
    EXPECT_FALSE(m->image.empty()) << name;
    double sum = 0;
    for (float v : m->hue_histogram) sum += v;
    EXPECT_NEAR(sum, m->feature_class == FeatureClass::kTexture ? sum : 1.0, 1e-4) << name;
  }
  EXPECT_EQ(lib.ofClass(FeatureClass::kSymbol).size(), 5u);
  EXPECT_EQ(lib.ofClass(FeatureClass::kShape).size(), 2u);
  EXPECT_EQ(lib.ofClass(FeatureClass::kColor).size(), 2u);  // Street is not recognised
  EXPECT_EQ(lib.ofClass(FeatureClass::kTexture).size(), 1u);
  EXPECT_FALSE(lib.find("Street")->recognise);
}

TEST(Appearance, StoredHueHistogramsAreWhatThisLibraryComputes) {
  const ModelLibrary lib = loadLexiconModels(RIL_LEXICON, ANCHORING_MODELS);
  for (const AppearanceModel* m : lib.ofClass(FeatureClass::kSymbol)) {
    cv::Mat hsv;
    cv::cvtColor(m->image, hsv, cv::COLOR_BGR2HSV);
    const HueHistogram h = hueHistogram(hsv);
    for (int i = 0; i < kHueBins; ++i) EXPECT_NEAR(h[i], m->hue_histogram[i], 1e-6) << m->name << " bin " << i;
    EXPECT_GT(correlation(h, m->hue_histogram), 0.999);
    // The dominant hue's bin is the histogram's peak.
    const int peak = static_cast<int>(std::max_element(h.begin(), h.end()) - h.begin());
    EXPECT_EQ(peak, m->dominant_hue * kHueBins / 180) << m->name;
  }
  // The logos' hues are far apart: no logo's histogram correlates well with another's.
  const auto logos = lib.ofClass(FeatureClass::kSymbol);
  for (size_t i = 0; i < logos.size(); ++i)
    for (size_t j = i + 1; j < logos.size(); ++j)
      EXPECT_LT(correlation(logos[i]->hue_histogram, logos[j]->hue_histogram), 0.5)
          << logos[i]->name << " / " << logos[j]->name;
}

TEST(Appearance, StoredSiftPointsAreTheLogosOwn) {
  const ModelLibrary lib = loadLexiconModels(RIL_LEXICON, ANCHORING_MODELS);
  cv::Ptr<cv::SIFT> sift = cv::SIFT::create(0, 3, 0.03, 10, 1.6);
  for (const AppearanceModel* m : lib.ofClass(FeatureClass::kSymbol)) {
    ASSERT_GE(m->keypoints.size(), 100u) << m->name;
    cv::Mat gray, desc;
    cv::cvtColor(m->image, gray, cv::COLOR_BGR2GRAY);
    std::vector<cv::KeyPoint> kps = m->keypoints;
    sift->compute(gray, kps, desc);
    ASSERT_EQ(desc.rows, m->descriptors.rows) << m->name;
    EXPECT_LT(cv::norm(desc, m->descriptors, cv::NORM_INF), 1.0) << m->name;  // descriptor entries are 0..255
  }
}

TEST(Appearance, ShapeAndTextureModelsDescribeOpenings) {
  const ModelLibrary lib = loadLexiconModels(RIL_LEXICON, ANCHORING_MODELS);
  const AppearanceModel* th = lib.find("TownHall");
  const AppearanceModel* rs = lib.find("RailwayStation");
  const AppearanceModel* b = lib.find("Building");
  // The town hall: six arched windows, a door and the name board; the station: three big arched
  // windows and its sign.
  EXPECT_EQ(th->openings.size(), 8u);
  EXPECT_EQ(rs->openings.size(), 4u);
  int th_arches = 0, rs_arches = 0;
  for (const Opening& o : th->openings) th_arches += o.outline.size() > 8 && o.width < 0.07 && o.height > 0.15;
  for (const Opening& o : rs->openings) rs_arches += o.outline.size() > 8 && o.width > 0.18 && o.height > 0.35;
  EXPECT_EQ(th_arches, 6);
  EXPECT_EQ(rs_arches, 3);
  EXPECT_GT(b->window_width_m[1], b->window_width_m[0]);
  EXPECT_GT(b->window_height_m[0], 0.05);
  EXPECT_LT(b->dark_ratio, 0.6);
  EXPECT_LT(b->wall_sat_max, th->wall_lo[1] + 15);  // plain plaster is less saturated than the town hall's stone
}

class BadModel : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("anchoring_bad_model_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  void write(const std::string& name, const std::string& text) { std::ofstream(dir_ / name) << text; }
  std::string what(const std::string& appearance) {
    try {
      ModelLibrary::loadModel(dir_.string(), appearance);
    } catch (const ModelError& e) {
      EXPECT_NE(std::string(e.what()).find(appearance + ".yml"), std::string::npos) << e.what();
      return e.reason();
    }
    return "";
  }
  std::filesystem::path dir_;
};

TEST_F(BadModel, RefusedNamingTheFileAndTheFault) {
  EXPECT_NE(what("nothing").find("no model file"), std::string::npos);
  write("a.yml", "%YAML:1.0\n---\nname: A\n");
  EXPECT_NE(what("a").find("missing field 'appearance'"), std::string::npos);
  write("b.yml", "%YAML:1.0\n---\nname: B\nappearance: c\n");
  EXPECT_NE(what("b").find("appearance is 'c'"), std::string::npos);
  write("d.yml", "%YAML:1.0\n---\nname: D\nappearance: d\nfeature_class: Smell\n");
  EXPECT_NE(what("d").find("unknown feature_class 'Smell'"), std::string::npos);
  write("e.yml", "%YAML:1.0\n---\nname: E\nappearance: e\nfeature_class: Color\ndefinite: 1\nrecognise: 1\n"
                 "hue_bins: 30\nhue_histogram: [1, 2]\n");
  EXPECT_NE(what("e").find("'hue_histogram' must be a"), std::string::npos);
  write("f.yml", "not: [a yaml");
  EXPECT_FALSE(what("f").empty());
}

TEST(ConceptualSpace, GroundingAndSensorModel) {
  const ModelLibrary lib = loadLexiconModels(RIL_LEXICON, ANCHORING_MODELS);
  const AppearanceModel* k = lib.find("KarStadt");
  const ConceptRegion g = groundPredicate(*k);
  EXPECT_EQ(g.predicate, "KarStadt");
  Measurement m;
  m.model = k;
  m.hue_correlation = 0.9;
  m.sift_inliers = 40;
  m.size_m = k->size_m[0];
  const Knoxel x = sensorModel(m);
  EXPECT_EQ(x[kSiftMatches], 40);
  EXPECT_FALSE(x.has(kShapeMatch));
  EXPECT_NEAR(g.membership(x), 1.0, 1e-9);
  m.sift_inliers = 3;  // too few matched points: far outside g(KarStadt)
  EXPECT_LT(g.membership(sensorModel(m)), 0.05);
  m.sift_inliers = 40;
  m.hue_correlation = 0.1;  // another colour
  EXPECT_LT(g.membership(sensorModel(m)), 0.1);
  m.hue_correlation = 0.9;
  m.size_m = 3 * k->size_m[0];  // far too big for the logo
  EXPECT_LT(g.membership(sensorModel(m)), 0.01);
  m.size_m = 0.3 * k->size_m[0];  // too small, unless the region is cut by the image border
  EXPECT_LT(g.membership(sensorModel(m)), 0.01);
  EXPECT_NEAR(g.membership(sensorModel(m), true), 1.0, 1e-9);
  // Distances between knoxels: 0 to itself, grows with the difference.
  Knoxel a = x, b = x;
  EXPECT_EQ(knoxelDistance(a, b), 0.0);
  b[kHueCorrelation] = 0.5;
  const double d1 = knoxelDistance(a, b);
  b[kHueCorrelation] = 0.1;
  EXPECT_GT(knoxelDistance(a, b), d1);
}

}  // namespace
}  // namespace landmark_anchoring
