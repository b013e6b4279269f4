// Appearance models of the lexicon's landmarks (ROS-free): the files that
// scripts/make_models.py makes from the city's procedural generator, one per `appearance`
// name of the lexicon (models/<appearance>.yml and its images).
#pragma once

#include <array>
#include <opencv2/core.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace landmark_anchoring {

// The paper's feature classes of landmarks (lexicon, Fig. 4).
enum class FeatureClass { kShape, kColor, kSymbol, kTexture };
const char* toString(FeatureClass c);                      // "Shape", ...
bool featureClassFromString(const std::string& s, FeatureClass* c);

constexpr int kHueBins = 30;  // 6 OpenCV hue units (0..179) a bin
using HueHistogram = std::array<float, kHueBins>;

// The hue histogram of the pixels of an HSV image (CV_8UC3, OpenCV ranges) that are in
// `mask` (empty: all) and at least `sat_min` saturated and `val_min` bright; circularly
// smoothed [1 2 1] / 4 and normalised to sum 1 (all zero if no pixel counts). The same as
// make_models.py's hue_histogram().
HueHistogram hueHistogram(const cv::Mat& hsv, const cv::Mat& mask = {}, int sat_min = 60, int val_min = 40);
// Pearson correlation of two histograms (cv::HISTCMP_CORREL), in [-1, 1].
double correlation(const HueHistogram& a, const HueHistogram& b);

class ModelError : public std::runtime_error {
 public:
  ModelError(const std::string& file, const std::string& reason)
      : std::runtime_error(file + ": " + reason), file_(file), reason_(reason) {}
  const std::string& file() const { return file_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string file_, reason_;
};

// An opening of a facade's wall (window, door): its outline, metres in the facade
// (x right from the left edge, z up from the bottom).
struct Opening {
  std::vector<cv::Point2f> outline;
  float width = 0, height = 0;  // m
};

struct AppearanceModel {
  std::string name;        // lexicon name: KarStadt, CrossRoads, ...
  std::string appearance;  // the lexicon's appearance name: karstadt
  std::string file;        // the model file it came from
  FeatureClass feature_class = FeatureClass::kShape;
  bool definite = true;
  bool recognise = true;   // false: kept for the lexicon only (Street)
  HueHistogram hue_histogram{};
  cv::Vec2d size_m{0, 0};  // physical size: logo w h, patch side, facade w h

  // Symbol: the logo image (BGR) and its SIFT keypoints and descriptors.
  cv::Mat image;
  int dominant_hue = 0;
  std::vector<cv::KeyPoint> keypoints;
  cv::Mat descriptors;  // CV_32F, one row per keypoint
  // Color: hue band and saturation / brightness floor of the patch colour.
  int hue_centre = 0, hue_tolerance = 0, sat_min = 0, val_min = 0;
  bool on_ground = false;
  // Shape: HSV box of the wall colour, the wall's openings.
  cv::Vec3i wall_lo{0, 0, 0}, wall_hi{0, 0, 0};
  std::vector<Opening> openings;
  // Texture: wall saturation ceiling, window / wall brightness, window sizes (m).
  int wall_sat_max = 0;
  double dark_ratio = 0;
  cv::Vec2d window_width_m{0, 0}, window_height_m{0, 0};
};

class ModelLibrary {
 public:
  // Loads dir/<appearance>.yml for each appearance name. Throws ModelError naming the file
  // and what is wrong (missing file, missing or malformed field, name or class that does not
  // agree with the lexicon's entry when `expect_name` / `expect_class` are given).
  static AppearanceModel loadModel(const std::string& dir, const std::string& appearance);

  void add(AppearanceModel model) { models_.push_back(std::move(model)); }
  // Loads every lexicon landmark's model: (name, class, appearance) triples.
  struct Entry {
    std::string name;
    FeatureClass feature_class;
    std::string appearance;
  };
  static ModelLibrary load(const std::string& dir, const std::vector<Entry>& entries);

  const std::vector<AppearanceModel>& models() const { return models_; }
  const AppearanceModel* find(const std::string& name) const;  // by lexicon name
  std::vector<const AppearanceModel*> ofClass(FeatureClass c) const;  // recognisable ones

 private:
  std::vector<AppearanceModel> models_;
};

}  // namespace landmark_anchoring
