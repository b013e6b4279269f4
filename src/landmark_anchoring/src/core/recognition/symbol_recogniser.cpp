// Symbol (logos): saturated regions whose hue histogram correlates with a logo's, SIFT
// keypoints of the region matched to the logo's (ratio test), a homography by RANSAC.
#include <algorithm>
#include <cstdio>
#include <opencv2/calib3d.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <utility>

#include "context.h"

namespace landmark_anchoring::recognition {
namespace {

// The components of the saturated mask, those of logo size largest first.
struct Components {
  cv::Mat labels, stats, centroids;
  std::vector<int> order;

  int area(int c) const { return stats.at<int>(c, cv::CC_STAT_AREA); }
  cv::Rect box(int c) const { return {stats.at<int>(c, 0), stats.at<int>(c, 1), stats.at<int>(c, 2), stats.at<int>(c, 3)}; }
  cv::Point2d centroid(int c) const { return {centroids.at<double>(c, 0), centroids.at<double>(c, 1)}; }
};

// Logos worth a SIFT match on a region, with their hue correlation.
using Candidates = std::vector<std::pair<double, const AppearanceModel*>>;

// A logo's geometric check on a region: its homography onto the image (empty if none).
struct Geo {
  cv::Mat h;
  int inliers = 0;
};

class SymbolRecogniser : public Recogniser {
 public:
  explicit SymbolRecogniser(const Context& c)
      : c_(c), opt_(c.opt), symbols_(c.models.ofClass(FeatureClass::kSymbol)),
        sift_(cv::SIFT::create(0, 3, c.opt.sift_contrast, 10, 1.6)) {}

  void recognise(std::vector<Percept>* out) override {
    if (symbols_.empty()) return;
    if (!misses_.empty() && c_.frame->time < misses_.back().time) misses_.clear();  // time went back: another walk
    const Components cs = saturatedComponents();
    // A part of a logo already found (inside its quadrilateral) is skipped.
    std::vector<std::vector<cv::Point2f>> found;
    for (int c : cs.order) {
      const cv::Rect box = cs.box(c);
      if (box.width < 8 * c_.scale || box.height < 8 * c_.scale) continue;
      const cv::Point2d centroid = cs.centroid(c);
      const cv::Point2f cc(static_cast<float>(centroid.x), static_cast<float>(centroid.y));
      if (std::any_of(found.begin(), found.end(), [&](const auto& q) { return cv::pointPolygonTest(q, cc, false) >= 0; }))
        continue;
      Percept p;
      bool by_homography = false;
      if (!componentPercept(cs, c, &p, &by_homography)) continue;
      if (!p.weak && by_homography) found.push_back(p.outline);
      out->push_back(std::move(p));
    }
  }

 private:
  Components saturatedComponents() const {
    Components cs;
    cv::Mat sat;
    cv::inRange(c_.hsv, cv::Scalar(0, opt_.sat_min, opt_.val_min), cv::Scalar(180, 255, 255), sat);
    const int k = std::max(1, static_cast<int>(std::lround(c_.scale)));
    cv::morphologyEx(sat, sat, cv::MORPH_CLOSE, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(2 * k + 1, 2 * k + 1)));
    const int n = connectedComponentsWithStats(sat, &cs.labels, &cs.stats, &cs.centroids);
    for (int c = 1; c < n; ++c)
      if (cs.area(c) >= c_.area(opt_.min_area_symbol)) cs.order.push_back(c);
    std::stable_sort(cs.order.begin(), cs.order.end(), [&](int a, int b) { return cs.area(a) > cs.area(b); });
    return cs;
  }

  // The percept of component c, false if no logo's hue fits it or none reaches the candidate
  // level; *by_homography: its region is a logo's quadrilateral.
  bool componentPercept(const Components& cs, int c, Percept* p, bool* by_homography) {
    const cv::Rect box = cs.box(c);
    const cv::Mat comp = cs.labels(box) == c;
    const HueHistogram hist = roiHistogram(c_.hsv, box, comp);
    const Candidates cand = candidates(hist, box, cs.area(c));
    if (cand.empty()) return false;
    const Surface surface = makeSurface(c_.stereo.fitPlane(comp, box, kNearRegionDisparity), c_.frame->camera, c_.up_cam);
    const std::optional<Sighting> sighting = sightingOf(surface, box, cs.area(c));
    std::vector<cv::KeyPoint> kps;
    cv::Mat desc;
    const bool searched = !(sighting && missedRecently(*sighting));
    if (searched) siftKeypoints(comp, box, surface, cand, &kps, &desc);
    std::vector<Measurement> ms;
    std::vector<Geo> geos;
    for (const auto& [r, m] : cand) {
      Measurement me;
      me.model = m;
      me.hue_correlation = r;
      const Geo g = desc.rows >= opt_.min_sift_matches ? matchLogo(desc, kps, *m) : Geo{};
      me.sift_inliers = g.inliers;
      if (opt_.debug) std::fprintf(stderr, "  %s: %d homography inliers\n", m->name.c_str(), g.inliers);
      ms.push_back(me);
      geos.push_back(g);
    }
    // The region of the logo: its quadrilateral if one was found, else the component.
    size_t gi = 0;
    for (size_t i = 1; i < geos.size(); ++i)
      if (geos[i].inliers > geos[gi].inliers) gi = i;
    p->feature_class = FeatureClass::kSymbol;
    *by_homography = geos[gi].inliers > 0;
    if (sighting && searched && !*by_homography) remember(*sighting);
    if (*by_homography) {
      if (!logoRegion(geos[gi].h, gi, &ms, p)) return false;
    } else {
      componentRegion(comp, box, cs.centroid(c), hist, p);
    }
    if (!c_.decide(p, ms)) return false;
    if (p->measurement.sift_inliers <= 0) p->weak = true;  // never recognised by colour alone
    return true;
  }

  // The two logos whose hue correlates best with the region's (at least min_hue_correlation).
  Candidates candidates(const HueHistogram& hist, const cv::Rect& box, int area) const {
    Candidates cand;
    for (const AppearanceModel* m : symbols_) {
      const double r = correlation(hist, m->hue_histogram);
      if (r >= opt_.min_hue_correlation) cand.emplace_back(r, m);
    }
    if (opt_.debug) {
      std::fprintf(stderr, "symbol: component %dx%d at (%d,%d) area %d:", box.width, box.height, box.x, box.y, area);
      for (const AppearanceModel* m : symbols_) std::fprintf(stderr, " %s %.2f", m->name.c_str(), correlation(hist, m->hue_histogram));
      std::fprintf(stderr, "\n");
    }
    std::sort(cand.begin(), cand.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    if (cand.size() > 2) cand.resize(2);
    return cand;
  }

  // The SIFT keypoints of a region (image pixels) and their descriptors.
  void siftKeypoints(const cv::Mat& comp, const cv::Rect& box, const Surface& surface, const Candidates& cand,
                     std::vector<cv::KeyPoint>* kps, cv::Mat* desc) const {
    cv::Mat patch;
    cv::Matx33d to_image = cv::Matx33d::eye();  // patch pixel -> image pixel
    siftPatch(comp, box, surface, cand, &patch, &to_image);
    sift_->detectAndCompute(patch, cv::noArray(), *kps, *desc);
    ++c_.sift_searches;
    if (opt_.debug) std::fprintf(stderr, "  SIFT patch %dx%d: %d keypoints\n", patch.cols, patch.rows, desc->rows);
    for (cv::KeyPoint& k : *kps) {
      const cv::Vec3d x = to_image * cv::Vec3d(k.pt.x, k.pt.y, 1.0);
      k.pt = cv::Point2f(static_cast<float>(x[0] / x[2]), static_cast<float>(x[1] / x[2]));
    }
  }

  // The image SIFT runs on for a region (with a margin): rectified to a front view of its plane
  // when stereo finds one (the facade seen squarely, at a resolution fit for the logos' size),
  // else as seen, scaled down if large.
  void siftPatch(const cv::Mat& comp, const cv::Rect& box, const Surface& surface, const Candidates& cand, cv::Mat* patch,
                 cv::Matx33d* to_image) const {
    double logo_side = 0;
    for (const auto& cm : cand) logo_side = std::max({logo_side, cm.second->size_m[0], cm.second->size_m[1]});
    if (rectify(comp, box, surface, 1.2 * logo_side, patch, to_image)) return;
    const cv::Rect roi = grown(box, box.width / 5 + 2, box.height / 5 + 2) & c_.imageRect();
    const double f = std::min(1.0, opt_.sift_max_side / static_cast<double>(std::max(roi.width, roi.height)));
    *patch = c_.gray_l(roi);
    if (f < 1.0) cv::resize(c_.gray_l(roi), *patch, cv::Size(), f, f, cv::INTER_AREA);
    *to_image = cv::Matx33d(1 / f, 0, roi.x, 0, 1 / f, roi.y, 0, 0, 1);
  }

  // A front view of a region on its plane s: the patch and the homography from its pixels to
  // the image's. False if stereo found no plane for it. The patch frames the component's own
  // outline on the plane, not its image rectangle: seen obliquely, the rectangle's far corners
  // reach well beyond the logo on the plane and would leave it less than half the patch's side.
  bool rectify(const cv::Mat& comp, const cv::Rect& box, const Surface& s, double min_side, cv::Mat* patch,
               cv::Matx33d* to_image) const {
    if (!s.valid) return false;
    const StereoCamera& cam = c_.frame->camera;
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(comp.clone(), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
    float x0 = 1e9f, x1 = -1e9f, z0 = 1e9f, z1 = -1e9f;
    Eigen::Vector3d x, centre;
    for (const std::vector<cv::Point>& contour : contours)
      for (const cv::Point& q : contour) {
        if (!s.point(cam, q.x + box.x + 0.5, q.y + box.y + 0.5, &x)) return false;
        const cv::Point2f m = s.planar(x);
        x0 = std::min(x0, m.x), x1 = std::max(x1, m.x), z0 = std::min(z0, m.y), z1 = std::max(z1, m.y);
      }
    if (!s.point(cam, box.x + 0.5 * box.width, box.y + 0.5 * box.height, &centre)) return false;
    // A fifth as margin, and at least `min_side` m across: a part of a logo that its line art
    // cuts off from the rest (a component of the saturated mask) shows the rest too.
    const float mx = std::max((x1 - x0) / 5, static_cast<float>(min_side - (x1 - x0)) / 2);
    const float mz = std::max((z1 - z0) / 5, static_cast<float>(min_side - (z1 - z0)) / 2);
    x0 -= mx, x1 += mx, z0 -= mz, z1 += mz;
    const double w = x1 - x0, h = z1 - z0;
    if (!(w > 1e-3 && h > 1e-3) || std::max(w, h) > 3.0) return false;
    // Pixels per metre: the patch at most sift_max_side, no finer than the image itself.
    const double k = std::min(opt_.sift_max_side / std::max(w, h), 1.3 * cam.fx / centre.z());
    if (opt_.debug) std::fprintf(stderr, "  rectified: %.2f x %.2f m at %.0f px/m\n", w, h, k);
    const int pw = std::max(8, static_cast<int>(std::lround(w * k))), ph = std::max(8, static_cast<int>(std::lround(h * k)));
    *to_image = s.frontViewToImage(cam, k, x0, z1);
    cv::warpPerspective(c_.gray_l, *patch, cv::Mat(*to_image), cv::Size(pw, ph), cv::INTER_LINEAR | cv::WARP_INVERSE_MAP,
                        cv::BORDER_CONSTANT, cv::Scalar(128));
    return true;
  }

  // Logo m against the region's keypoints (image pixels): Lowe's ratio test, then a plausible
  // homography by RANSAC.
  Geo matchLogo(const cv::Mat& desc, const std::vector<cv::KeyPoint>& kps, const AppearanceModel& m) const {
    Geo g;
    std::vector<std::vector<cv::DMatch>> knn;
    matcher_.knnMatch(desc, m.descriptors, knn, 2);
    std::vector<cv::Point2f> src, dst;
    for (const auto& pair : knn) {
      if (pair.size() < 2 || pair[0].distance >= opt_.ratio * pair[1].distance) continue;
      src.push_back(m.keypoints[pair[0].trainIdx].pt);
      dst.push_back(kps[pair[0].queryIdx].pt);
    }
    if (static_cast<int>(src.size()) < opt_.min_sift_matches) return g;
    std::vector<uint8_t> inl;
    cv::Mat h = cv::findHomography(src, dst, cv::RANSAC, opt_.ransac_px * c_.scale, inl, 2000, 0.995);
    if (!h.empty() && plausible(h, m.image.size())) {
      g.h = h;
      g.inliers = static_cast<int>(std::count(inl.begin(), inl.end(), 1));
    }
    return g;
  }

  // The logo's image under homography h: convex, not mirrored, of logo size, not too oblique.
  bool plausible(const cv::Mat& h, const cv::Size& model) const {
    const float w = static_cast<float>(model.width), hh = static_cast<float>(model.height);
    std::vector<cv::Point2f> c = {{0, 0}, {w, 0}, {w, hh}, {0, hh}}, q;
    cv::perspectiveTransform(c, q, h);
    if (!cv::isContourConvex(q)) return false;
    const double a = cv::contourArea(q, true);
    if (a < c_.area(opt_.min_area_symbol)) return false;  // negative: mirrored
    const double d1 = cv::norm(q[2] - q[0]), d2 = cv::norm(q[3] - q[1]);
    if (std::max(d1, d2) > 5 * std::min(d1, d2)) return false;
    for (int i = 0; i < 4; ++i) {
      const double s = cv::norm(q[(i + 1) % 4] - q[i]), t = cv::norm(q[(i + 2) % 4] - q[(i + 1) % 4]);
      if (s < 4 * c_.scale || std::max(s, t) > 8 * std::min(s, t)) return false;
    }
    return true;
  }

  // The percept's region from logo (*ms)[gi]'s homography: its quadrilateral, located on the
  // quadrilateral's plane and measured there; false if it is too small.
  bool logoRegion(const cv::Mat& homography, size_t gi, std::vector<Measurement>* ms, Percept* p) const {
    const cv::Size size = c_.hsv.size();
    const AppearanceModel* m = (*ms)[gi].model;
    const float w = static_cast<float>(m->image.cols), h = static_cast<float>(m->image.rows);
    std::vector<cv::Point2f> corners = {{-0.5f, -0.5f}, {w - 0.5f, -0.5f}, {w - 0.5f, h - 0.5f}, {-0.5f, h - 0.5f}};
    std::vector<cv::Point2f> quad, centre = {{w / 2 - 0.5f, h / 2 - 0.5f}};
    cv::perspectiveTransform(corners, quad, homography);
    cv::perspectiveTransform(centre, centre, homography);
    p->outline = quad;
    const cv::Rect region = cv::boundingRect(quad) & c_.imageRect();
    if (region.area() < c_.area(opt_.min_area_symbol)) return false;
    cv::Mat mask = cv::Mat::zeros(region.size(), CV_8UC1);
    std::vector<cv::Point> poly;
    for (const cv::Point2f& q : quad) poly.emplace_back(cvRound(q.x - region.x), cvRound(q.y - region.y));
    cv::fillConvexPoly(mask, poly, 255);
    p->roi = region;
    p->truncated = touchesBorder(cv::boundingRect(quad), size, -1);
    p->pixel = c_.imageRect().contains(cv::Point(cvRound(centre[0].x), cvRound(centre[0].y)))
                   ? cv::Point2d(centre[0].x, centre[0].y)
                   : nearestInMask(mask, region, centre[0].x, centre[0].y);
    p->hue = roiHistogram(c_.hsv, region, mask);
    // The hue correlation of the whole logo, not just its saturated part.
    for (Measurement& me : *ms) me.hue_correlation = correlation(p->hue, me.model->hue_histogram);
    // Only the model the homography belongs to has a size; others are measured as found.
    const Surface surf = c_.localise(p, mask, region, kNearRegionDisparity);
    if (!surf.valid) return true;
    std::vector<Eigen::Vector3d> c3(4);
    for (int i = 0; i < 4; ++i)
      if (!surf.point(c_.frame->camera, quad[i].x, quad[i].y, &c3[i])) return true;
    const double wm = 0.5 * ((c3[1] - c3[0]).norm() + (c3[2] - c3[3]).norm());
    const double hm = 0.5 * ((c3[3] - c3[0]).norm() + (c3[2] - c3[1]).norm());
    (*ms)[gi].size_m = std::sqrt(wm * hm);
    return true;
  }

  // The percept's region when no logo's homography was found: the saturated component.
  void componentRegion(const cv::Mat& comp, const cv::Rect& box, const cv::Point2d& centroid, const HueHistogram& hist,
                       Percept* p) const {
    p->roi = box;
    p->truncated = touchesBorder(box, c_.hsv.size());
    p->pixel = nearestInMask(comp, box, centroid.x, centroid.y);
    p->hue = hist;
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(comp.clone(), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
    p->outline = outlineOf(contours, box);
    c_.localise(p, comp, box);
  }

  // Where a region was seen, in odom: SIFT's misses are remembered by it.
  struct Sighting {
    Eigen::Vector3d region, camera;  // m, odom
    double area = 0;                 // px
    double time = 0;                 // s
  };

  // The sighting of a region of a walk: false without the camera's pose or the region's plane.
  std::optional<Sighting> sightingOf(const Surface& s, const cv::Rect& box, int area) const {
    const StereoFrame& f = *c_.frame;
    if (!f.has_pose || opt_.sift_revisit <= 0) return std::nullopt;
    Eigen::Vector3d centre;
    if (!s.point(f.camera, box.x + 0.5 * box.width, box.y + 0.5 * box.height, &centre)) return std::nullopt;
    return Sighting{f.left_in_odom * centre, f.left_in_odom.translation(), static_cast<double>(area), f.time};
  }

  // Whether SIFT missed on this region shortly before, seen as it is now.
  bool missedRecently(const Sighting& now) const {
    return std::any_of(misses_.begin(), misses_.end(), [&](const Sighting& m) {
      return now.time > m.time && now.time - m.time < opt_.sift_revisit && (now.region - m.region).norm() < 0.25 &&
             (now.camera - m.camera).norm() < 0.5 && now.area < 1.3 * m.area;
    });
  }

  void remember(const Sighting& miss) {
    const double t = miss.time;
    misses_.erase(std::remove_if(misses_.begin(), misses_.end(), [&](const Sighting& m) { return t - m.time >= opt_.sift_revisit; }),
                  misses_.end());
    misses_.push_back(miss);
  }

  const Context& c_;
  const RecognizerOptions& opt_;
  const std::vector<const AppearanceModel*> symbols_;
  const cv::Ptr<cv::SIFT> sift_;
  const cv::BFMatcher matcher_{cv::NORM_L2};
  std::vector<Sighting> misses_;  // oldest first
};

}  // namespace

std::unique_ptr<Recogniser> symbolRecogniser(const Context& c) { return std::make_unique<SymbolRecogniser>(c); }

}  // namespace landmark_anchoring::recognition
