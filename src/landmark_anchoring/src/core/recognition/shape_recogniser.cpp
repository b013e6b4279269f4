// Shape (town hall, railway station): the wall of the model's colour on a vertical plane, its
// openings (windows, doors) mapped onto the plane in metres and compared with the model's
// (size and Hu-moment contour match), and the wall's silhouette against the model facade's.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "context.h"

namespace landmark_anchoring::recognition {
namespace {

constexpr double kSilhouettePerMetre = 100.0;  // px/m of the silhouette comparison
// Stereo inliers a wall's plane needs: a few points of a wide, plain wall can agree on a wrong
// plane (a slice of it matched a window over), and its openings and silhouette are then measured
// on that plane.
constexpr int kMinWallPoints = 10;

// An opening of a wall: a hole of its component.
struct Hole {
  std::vector<cv::Point> contour;  // image
  cv::Rect box;
  std::vector<cv::Point2f> metric;  // on the wall's plane, m
  float width = 0, height = 0;
};

// How a wall's openings match the model's.
struct OpeningsMatch {
  double best = 0;  // the best opening's match
  int matched = 0;  // openings matching one of the model's
  cv::Point2d matched_centre{0, 0};  // their mean centre, image
};

// The part of a wall's plane compared with the model's silhouette (metric frame of the plane).
struct Extent {
  float x0 = 1e9f, x1 = -1e9f, z0 = 1e9f, z1 = -1e9f;
};

// The model facade's wall (its colour), metric: the silhouette of wall and openings (CV_32F 0/1).
cv::Mat silhouetteOf(const AppearanceModel& m) {
  cv::Mat img, hsvm, mask, f;
  cv::resize(m.image, img,
             cv::Size(std::max(8, static_cast<int>(std::lround(m.size_m[0] * kSilhouettePerMetre))),
                      std::max(8, static_cast<int>(std::lround(m.size_m[1] * kSilhouettePerMetre)))),
             0, 0, cv::INTER_AREA);
  cv::cvtColor(img, hsvm, cv::COLOR_BGR2HSV);
  mask = inHsvRange(hsvm, m.wall_lo, m.wall_hi);
  mask.convertTo(f, CV_32F, 1.0 / 255);
  return f;
}

class ShapeRecogniser : public Recogniser {
 public:
  explicit ShapeRecogniser(const Context& c) : c_(c), opt_(c.opt), shapes_(c.models.ofClass(FeatureClass::kShape)) {
    for (const AppearanceModel* m : shapes_) silhouettes_.push_back(silhouetteOf(*m));
  }

  void recognise(std::vector<Percept>* out) override {
    for (size_t si = 0; si < shapes_.size(); ++si) {
      const AppearanceModel* m = shapes_[si];
      cv::Mat mask = inHsvRange(c_.hsv, m->wall_lo, m->wall_hi);
      c_.forEachBlob(&mask, c_.area(opt_.min_area_shape), [&](Percept p, const cv::Mat& comp) {
        if (wallPercept(*m, silhouettes_[si], mask, comp, &p)) out->push_back(std::move(p));
      });
    }
  }

 private:
  // Component `comp` of model m's wall colour (`mask`, closed) as its percept (roi, pixel and
  // hue filled by forEachBlob); false if it does not stand upright or does not reach the
  // candidate level.
  bool wallPercept(const AppearanceModel& m, const cv::Mat& silhouette, const cv::Mat& mask, const cv::Mat& comp,
                   Percept* p) const {
    const cv::Rect box = p->roi;
    const Surface s = wallPlane(m, comp, p);
    if (!s.valid || s.disparity.points < kMinWallPoints) return false;
    if (std::abs(s.n_away.dot(c_.up_cam)) > 0.35) return false;  // a wall stands upright
    Measurement me;
    me.model = &m;
    me.hue_correlation = correlation(p->hue, m.hue_histogram);
    me.size_truncated = false;  // the visible width itself must be enough
    float x0 = 1e9f, x1 = -1e9f;
    for (const cv::Point2f& q : s.planarOutline(c_.frame->camera, p->outline)) x0 = std::min(x0, q.x), x1 = std::max(x1, q.x);
    if (x1 > x0) me.size_m = x1 - x0;
    // Contour descriptor: the wall's openings against the model's, by size and Hu moments.
    const OpeningsMatch om = matchOpenings(m, holesOf(comp, box, s, c_.area(12)));
    if (om.matched > 0) {  // the percept stands for the facade its openings are in
      const cv::Point2d c = om.matched_centre * (1.0 / om.matched);
      c_.relocate(p, s, c.x, c.y);
    } else {  // else for the face stereo measured (of two in view, the plane is one's)
      const cv::Point2d q = nearestInMask(comp, box, s.disparity.inlier_u, s.disparity.inlier_v);
      c_.relocate(p, s, q.x, q.y);
    }
    const double openings_score = om.matched >= 2 ? std::min(1.0, om.best + 0.1 * (om.matched - 1)) : 0.85 * om.best;
    // The silhouette of the wall on this plane: where its stereo points are (a side wall of
    // the same colour, at another depth, is left out).
    const int margin = std::max(2, static_cast<int>(std::lround(4 * c_.scale)));
    const cv::Rect on_plane = grown(s.disparity.inlier_box, margin) & box;
    const double silhouette_score = on_plane.area() > 0 ? silhouetteMatch(mask, on_plane, s, silhouette) : 0.0;
    if (opt_.debug) std::fprintf(stderr, "  openings %.2f silhouette %.2f\n", openings_score, silhouette_score);
    me.shape_match = std::max(openings_score, silhouette_score);
    return c_.decide(p, {me});
  }

  // The wall's plane, from the wall and its openings (the filled component), the percept
  // located on it and given the component's outline.
  Surface wallPlane(const AppearanceModel& m, const cv::Mat& comp, Percept* p) const {
    const cv::Rect box = p->roi;
    cv::Mat filled = comp.clone();
    std::vector<std::vector<cv::Point>> outer;
    cv::findContours(comp.clone(), outer, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
    cv::drawContours(filled, outer, -1, 255, cv::FILLED);
    p->outline = outlineOf(outer, box);
    // A wall's evidence is metric (its openings' sizes, its silhouette on the plane): a plane
    // from clipped searches would make it up.
    const Surface s = c_.localise(p, filled, box, PlaneSearch{/*near_region_disparity=*/true, /*complete_range_only=*/true});
    if (opt_.debug)
      std::fprintf(stderr, "shape %s: component %dx%d at (%d,%d) plane %s tilt %.2f\n", m.name.c_str(), box.width, box.height,
                   box.x, box.y, s.valid ? "ok" : "none", s.valid ? s.n_away.dot(c_.up_cam) : 0.0);
    return s;
  }

  // The holes of a component of at least min_area pixels, mapped onto the wall's plane.
  std::vector<Hole> holesOf(const cv::Mat& comp, const cv::Rect& box, const Surface& s, int min_area) const {
    std::vector<Hole> holes;
    std::vector<std::vector<cv::Point>> contours;
    std::vector<cv::Vec4i> hierarchy;
    cv::findContours(comp.clone(), contours, hierarchy, cv::RETR_CCOMP, cv::CHAIN_APPROX_NONE);
    for (size_t i = 0; i < contours.size(); ++i) {
      if (hierarchy[i][3] < 0 || cv::contourArea(contours[i]) < min_area) continue;
      Hole h;
      h.box = cv::boundingRect(contours[i]) + box.tl();
      float x0 = 1e9f, x1 = -1e9f, z0 = 1e9f, z1 = -1e9f;
      Eigen::Vector3d x;
      for (const cv::Point& q : contours[i]) {
        h.contour.emplace_back(q + box.tl());
        if (!s.point(c_.frame->camera, q.x + box.x, q.y + box.y, &x)) continue;
        const cv::Point2f m = s.planar(x);
        h.metric.push_back(m);
        x0 = std::min(x0, m.x), x1 = std::max(x1, m.x), z0 = std::min(z0, m.y), z1 = std::max(z1, m.y);
      }
      if (h.metric.size() < 4) continue;
      h.width = x1 - x0;
      h.height = z1 - z0;
      holes.push_back(std::move(h));
    }
    return holes;
  }

  // Each hole against the model's openings of about its size (within 0.7 to 1.45 times) by Hu
  // moments; a hole matching one above 0.4 counts as matched.
  OpeningsMatch matchOpenings(const AppearanceModel& m, const std::vector<Hole>& holes) const {
    OpeningsMatch om;
    for (const Hole& h : holes) {
      double hb = 0;
      for (const Opening& o : m.openings) {
        const double rw = h.width / o.width, rh = h.height / o.height;
        if (rw < 0.7 || rw > 1.45 || rh < 0.7 || rh > 1.45) continue;
        const double d = cv::matchShapes(h.metric, o.outline, cv::CONTOURS_MATCH_I1, 0);
        const double size_term = std::exp(-0.5 * (std::log(rw) * std::log(rw) + std::log(rh) * std::log(rh)) / (0.15 * 0.15));
        hb = std::max(hb, std::exp(-d / 0.25) * size_term);
      }
      if (opt_.debug)
        std::fprintf(stderr, "  hole %dx%d at (%d,%d): %.3f x %.3f m, best %.2f\n", h.box.width, h.box.height, h.box.x, h.box.y,
                     h.width, h.height, hb);
      if (hb > 0.4) {
        ++om.matched;
        om.matched_centre += cv::Point2d(h.box.x + 0.5 * h.box.width, h.box.y + 0.5 * h.box.height);
      }
      om.best = std::max(om.best, hb);
    }
    return om;
  }

  // The wall mask of a component seen squarely (rectified onto its plane, metric) correlated
  // with the model's silhouette at the best offset: 1 = the same pattern of wall and
  // openings. Unseen parts count as "unknown" (0.5).
  double silhouetteMatch(const cv::Mat& wall_mask, const cv::Rect& box, const Surface& s, const cv::Mat& model) const {
    Extent e;
    if (!compared(box, s, model, &e)) return 0;
    const double k = kSilhouettePerMetre;
    const int pw = static_cast<int>(std::lround((e.x1 - e.x0) * k)), ph = static_cast<int>(std::lround((e.z1 - e.z0) * k));
    if (pw < 10 || ph < 10) return 0;
    cv::Mat wall_f, obs;
    wall_mask.convertTo(wall_f, CV_32F, 1.0 / 255);
    cv::warpPerspective(wall_f, obs, cv::Mat(s.frontViewToImage(c_.frame->camera, k, e.x0, e.z1)), cv::Size(pw, ph),
                        cv::INTER_LINEAR | cv::WARP_INVERSE_MAP, cv::BORDER_CONSTANT, cv::Scalar(-1));
    obs.setTo(0.5f, obs < 0);  // outside the image: unknown
    const double best = bestCorrelation(obs, model, e.z1);
    return std::isfinite(best) ? std::max(0.0, best) : 0.0;
  }

  // The extent on the wall's plane of region `box` to compare with `model` (at most 1.3 times
  // its size); false if part of the region is not on the plane.
  bool compared(const cv::Rect& box, const Surface& s, const cv::Mat& model, Extent* e) const {
    const StereoCamera& cam = c_.frame->camera;
    Eigen::Vector3d x;
    for (const cv::Point2f& q : {cv::Point2f(box.x, box.y), cv::Point2f(box.x + box.width, box.y),
                                 cv::Point2f(box.x, box.y + box.height), cv::Point2f(box.x + box.width, box.y + box.height)}) {
      if (!s.point(cam, q.x, q.y, &x)) return false;
      const cv::Point2f m = s.planar(x);
      e->z0 = std::min(e->z0, m.y), e->z1 = std::max(e->z1, m.y);
    }
    // Along the wall: the region's width at its middle row (a slanted wall's corners reach far).
    for (const cv::Point2f& q : {cv::Point2f(box.x, box.y + 0.5f * box.height), cv::Point2f(box.x + box.width, box.y + 0.5f * box.height)}) {
      if (!s.point(cam, q.x, q.y, &x)) return false;
      const float m = s.planar(x).x;
      e->x0 = std::min(e->x0, m), e->x1 = std::max(e->x1, m);
    }
    const double k = kSilhouettePerMetre;
    const double mw = 1.3 * model.cols / k, mh = 1.3 * model.rows / k;
    if (e->x1 - e->x0 > mw) {  // centred on the region
      const double c = 0.5 * (e->x0 + e->x1);
      e->x0 = static_cast<float>(c - mw / 2), e->x1 = static_cast<float>(c + mw / 2);
    }
    if (c_.frame->has_pose) {
      // Heights are known: compare from the ground to a little above the model's top.
      const double h = c_.frame->left_in_odom.translation().z();
      e->z0 = static_cast<float>(std::max<double>(e->z0, -h - 0.02));
      e->z1 = static_cast<float>(std::min<double>(e->z1, model.rows / k - h + 0.05));
    } else if (e->z1 - e->z0 > mh) {
      const double c = 0.5 * (e->z0 + e->z1);
      e->z0 = static_cast<float>(c - mh / 2), e->z1 = static_cast<float>(c + mh / 2);
    }
    return true;
  }

  // The best normalised correlation of the front view `obs` (its top row at height z1 on the
  // plane) with the model's silhouette, over the offsets searched.
  double bestCorrelation(const cv::Mat& obs, const cv::Mat& model, float z1) const {
    const double k = kSilhouettePerMetre;
    const int pw = obs.cols, ph = obs.rows;
    cv::Mat result;
    if (c_.frame->has_pose) {
      // Heights are known (odom's z = 0 is the ground): only the offset along the wall is
      // searched. Row j of the patch is at height z1 - j / k + camera height; model row i at
      // (rows - 0.5 - i) / k.
      const double top = z1 + c_.frame->left_in_odom.translation().z();
      cv::Mat strip(ph, model.cols + 2 * pw, CV_32F, cv::Scalar(0.5));
      for (int j = 0; j < ph; ++j) {
        const int i = static_cast<int>(std::lround(model.rows - 0.5 - (top - (j + 0.5) / k) * k));
        if (i >= 0 && i < model.rows) model.row(i).copyTo(strip.row(j).colRange(pw, pw + model.cols));
      }
      cv::matchTemplate(strip, obs, result, cv::TM_CCOEFF_NORMED);
    } else {
      // The model padded with unknown so that any overlap counts.
      cv::Mat padded;
      cv::copyMakeBorder(model, padded, ph, ph, pw, pw, cv::BORDER_CONSTANT, cv::Scalar(0.5));
      cv::matchTemplate(padded, obs, result, cv::TM_CCOEFF_NORMED);
    }
    double best;
    cv::minMaxLoc(result, nullptr, &best);
    return best;
  }

  const Context& c_;
  const RecognizerOptions& opt_;
  const std::vector<const AppearanceModel*> shapes_;
  std::vector<cv::Mat> silhouettes_;  // by shapes_ index
};

}  // namespace

std::unique_ptr<Recogniser> shapeRecogniser(const Context& c) { return std::make_unique<ShapeRecogniser>(c); }

}  // namespace landmark_anchoring::recognition
