// What the four recognisers share (private to the library, not installed): the frame being
// recognised and stereo on it, the geometry of a fitted plane, the naming of a percept after
// its best model, and the image helpers more than one of them needs. recognition.cpp prepares
// the Context once a frame and runs the recognisers on it.
#pragma once

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <memory>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "landmark_anchoring/recognition.h"

namespace landmark_anchoring::recognition {

// A fitted plane in the left optical frame, with a 2-D metric frame on it.
struct Surface {
  bool valid = false;
  DisparityPlane disparity;
  Eigen::Vector3d n_away = Eigen::Vector3d::Zero();  // unit, away from the camera
  double offset = 0;                                 // n_away . X = offset
  Eigen::Vector3d e1 = Eigen::Vector3d::UnitX(), e2 = Eigen::Vector3d::UnitY();  // in-plane axes

  bool point(const StereoCamera& cam, double u, double v, Eigen::Vector3d* x) const {
    return valid && intersectRay(cam, u, v, n_away, offset, x);
  }
  cv::Point2f planar(const Eigen::Vector3d& x) const {
    return {static_cast<float>(e1.dot(x)), static_cast<float>(e2.dot(x))};
  }
  // The points of an image outline on the plane, in its metric frame (rays that miss it skipped).
  std::vector<cv::Point2f> planarOutline(const StereoCamera& cam, const std::vector<cv::Point2f>& outline) const;
  // The homography from the pixels of a front view of the plane at k px/m, whose pixel (0, 0)
  // is the plane's point (x0, z1), to the left image's (a front view looks down e2 as rows grow).
  cv::Matx33d frontViewToImage(const StereoCamera& cam, double k, double x0, double z1) const;
};

Surface makeSurface(const DisparityPlane& d, const StereoCamera& cam, const Eigen::Vector3d& up);

bool touchesBorder(const cv::Rect& r, const cv::Size& size, int margin = 1);
inline cv::Rect grown(const cv::Rect& r, int mx, int my) { return {r.x - mx, r.y - my, r.width + 2 * mx, r.height + 2 * my}; }
inline cv::Rect grown(const cv::Rect& r, int m) { return grown(r, m, m); }

// The pixel of `mask` (roi coordinates) nearest to (cx, cy) (image coordinates).
cv::Point2d nearestInMask(const cv::Mat& mask, const cv::Rect& roi, double cx, double cy);

// Pixels of an HSV image within [lo, hi] per channel. The hue (0-179) is a circle: lo[0] < 0 or
// hi[0] > 179 takes in the other end of it too (reds).
cv::Mat inHsvRange(const cv::Mat& hsv, const cv::Vec3i& lo, const cv::Vec3i& hi);

// cv::connectedComponentsWithStats (8-connected, CV_32S labels, the same labels, stats and
// centroids) for the components; row 0, the background, left zero. OpenCV's own takes the
// background's statistics too, pixel by pixel: six times the labelling's time, a tenth of a
// frame's recognition.
int connectedComponentsWithStats(const cv::Mat& mask, cv::Mat* labels, cv::Mat* stats, cv::Mat* centroids);

// The outline of a component (the contour with the most points), in image pixels: the contours
// were found in its box.
std::vector<cv::Point2f> outlineOf(const std::vector<std::vector<cv::Point>>& contours, const cv::Rect& box);

inline HueHistogram roiHistogram(const cv::Mat& hsv, const cv::Rect& roi, const cv::Mat& mask) {
  return hueHistogram(hsv(roi), mask);
}

struct Context {
  Context(const ModelLibrary& models, const RecognizerOptions& opt);

  const ModelLibrary& models;
  const RecognizerOptions& opt;
  StereoMatcher stereo;
  std::vector<ConceptRegion> regions;  // g(model), by model index

  // The frame being recognised (prepare).
  const StereoFrame* frame = nullptr;
  cv::Mat hsv, gray_l, gray_r;
  Eigen::Vector3d up_cam = Eigen::Vector3d(0, -1, 0);
  double scale = 1.0;  // image width / 320: the options' pixel sizes are for 320 x 240
  mutable int sift_searches = 0;  // of the frame (RecognitionTiming)

  void prepare(const StereoFrame& f);

  int area(int a) const { return std::max(4, static_cast<int>(a * scale * scale)); }
  cv::Rect imageRect() const { return {0, 0, hsv.cols, hsv.rows}; }

  // The components of `mask` (closed first: gaps up to 4 px at 320 x 240 are bridged, mortar
  // lines and the like) of at least `min_area` pixels, each given to `each` as a percept (its
  // box, truncation, pixel nearest the centroid, hue histogram) with the component's mask in
  // the box.
  template <typename Each>
  void forEachBlob(cv::Mat* mask, int min_area, const Each& each) const {
    const int k = std::max(1, static_cast<int>(std::lround(2 * scale)));
    cv::morphologyEx(*mask, *mask, cv::MORPH_CLOSE, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(2 * k + 1, 2 * k + 1)));
    cv::Mat labels, stats, centroids;
    const int n = connectedComponentsWithStats(*mask, &labels, &stats, &centroids);
    for (int c = 1; c < n; ++c) {
      if (stats.at<int>(c, cv::CC_STAT_AREA) < min_area) continue;
      const cv::Rect box(stats.at<int>(c, 0), stats.at<int>(c, 1), stats.at<int>(c, 2), stats.at<int>(c, 3));
      const cv::Mat comp = labels(box) == c;
      Percept p;
      p.roi = box;
      p.truncated = touchesBorder(box, hsv.size());
      p.pixel = nearestInMask(comp, box, centroids.at<double>(c, 0), centroids.at<double>(c, 1));
      p.hue = roiHistogram(hsv, box, comp);
      each(std::move(p), comp);
    }
  }

  // Fills the percept's stereo position from a region mask (roi coordinates).
  Surface localise(Percept* p, const cv::Mat& mask, const cv::Rect& roi, PlaneSearch search = {}) const;
  // Moves the percept's point to pixel (u, v) of surface s.
  void relocate(Percept* p, const Surface& s, double u, double v) const;
  // Names the percept after the best of the measured models; false if none reaches the
  // candidate level.
  bool decide(Percept* p, const std::vector<Measurement>& ms) const;
};

// One feature class's recogniser: appends the frame's percepts of its class.
class Recogniser {
 public:
  virtual ~Recogniser() = default;
  virtual void recognise(std::vector<Percept>* out) = 0;
};

// Each keeps a reference to the context, which outlives it.
std::unique_ptr<Recogniser> symbolRecogniser(const Context& c);
std::unique_ptr<Recogniser> colorRecogniser(const Context& c);
std::unique_ptr<Recogniser> shapeRecogniser(const Context& c);
std::unique_ptr<Recogniser> textureRecogniser(const Context& c);

}  // namespace landmark_anchoring::recognition
