// Color (crossroads patches, parking): hue segmentation with the model's hue band, on a
// horizontal plane on the ground, within the size range of the class.
#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "context.h"

namespace landmark_anchoring::recognition {
namespace {

cv::Mat dilated(const cv::Mat& mask, int r) {
  if (r <= 0) return mask.clone();
  cv::Mat out;
  cv::dilate(mask, out, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(2 * r + 1, 2 * r + 1)));
  return out;
}

class ColorRecogniser : public Recogniser {
 public:
  explicit ColorRecogniser(const Context& c) : c_(c), colors_(c.models.ofClass(FeatureClass::kColor)) {}

  void recognise(std::vector<Percept>* out) override {
    for (const AppearanceModel* m : colors_) {
      cv::Mat mask = inHsvRange(c_.hsv, {m->hue_centre - m->hue_tolerance, m->sat_min, m->val_min},
                                {m->hue_centre + m->hue_tolerance, 255, 255});
      c_.forEachBlob(&mask, c_.area(c_.opt.min_area_color), [&](Percept p, const cv::Mat& comp) {
        if (patchPercept(*m, comp, &p)) out->push_back(std::move(p));
      });
    }
  }

 private:
  // Component `comp` of model m's hue as its percept (roi, pixel and hue filled by
  // forEachBlob); false if it does not lie on the ground as m's patches must, or if it
  // does not reach the candidate level.
  bool patchPercept(const AppearanceModel& m, const cv::Mat& comp, Percept* p) const {
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(comp.clone(), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
    if (contours.empty()) return false;
    p->outline = outlineOf(contours, p->roi);
    const Surface s = patchPlane(comp, p);
    Measurement me;
    me.model = &m;
    me.hue_correlation = correlation(p->hue, m.hue_histogram);
    me.size_truncated = p->truncated;
    bool flat = false;
    if (s.valid) {
      const double tilt = std::abs(s.n_away.dot(c_.up_cam));
      flat = tilt > 0.85 && s.disparity.points >= 8;
      if (flat && c_.frame->has_pose && p->localised) flat = std::abs(p->position.z()) < 0.05;  // on the ground
      const std::vector<cv::Point2f> planar = s.planarOutline(c_.frame->camera, p->outline);
      if (planar.size() >= 3) {
        const cv::RotatedRect r = cv::minAreaRect(planar);
        me.size_m = std::max(r.size.width, r.size.height);
      }
      if (m.on_ground && flat && c_.frame->has_pose) p->footprint = {footprintOf(p->outline, s)};
    }
    if (m.on_ground && !flat) return false;
    return c_.decide(p, {me});
  }

  // The patch's plane, the percept located on it: from its colour edges and markings, a little
  // beyond its outline.
  Surface patchPlane(const cv::Mat& comp, Percept* p) const {
    const cv::Rect box = p->roi;
    const int grow = std::max(1, static_cast<int>(std::lround(2 * c_.scale)));
    const cv::Rect gbox = grown(box, grow) & c_.imageRect();
    cv::Mat gmask = cv::Mat::zeros(gbox.size(), CV_8UC1);
    comp.copyTo(gmask(cv::Rect(box.x - gbox.x, box.y - gbox.y, box.width, box.height)));
    const Surface s = c_.localise(p, dilated(gmask, grow), gbox);
    if (s.valid) relocateToCentre(p, s, comp);
    return s;
  }

  // Moves the percept's point to its patch's centre on its plane (seen at a grazing angle,
  // the centroid of its image lies towards its near edge), kept within where its plane's
  // points are (a plane fitted to part of a cut-off or occluded patch is not known beyond).
  void relocateToCentre(Percept* p, const Surface& s, const cv::Mat& comp) const {
    const std::vector<cv::Point2f> planar = s.planarOutline(c_.frame->camera, p->outline);
    if (planar.size() < 3) return;
    const cv::Moments mo = cv::moments(planar);
    if (std::abs(mo.m00) < 1e-9) return;
    const Eigen::Vector3d c = s.offset * s.n_away + (mo.m10 / mo.m00) * s.e1 + (mo.m01 / mo.m00) * s.e2;
    const StereoCamera& cam = c_.frame->camera;
    const cv::Rect& in = s.disparity.inlier_box;
    const double u = std::clamp(cam.fx * c.x() / c.z() + cam.cx, double(in.x), double(in.x + in.width - 1));
    const double v = std::clamp(cam.fy * c.y() / c.z() + cam.cy, double(in.y), double(in.y + in.height - 1));
    const cv::Point2d q = nearestInMask(comp, p->roi, u, v);
    c_.relocate(p, s, q.x, q.y);
  }

  // An outline of the left image on the surface's plane, odom x y (points off the plane skipped).
  std::vector<Eigen::Vector2d> footprintOf(const std::vector<cv::Point2f>& outline, const Surface& s) const {
    std::vector<Eigen::Vector2d> out;
    Eigen::Vector3d x;
    for (const cv::Point2f& q : outline)
      if (s.point(c_.frame->camera, q.x, q.y, &x)) out.push_back((c_.frame->left_in_odom * x).head<2>());
    return out;
  }

  const Context& c_;
  const std::vector<const AppearanceModel*> colors_;
};

}  // namespace

std::unique_ptr<Recogniser> colorRecogniser(const Context& c) { return std::make_unique<ColorRecogniser>(c); }

}  // namespace landmark_anchoring::recognition
