#include "landmark_anchoring/appearance.h"

#include <cmath>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace landmark_anchoring {

const char* toString(FeatureClass c) {
  switch (c) {
    case FeatureClass::kShape: return "Shape";
    case FeatureClass::kColor: return "Color";
    case FeatureClass::kSymbol: return "Symbol";
    case FeatureClass::kTexture: return "Texture";
  }
  return "?";
}

bool featureClassFromString(const std::string& s, FeatureClass* c) {
  for (FeatureClass k : {FeatureClass::kShape, FeatureClass::kColor, FeatureClass::kSymbol, FeatureClass::kTexture})
    if (s == toString(k)) {
      *c = k;
      return true;
    }
  return false;
}

HueHistogram hueHistogram(const cv::Mat& hsv, const cv::Mat& mask, int sat_min, int val_min) {
  CV_Assert(hsv.type() == CV_8UC3 && (mask.empty() || (mask.type() == CV_8UC1 && mask.size() == hsv.size())));
  std::array<double, kHueBins> counts{};
  for (int y = 0; y < hsv.rows; ++y) {
    const uint8_t* p = hsv.ptr<uint8_t>(y);
    const uint8_t* m = mask.empty() ? nullptr : mask.ptr<uint8_t>(y);
    for (int x = 0; x < hsv.cols; ++x, p += 3) {
      if ((m && !m[x]) || p[1] < sat_min || p[2] < val_min) continue;
      counts[std::min(kHueBins - 1, p[0] * kHueBins / 180)] += 1;
    }
  }
  HueHistogram h{};
  double total = 0;
  for (int i = 0; i < kHueBins; ++i) {
    const double s = (counts[(i + kHueBins - 1) % kHueBins] + 2 * counts[i] + counts[(i + 1) % kHueBins]) / 4;
    h[i] = static_cast<float>(s);
    total += s;
  }
  if (total > 0)
    for (float& v : h) v = static_cast<float>(v / total);
  return h;
}

double correlation(const HueHistogram& a, const HueHistogram& b) {
  double ma = 0, mb = 0;
  for (int i = 0; i < kHueBins; ++i) ma += a[i], mb += b[i];
  ma /= kHueBins;
  mb /= kHueBins;
  double num = 0, da = 0, db = 0;
  for (int i = 0; i < kHueBins; ++i) {
    num += (a[i] - ma) * (b[i] - mb);
    da += (a[i] - ma) * (a[i] - ma);
    db += (b[i] - mb) * (b[i] - mb);
  }
  const double den = std::sqrt(da * db);
  return den > 1e-12 ? num / den : 0.0;
}

namespace {

class Reader {
 public:
  Reader(const std::string& file) : file_(file) {
    try {
      if (!fs_.open(file, cv::FileStorage::READ)) throw ModelError(file, "cannot open the model file");
    } catch (const cv::Exception& e) {
      throw ModelError(file, std::string("malformed model file: ") + e.what());
    }
  }
  cv::FileNode node(const std::string& key) const {
    cv::FileNode n = fs_[key];
    if (n.empty() || n.isNone()) throw ModelError(file_, "missing field '" + key + "'");
    return n;
  }
  bool has(const std::string& key) const { return !fs_[key].empty() && !fs_[key].isNone(); }
  std::string str(const std::string& key) const {
    cv::FileNode n = node(key);
    if (!n.isString()) throw ModelError(file_, "field '" + key + "' must be a string");
    return n.string();
  }
  double real(const std::string& key) const {
    cv::FileNode n = node(key);
    if (!n.isReal() && !n.isInt()) throw ModelError(file_, "field '" + key + "' must be a number");
    return n.real();
  }
  int integer(const std::string& key) const { return static_cast<int>(std::lround(real(key))); }
  cv::Mat mat(const std::string& key, int rows, int cols) const {
    cv::Mat m;
    try {
      node(key) >> m;
    } catch (const cv::Exception&) {
      throw ModelError(file_, "field '" + key + "' must be a matrix");
    }
    if (m.empty() || (rows > 0 && m.rows != rows) || (cols > 0 && m.cols != cols))
      throw ModelError(file_, "field '" + key + "' must be a " + (rows > 0 ? std::to_string(rows) : "N") + " x " +
                                  (cols > 0 ? std::to_string(cols) : "N") + " matrix");
    cv::Mat d;
    m.convertTo(d, CV_64F);
    return d;
  }
  cv::Mat image(const std::string& key, const std::string& dir) const {
    const std::string path = (std::filesystem::path(dir) / str(key)).string();
    cv::Mat img = cv::imread(path, cv::IMREAD_COLOR);
    if (img.empty()) throw ModelError(file_, "cannot read the image '" + path + "' of field '" + key + "'");
    return img;
  }
  std::vector<Opening> openings() const {
    std::vector<Opening> out;
    const int n = integer("window_count");
    for (int k = 0; k < n; ++k) {
      const cv::Mat m = mat("window_" + std::to_string(k), 0, 2);
      Opening o;
      float x0 = 1e9f, x1 = -1e9f, z0 = 1e9f, z1 = -1e9f;
      for (int i = 0; i < m.rows; ++i) {
        const cv::Point2f p(static_cast<float>(m.at<double>(i, 0)), static_cast<float>(m.at<double>(i, 1)));
        o.outline.push_back(p);
        x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), z0 = std::min(z0, p.y), z1 = std::max(z1, p.y);
      }
      o.width = x1 - x0;
      o.height = z1 - z0;
      out.push_back(std::move(o));
    }
    return out;
  }

 private:
  std::string file_;
  cv::FileStorage fs_;
};

cv::Vec2d vec2(const cv::Mat& m) { return {m.at<double>(0, 0), m.at<double>(0, 1)}; }
cv::Vec3i vec3i(const cv::Mat& m) {
  return {static_cast<int>(m.at<double>(0, 0)), static_cast<int>(m.at<double>(0, 1)), static_cast<int>(m.at<double>(0, 2))};
}

}  // namespace

AppearanceModel ModelLibrary::loadModel(const std::string& dir, const std::string& appearance) {
  const std::string file = (std::filesystem::path(dir) / (appearance + ".yml")).string();
  if (!std::filesystem::exists(file)) throw ModelError(file, "no model file for appearance '" + appearance + "'");
  Reader r(file);
  AppearanceModel m;
  m.file = file;
  m.name = r.str("name");
  m.appearance = r.str("appearance");
  if (m.appearance != appearance)
    throw ModelError(file, "appearance is '" + m.appearance + "', expected '" + appearance + "'");
  const std::string cls = r.str("feature_class");
  if (!featureClassFromString(cls, &m.feature_class))
    throw ModelError(file, "unknown feature_class '" + cls + "' (Shape, Color, Symbol or Texture)");
  m.definite = r.integer("definite") != 0;
  m.recognise = r.integer("recognise") != 0;
  if (r.integer("hue_bins") != kHueBins)
    throw ModelError(file, "hue_bins must be " + std::to_string(kHueBins));
  const cv::Mat hist = r.mat("hue_histogram", 1, kHueBins);
  for (int i = 0; i < kHueBins; ++i) m.hue_histogram[i] = static_cast<float>(hist.at<double>(0, i));
  m.size_m = vec2(r.mat("size_m", 1, 2));
  if (!m.recognise) return m;
  switch (m.feature_class) {
    case FeatureClass::kSymbol: {
      m.image = r.image("image", dir);
      m.dominant_hue = r.integer("dominant_hue");
      const cv::Mat kp = r.mat("sift_keypoints", 0, 6);
      cv::FileNode dn = r.node("sift_descriptors");
      dn >> m.descriptors;
      if (m.descriptors.rows != kp.rows || m.descriptors.cols != 128 || m.descriptors.type() != CV_32F)
        throw ModelError(file, "sift_descriptors must be a " + std::to_string(kp.rows) + " x 128 float matrix");
      for (int i = 0; i < kp.rows; ++i)
        m.keypoints.emplace_back(static_cast<float>(kp.at<double>(i, 0)), static_cast<float>(kp.at<double>(i, 1)),
                                 static_cast<float>(kp.at<double>(i, 2)), static_cast<float>(kp.at<double>(i, 3)),
                                 static_cast<float>(kp.at<double>(i, 4)), static_cast<int>(kp.at<double>(i, 5)));
      break;
    }
    case FeatureClass::kColor:
      m.image = r.image("image", dir);
      m.hue_centre = r.integer("hue_centre");
      m.hue_tolerance = r.integer("hue_tolerance");
      m.sat_min = r.integer("sat_min");
      m.val_min = r.integer("val_min");
      m.on_ground = r.integer("on_ground") != 0;
      break;
    case FeatureClass::kShape:
      m.image = r.image("image", dir);
      m.wall_lo = vec3i(r.mat("wall_lo", 1, 3));
      m.wall_hi = vec3i(r.mat("wall_hi", 1, 3));
      m.openings = r.openings();
      break;
    case FeatureClass::kTexture:
      m.image = r.image("image_0", dir);
      m.wall_sat_max = r.integer("wall_sat_max");
      m.dark_ratio = r.real("dark_ratio");
      m.window_width_m = vec2(r.mat("window_width_m", 1, 2));
      m.window_height_m = vec2(r.mat("window_height_m", 1, 2));
      m.openings = r.openings();
      break;
  }
  return m;
}

ModelLibrary ModelLibrary::load(const std::string& dir, const std::vector<Entry>& entries) {
  ModelLibrary lib;
  for (const Entry& e : entries) {
    AppearanceModel m = loadModel(dir, e.appearance);
    if (m.name != e.name) throw ModelError(m.file, "model of '" + m.name + "', the lexicon names '" + e.name + "'");
    if (m.feature_class != e.feature_class)
      throw ModelError(m.file, std::string("feature class ") + toString(m.feature_class) + ", the lexicon says " +
                                   toString(e.feature_class));
    lib.add(std::move(m));
  }
  return lib;
}

const AppearanceModel* ModelLibrary::find(const std::string& name) const {
  for (const AppearanceModel& m : models_)
    if (m.name == name) return &m;
  return nullptr;
}

std::vector<const AppearanceModel*> ModelLibrary::ofClass(FeatureClass c) const {
  std::vector<const AppearanceModel*> out;
  for (const AppearanceModel& m : models_)
    if (m.feature_class == c && m.recognise) out.push_back(&m);
  return out;
}

}  // namespace landmark_anchoring
