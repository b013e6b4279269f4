#include "ril_common/grid_map.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include <opencv2/imgproc.hpp>

#include "ril_common/image_io.h"
#include "ril_common/input_error.h"

namespace ril_common {

using ril_common::InputError;

namespace {

// floor(v) as an int, saturated (a point far off the map must not overflow the cast).
int floorToInt(double v) {
  constexpr double kLimit = 1e9;
  return int(std::floor(std::clamp(v, -kLimit, kLimit)));
}

std::string folderOf(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
}

std::string stemOf(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  const size_t dot = name.find_last_of('.');
  return dot == std::string::npos || dot == 0 ? name : name.substr(0, dot);
}

std::string quoted(const YAML::Node& node) {
  std::ostringstream out;
  out << '\'' << node << '\'';
  return out.str();
}

// The YAML's fields, each read with the file and the field named on error.
class MapYaml {
 public:
  explicit MapYaml(const std::string& path) : path_(path) {
    std::ifstream in(path);
    if (!in) throw InputError(path, "cannot open the map YAML");
    try {
      doc_ = YAML::Load(in);
    } catch (const YAML::Exception& e) {
      throw InputError(path, "line " + std::to_string(e.mark.line + 1) + ": not YAML: " + e.msg);
    }
    if (!doc_.IsMap()) throw InputError(path, "expected a map_server map YAML (a mapping of fields)");
  }

  YAML::Node required(const std::string& field) const {
    const YAML::Node node = doc_[field];
    if (!node) throw error(field, "missing (map_server requires it)");
    return node;
  }

  double number(const std::string& field, const YAML::Node& node, const char* expected) const {
    try {
      const double v = node.as<double>();
      if (std::isfinite(v)) return v;
    } catch (const YAML::Exception&) {
    }
    throw error(field, std::string("expected ") + expected + ", got " + quoted(node));
  }
  double number(const std::string& field, const char* expected) const {
    return number(field, required(field), expected);
  }

  std::string string(const std::string& field) const {
    const YAML::Node node = required(field);
    if (!node.IsScalar() || node.Scalar().empty()) throw error(field, "expected a file name");
    return node.Scalar();
  }

  // map_server reads negate as an int; true/false are accepted too.
  bool flag(const std::string& field) const {
    const YAML::Node node = required(field);
    try {
      const int v = node.as<int>();
      if (v == 0 || v == 1) return v == 1;
    } catch (const YAML::Exception&) {
      try {
        return node.as<bool>();
      } catch (const YAML::Exception&) {
      }
    }
    throw error(field, "expected 0 or 1, got " + quoted(node));
  }

  const YAML::Node& doc() const { return doc_; }

  InputError error(const std::string& field, const std::string& what) const {
    const YAML::Node node = doc_[field];
    const std::string line = node && node.Mark().line >= 0 ? "line " + std::to_string(node.Mark().line + 1) + ": " : "";
    return InputError(path_, line + "field '" + field + "': " + what);
  }

 private:
  std::string path_;
  YAML::Node doc_;
};

enum class Mode { kTrinary, kScale, kRaw };

// map_server's image_loader: the mean of the colour channels (alpha excluded), negated on
// request, read as occupancy (255 - mean) / 255 against the two thresholds.
int8_t cellValue(const uint8_t* px, int channels, bool negate, double occupied_thresh,
                 double free_thresh, Mode mode) {
  const bool has_alpha = channels == 2 || channels == 4;
  const int colour = has_alpha ? channels - 1 : channels;
  double sum = 0.0;
  for (int k = 0; k < colour; ++k) sum += px[k];
  double mean = sum / colour;
  if (negate) mean = 255.0 - mean;
  if (mode == Mode::kRaw) return int8_t(int(mean));  // as map_server: the byte, unscaled
  const double occ = (255.0 - mean) / 255.0;
  if (occ > occupied_thresh) return OccupancyGrid::kOccupied;
  if (occ < free_thresh) return OccupancyGrid::kFree;
  const bool transparent = has_alpha && px[channels - 1] == 0;
  if (mode == Mode::kTrinary || transparent) return OccupancyGrid::kUnknown;
  return int8_t(1 + 98 * (occ - free_thresh) / (occupied_thresh - free_thresh));
}

}  // namespace

bool OccupancyGrid::cellOf(double x, double y, int* ix, int* iy) const {
  if (!std::isfinite(x) || !std::isfinite(y)) {
    *ix = *iy = -1;
    return false;
  }
  *ix = floorToInt((x - origin_x) / resolution);
  *iy = floorToInt((y - origin_y) / resolution);
  return contains(*ix, *iy);
}

OccupancyGrid loadMapServerMap(const std::string& yaml_path) {
  const MapYaml yaml(yaml_path);
  const std::string image = yaml.string("image");
  const double resolution = yaml.number("resolution", "a positive number of metres per cell");
  if (resolution <= 0) throw yaml.error("resolution", "expected a positive number of metres per cell");

  const YAML::Node origin = yaml.required("origin");
  if (!origin.IsSequence() || origin.size() != 3)
    throw yaml.error("origin", "expected [x, y, yaw] (m, m, rad), got " + quoted(origin));
  const char* kOriginNumber = "[x, y, yaw] of numbers";
  const double ox = yaml.number("origin", origin[0], kOriginNumber);
  const double oy = yaml.number("origin", origin[1], kOriginNumber);
  const double oyaw = yaml.number("origin", origin[2], kOriginNumber);
  if (oyaw != 0.0)
    throw yaml.error("origin", "yaw " + std::to_string(oyaw) +
                                   " rad is not supported (expected 0: the grid is axis-aligned)");

  const bool negate = yaml.flag("negate");
  const char* kProbability = "a number in [0, 1]";
  const double occupied_thresh = yaml.number("occupied_thresh", kProbability);
  const double free_thresh = yaml.number("free_thresh", kProbability);
  if (occupied_thresh < 0 || occupied_thresh > 1) throw yaml.error("occupied_thresh", std::string("expected ") + kProbability);
  if (free_thresh < 0 || free_thresh > 1) throw yaml.error("free_thresh", std::string("expected ") + kProbability);
  if (free_thresh >= occupied_thresh)
    throw yaml.error("free_thresh", "expected below occupied_thresh (" + std::to_string(occupied_thresh) + ")");

  Mode mode = Mode::kTrinary;
  if (const YAML::Node m = yaml.doc()["mode"]) {
    const std::string name = m.IsScalar() ? m.Scalar() : "";
    if (name == "trinary") mode = Mode::kTrinary;
    else if (name == "scale") mode = Mode::kScale;
    else if (name == "raw") mode = Mode::kRaw;
    else throw yaml.error("mode", "expected trinary, scale or raw, got " + quoted(m));
  }

  const std::string image_path = image.front() == '/' ? image : folderOf(yaml_path) + image;
  if (!std::ifstream(image_path)) throw yaml.error("image", "cannot open '" + image_path + "'");
  Image8 img;
  try {
    img = readImage(image_path);
  } catch (const InputError& e) {
    throw yaml.error("image", "cannot read '" + image_path + "' as an image: " + e.reason());
  }

  OccupancyGrid grid(img.width, img.height, resolution, ox, oy);
  const int channels = img.channels;
  for (int row = 0; row < img.height; ++row) {
    const uint8_t* px = img.row(row);
    const int iy = img.height - 1 - row;  // image row 0 is the top: the highest y
    for (int ix = 0; ix < img.width; ++ix, px += channels)
      grid.at(ix, iy) = cellValue(px, channels, negate, occupied_thresh, free_thresh, mode);
  }
  return grid;
}

void saveMapServerMap(const OccupancyGrid& grid, const std::string& yaml_path) {
  if (grid.width <= 0 || grid.height <= 0 || grid.cells.size() != size_t(grid.width) * grid.height)
    throw InputError(yaml_path, "cannot save an empty or malformed grid");
  // map_saver's classes: free up to 25, occupied from 65 (percent), the rest unknown.
  Image8 img(grid.width, grid.height, 1);
  for (int iy = 0; iy < grid.height; ++iy) {
    uint8_t* px = img.row(grid.height - 1 - iy);
    for (int ix = 0; ix < grid.width; ++ix) {
      const int v = grid.at(ix, iy);
      px[ix] = v >= 0 && v <= 25 ? 254 : v >= 65 ? 0 : 205;
    }
  }
  const std::string image = stemOf(yaml_path) + ".pgm";
  writePgm(folderOf(yaml_path) + image, img);

  std::ofstream out(yaml_path);
  out.precision(std::numeric_limits<double>::max_digits10);
  out << "image: " << image << "\nresolution: " << grid.resolution << "\norigin: [" << grid.origin_x
      << ", " << grid.origin_y << ", 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
  if (!out) throw InputError(yaml_path, "cannot write the map YAML");
}

DistanceMap::DistanceMap(OccupancyGrid grid) : grid_(std::move(grid)), dist_(grid_.cells.size()) {
  if (empty()) return;
  // A ring of obstacle cells around the grid stands for the outside; zero pixels are the
  // obstacles of cv::distanceTransform.
  cv::Mat free_space(grid_.height + 2, grid_.width + 2, CV_8UC1, cv::Scalar(0));
  for (int iy = 0; iy < grid_.height; ++iy) {
    uint8_t* px = free_space.ptr<uint8_t>(iy + 1) + 1;
    for (int ix = 0; ix < grid_.width; ++ix) px[ix] = OccupancyGrid::isObstacle(grid_.at(ix, iy)) ? 0 : 255;
  }
  cv::Mat cells;
  cv::distanceTransform(free_space, cells, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  for (int iy = 0; iy < grid_.height; ++iy) {
    const float* d = cells.ptr<float>(iy + 1) + 1;
    for (int ix = 0; ix < grid_.width; ++ix) dist_[size_t(iy) * grid_.width + ix] = float(d[ix] * grid_.resolution);
  }
}

double DistanceMap::distance(double x, double y) const {
  int ix, iy;
  return grid_.cellOf(x, y, &ix, &iy) ? distanceAtCell(ix, iy) : 0.0;
}

}  // namespace ril_common
