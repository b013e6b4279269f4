#include "landmark_anchoring/recognition.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <cmath>
#include <numeric>
#include <opencv2/calib3d.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

namespace landmark_anchoring {
namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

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
};

Surface makeSurface(const DisparityPlane& d, const StereoCamera& cam, const Eigen::Vector3d& up) {
  Surface s;
  s.disparity = d;
  if (!d.valid) return s;
  const Eigen::Vector3d raw(d.a * cam.fx, d.b * cam.fy, d.a * cam.cx + d.b * cam.cy + d.c);
  const double norm = raw.norm();
  if (norm < 1e-12) return s;
  s.n_away = raw / norm;
  s.offset = cam.fx * cam.baseline / norm;
  // e2: "up" within the plane (for a horizontal plane: the camera's forward direction).
  Eigen::Vector3d e2 = up - up.dot(s.n_away) * s.n_away;
  if (e2.norm() < 0.3) {
    const Eigen::Vector3d f(0, 0, 1);
    e2 = f - f.dot(s.n_away) * s.n_away;
  }
  s.e2 = e2.normalized();
  s.e1 = s.n_away.cross(s.e2).normalized();  // to the right, seen from the camera
  s.valid = true;
  return s;
}

bool touchesBorder(const cv::Rect& r, const cv::Size& size, int margin = 1) {
  return r.x <= margin || r.y <= margin || r.x + r.width >= size.width - margin || r.y + r.height >= size.height - margin;
}

// The pixel of `mask` (roi coordinates) nearest to (cx, cy) (image coordinates).
cv::Point2d nearestInMask(const cv::Mat& mask, const cv::Rect& roi, double cx, double cy) {
  const int x = static_cast<int>(std::lround(cx)) - roi.x, y = static_cast<int>(std::lround(cy)) - roi.y;
  if (x >= 0 && y >= 0 && x < mask.cols && y < mask.rows && mask.at<uint8_t>(y, x)) return {cx, cy};
  double best = 1e18;
  cv::Point2d out(cx, cy);
  for (int j = 0; j < mask.rows; ++j) {
    const uint8_t* m = mask.ptr<uint8_t>(j);
    for (int i = 0; i < mask.cols; ++i) {
      if (!m[i]) continue;
      const double d = (i + roi.x - cx) * (i + roi.x - cx) + (j + roi.y - cy) * (j + roi.y - cy);
      if (d < best) best = d, out = cv::Point2d(i + roi.x, j + roi.y);
    }
  }
  return out;
}

// Pixels of an HSV image within [lo, hi] per channel. The hue (0-179) is a circle: lo[0] < 0 or
// hi[0] > 179 takes in the other end of it too (reds).
cv::Mat inHsvRange(const cv::Mat& hsv, const cv::Vec3i& lo, const cv::Vec3i& hi) {
  cv::Mat mask;
  cv::inRange(hsv, cv::Scalar(std::max(0, lo[0]), lo[1], lo[2]), cv::Scalar(std::min(179, hi[0]), hi[1], hi[2]), mask);
  if (lo[0] < 0 || hi[0] > 179) {
    cv::Mat wrap;
    if (lo[0] < 0) cv::inRange(hsv, cv::Scalar(180 + lo[0], lo[1], lo[2]), cv::Scalar(179, hi[1], hi[2]), wrap);
    else cv::inRange(hsv, cv::Scalar(0, lo[1], lo[2]), cv::Scalar(hi[0] - 180, hi[1], hi[2]), wrap);
    mask |= wrap;
  }
  return mask;
}

// The outline of a component (the contour with the most points), in image pixels: the contours
// were found in its box.
std::vector<cv::Point2f> outlineOf(const std::vector<std::vector<cv::Point>>& contours, const cv::Rect& box) {
  std::vector<cv::Point2f> outline;
  if (contours.empty()) return outline;
  size_t big = 0;
  for (size_t i = 1; i < contours.size(); ++i)
    if (contours[i].size() > contours[big].size()) big = i;
  for (const cv::Point& q : contours[big]) outline.emplace_back(static_cast<float>(q.x + box.x), static_cast<float>(q.y + box.y));
  return outline;
}

cv::Mat dilated(const cv::Mat& mask, int r) {
  if (r <= 0) return mask.clone();
  cv::Mat out;
  cv::dilate(mask, out, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(2 * r + 1, 2 * r + 1)));
  return out;
}

HueHistogram roiHistogram(const cv::Mat& hsv, const cv::Rect& roi, const cv::Mat& mask) {
  return hueHistogram(hsv(roi), mask);
}

}  // namespace

void placeInOdom(const StereoFrame& frame, Percept* p) {
  p->distance = p->position_camera.norm();
  const Eigen::Isometry3d& t = frame.left_in_odom;
  if (frame.has_pose) {
    p->position = t * p->position_camera;
    p->covariance = t.linear() * p->covariance_camera * t.linear().transpose();
    const Eigen::Vector3d f = t.linear().col(2);
    const Eigen::Vector3d d = p->position - t.translation();
    p->bearing = std::atan2(f.x() * d.y() - f.y() * d.x(), f.x() * d.x() + f.y() * d.y());
  } else {
    p->position = p->position_camera;
    p->covariance = p->covariance_camera;
    p->bearing = std::atan2(-p->position_camera.x(), p->position_camera.z());
  }
}

struct Recognizer::Impl {
  const ModelLibrary& models;
  const RecognizerOptions& opt;
  cv::Ptr<cv::SIFT> sift;
  cv::BFMatcher matcher{cv::NORM_L2};
  StereoMatcher stereo;
  std::vector<ConceptRegion> regions;  // g(model), by model index
  std::vector<const AppearanceModel*> symbols, colors, shapes, textures;
  static constexpr double kSilhouettePerMetre = 100.0;  // px/m of the silhouette comparison
  std::vector<cv::Mat> silhouettes;  // Shape models' wall masks (CV_32F 0/1), by shapes index

  // Per frame.
  const StereoFrame* frame = nullptr;
  cv::Mat hsv, gray_l, gray_r;
  Eigen::Vector3d up_cam = Eigen::Vector3d(0, -1, 0);
  double scale = 1.0;

  Impl(const ModelLibrary& m, const RecognizerOptions& o) : models(m), opt(o), stereo(o.stereo) {
    sift = cv::SIFT::create(0, 3, opt.sift_contrast, 10, 1.6);
    for (const AppearanceModel& model : models.models()) regions.push_back(groundPredicate(model));
    symbols = models.ofClass(FeatureClass::kSymbol);
    colors = models.ofClass(FeatureClass::kColor);
    shapes = models.ofClass(FeatureClass::kShape);
    textures = models.ofClass(FeatureClass::kTexture);
    for (const AppearanceModel* m : shapes) {
      // The model facade's wall (its colour), metric: the silhouette of wall and openings.
      cv::Mat img, hsvm, mask, f;
      cv::resize(m->image, img,
                 cv::Size(std::max(8, static_cast<int>(std::lround(m->size_m[0] * kSilhouettePerMetre))),
                          std::max(8, static_cast<int>(std::lround(m->size_m[1] * kSilhouettePerMetre)))),
                 0, 0, cv::INTER_AREA);
      cv::cvtColor(img, hsvm, cv::COLOR_BGR2HSV);
      mask = inHsvRange(hsvm, m->wall_lo, m->wall_hi);
      mask.convertTo(f, CV_32F, 1.0 / 255);
      silhouettes.push_back(f);
    }
  }

  const ConceptRegion& regionOf(const AppearanceModel* m) const {
    return regions[static_cast<size_t>(m - models.models().data())];
  }

  int area(int a) const { return std::max(4, static_cast<int>(a * scale * scale)); }

  // The components of `mask` (closed first: gaps up to 4 px at 320 x 240 are bridged, mortar
  // lines and the like) of at least `min_area` pixels, each given to `each` as a percept (its
  // box, truncation, pixel nearest the centroid, hue histogram) with the component's mask in
  // the box.
  template <typename Each>
  void forEachBlob(cv::Mat* mask, int min_area, const Each& each) const {
    const int k = std::max(1, static_cast<int>(std::lround(2 * scale)));
    cv::morphologyEx(*mask, *mask, cv::MORPH_CLOSE, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(2 * k + 1, 2 * k + 1)));
    cv::Mat labels, stats, centroids;
    const int n = cv::connectedComponentsWithStats(*mask, labels, stats, centroids, 8, CV_32S);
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
  Surface localise(Percept* p, const cv::Mat& mask, const cv::Rect& roi, bool use_prior = false) {
    const DisparityPlane plane = stereo.fitPlane(mask, roi, use_prior);
    Surface s = makeSurface(plane, frame->camera, up_cam);
    if (!s.valid) return s;
    p->stereo_points = plane.points;
    p->stereo_residual = plane.residual;
    const StereoPoint sp = stereo.locate(plane, p->pixel.x, p->pixel.y);
    if (sp.valid && sp.position.z() > 0) {
      p->localised = true;
      p->position_camera = sp.position;
      p->covariance_camera = sp.covariance;
      p->normal = -s.n_away;
      placeInOdom(*frame, p);
      if (frame->has_pose) p->normal = frame->left_in_odom.linear() * (-s.n_away);
    }
    return s;
  }

  // Names the percept after the best of the measured models; false if none reaches the
  // candidate level.
  bool decide(Percept* p, std::vector<Measurement>& ms) {
    double best = -1, second = -1;
    const Measurement* bm = nullptr;
    const Measurement* sm = nullptr;
    for (const Measurement& m : ms) {
      const double mu = regionOf(m.model).membership(sensorModel(m), m.size_truncated);
      if (mu > best) {
        second = best, sm = bm;
        best = mu, bm = &m;
      } else if (mu > second) {
        second = mu, sm = &m;
      }
    }
    if (!bm || best < opt.candidate) return false;
    p->measurement = *bm;
    p->knoxel = sensorModel(*bm);
    p->name = bm->model->name;
    p->feature_class = bm->model->feature_class;
    p->definite = bm->model->definite;
    p->confidence = best;
    p->weak = best < opt.accept;
    if (sm) {
      p->runner_up = sm->model->name;
      p->runner_up_confidence = std::max(0.0, second);
    }
    return true;
  }

  // ------------------------------------------------------------------ Symbol
  void recogniseSymbols(std::vector<Percept>& out) {
    if (symbols.empty()) return;
    cv::Mat sat;
    cv::inRange(hsv, cv::Scalar(0, opt.sat_min, opt.val_min), cv::Scalar(180, 255, 255), sat);
    const int k = std::max(1, static_cast<int>(std::lround(scale)));
    cv::morphologyEx(sat, sat, cv::MORPH_CLOSE, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(2 * k + 1, 2 * k + 1)));
    cv::Mat labels, stats, centroids;
    const int n = cv::connectedComponentsWithStats(sat, labels, stats, centroids, 8, CV_32S);
    const cv::Size size = hsv.size();
    // Largest first; a part of a logo already found (inside its quadrilateral) is skipped.
    std::vector<int> order;
    for (int c = 1; c < n; ++c)
      if (stats.at<int>(c, cv::CC_STAT_AREA) >= area(opt.min_area_symbol)) order.push_back(c);
    std::stable_sort(order.begin(), order.end(),
                     [&](int a, int b) { return stats.at<int>(a, cv::CC_STAT_AREA) > stats.at<int>(b, cv::CC_STAT_AREA); });
    std::vector<std::vector<cv::Point2f>> found;
    for (int c : order) {
      const cv::Rect box(stats.at<int>(c, 0), stats.at<int>(c, 1), stats.at<int>(c, 2), stats.at<int>(c, 3));
      if (box.width < 8 * scale || box.height < 8 * scale) continue;
      const cv::Point2f cc(static_cast<float>(centroids.at<double>(c, 0)), static_cast<float>(centroids.at<double>(c, 1)));
      if (std::any_of(found.begin(), found.end(), [&](const auto& q) { return cv::pointPolygonTest(q, cc, false) >= 0; }))
        continue;
      cv::Mat comp = labels(box) == c;
      const HueHistogram hist = roiHistogram(hsv, box, comp);
      // Logos worth a SIFT match, by hue.
      std::vector<std::pair<double, const AppearanceModel*>> cand;
      for (const AppearanceModel* m : symbols) {
        const double r = correlation(hist, m->hue_histogram);
        if (r >= opt.min_hue_correlation) cand.emplace_back(r, m);
      }
      if (opt.debug) {
        std::fprintf(stderr, "symbol: component %dx%d at (%d,%d) area %d:", box.width, box.height, box.x, box.y,
                     stats.at<int>(c, cv::CC_STAT_AREA));
        for (const AppearanceModel* m : symbols) std::fprintf(stderr, " %s %.2f", m->name.c_str(), correlation(hist, m->hue_histogram));
        std::fprintf(stderr, "\n");
      }
      if (cand.empty()) continue;
      std::sort(cand.begin(), cand.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
      if (cand.size() > 2) cand.resize(2);
      // SIFT on the region (with a margin): rectified to a front view of its plane when stereo
      // finds one (the facade seen squarely, at a resolution fit for the logo's size), else
      // as seen, scaled down if large.
      cv::Mat patch;
      cv::Matx33d to_image = cv::Matx33d::eye();  // patch pixel -> image pixel
      double logo_side = 0;
      for (const auto& cm : cand) logo_side = std::max({logo_side, cm.second->size_m[0], cm.second->size_m[1]});
      if (!rectify(comp, box, 1.2 * logo_side, &patch, &to_image)) {
        const int mx = box.width / 5 + 2, my = box.height / 5 + 2;
        const cv::Rect roi = cv::Rect(box.x - mx, box.y - my, box.width + 2 * mx, box.height + 2 * my) & cv::Rect(0, 0, size.width, size.height);
        const double f = std::min(1.0, opt.sift_max_side / static_cast<double>(std::max(roi.width, roi.height)));
        patch = gray_l(roi);
        if (f < 1.0) cv::resize(gray_l(roi), patch, cv::Size(), f, f, cv::INTER_AREA);
        to_image = cv::Matx33d(1 / f, 0, roi.x, 0, 1 / f, roi.y, 0, 0, 1);
      }
      std::vector<cv::KeyPoint> kps;
      cv::Mat desc;
      sift->detectAndCompute(patch, cv::noArray(), kps, desc);
      if (opt.debug) std::fprintf(stderr, "  SIFT patch %dx%d: %d keypoints\n", patch.cols, patch.rows, desc.rows);
      std::vector<Measurement> ms;
      struct Geo {
        cv::Mat h;
        int inliers = 0;
      };
      std::vector<Geo> geos;
      for (const auto& [r, m] : cand) {
        Measurement me;
        me.model = m;
        me.hue_correlation = r;
        me.sift_inliers = 0;
        Geo g;
        if (desc.rows >= opt.min_sift_matches) {
          std::vector<std::vector<cv::DMatch>> knn;
          matcher.knnMatch(desc, m->descriptors, knn, 2);
          std::vector<cv::Point2f> src, dst;
          for (const auto& pair : knn) {
            if (pair.size() < 2 || pair[0].distance >= opt.ratio * pair[1].distance) continue;
            src.push_back(m->keypoints[pair[0].trainIdx].pt);
            const cv::Point2f q = kps[pair[0].queryIdx].pt;
            const cv::Vec3d x = to_image * cv::Vec3d(q.x, q.y, 1.0);
            dst.emplace_back(static_cast<float>(x[0] / x[2]), static_cast<float>(x[1] / x[2]));
          }
          if (static_cast<int>(src.size()) >= opt.min_sift_matches) {
            std::vector<uint8_t> inl;
            cv::Mat h = cv::findHomography(src, dst, cv::RANSAC, opt.ransac_px * scale, inl, 2000, 0.995);
            if (!h.empty() && plausible(h, m->image.size())) {
              g.h = h;
              g.inliers = static_cast<int>(std::count(inl.begin(), inl.end(), 1));
            }
          }
        }
        me.sift_inliers = g.inliers;
        if (opt.debug) std::fprintf(stderr, "  %s: %d homography inliers\n", m->name.c_str(), g.inliers);
        ms.push_back(me);
        geos.push_back(g);
      }
      // The region of the logo: its quadrilateral if one was found, else the component.
      int gi = 0;
      for (size_t i = 1; i < geos.size(); ++i)
        if (geos[i].inliers > geos[gi].inliers) gi = static_cast<int>(i);
      Percept p;
      p.feature_class = FeatureClass::kSymbol;
      cv::Mat mask;
      cv::Rect region;
      Surface surf;
      if (geos[gi].inliers > 0) {
        const AppearanceModel* m = ms[gi].model;
        const float w = static_cast<float>(m->image.cols), h = static_cast<float>(m->image.rows);
        std::vector<cv::Point2f> corners = {{-0.5f, -0.5f}, {w - 0.5f, -0.5f}, {w - 0.5f, h - 0.5f}, {-0.5f, h - 0.5f}};
        std::vector<cv::Point2f> quad, centre = {{w / 2 - 0.5f, h / 2 - 0.5f}};
        cv::perspectiveTransform(corners, quad, geos[gi].h);
        cv::perspectiveTransform(centre, centre, geos[gi].h);
        p.outline = quad;
        region = cv::boundingRect(quad) & cv::Rect(0, 0, size.width, size.height);
        if (region.area() < area(opt.min_area_symbol)) continue;
        mask = cv::Mat::zeros(region.size(), CV_8UC1);
        std::vector<cv::Point> poly;
        for (const cv::Point2f& q : quad) poly.emplace_back(cvRound(q.x - region.x), cvRound(q.y - region.y));
        cv::fillConvexPoly(mask, poly, 255);
        p.roi = region;
        p.truncated = touchesBorder(cv::boundingRect(quad), size, -1);
        p.pixel = cv::Rect(0, 0, size.width, size.height).contains(cv::Point(cvRound(centre[0].x), cvRound(centre[0].y)))
                      ? cv::Point2d(centre[0].x, centre[0].y)
                      : nearestInMask(mask, region, centre[0].x, centre[0].y);
        p.hue = roiHistogram(hsv, region, mask);
        // The hue correlation of the whole logo, not just its saturated part.
        for (Measurement& me : ms) me.hue_correlation = correlation(p.hue, me.model->hue_histogram);
        surf = localise(&p, mask, region, true);
        if (surf.valid) {
          std::vector<Eigen::Vector3d> c3(4);
          bool ok = true;
          for (int i = 0; i < 4 && ok; ++i) ok = surf.point(frame->camera, quad[i].x, quad[i].y, &c3[i]);
          if (ok) {
            const double wm = 0.5 * ((c3[1] - c3[0]).norm() + (c3[2] - c3[3]).norm());
            const double hm = 0.5 * ((c3[3] - c3[0]).norm() + (c3[2] - c3[1]).norm());
            ms[gi].size_m = std::sqrt(wm * hm);
          }
        }
        // Only the model the homography belongs to has a size; others are measured as found.
      } else {
        region = box;
        mask = comp;
        p.roi = box;
        p.truncated = touchesBorder(box, size);
        const double cx = centroids.at<double>(c, 0), cy = centroids.at<double>(c, 1);
        p.pixel = nearestInMask(comp, box, cx, cy);
        p.hue = hist;
        std::vector<std::vector<cv::Point>> contours;
        cv::findContours(comp.clone(), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
        p.outline = outlineOf(contours, box);
        localise(&p, comp, box);
      }
      if (!decide(&p, ms)) continue;
      if (p.measurement.sift_inliers <= 0) p.weak = true;  // never recognised by colour alone
      if (!p.weak && geos[gi].inliers > 0) found.push_back(p.outline);
      out.push_back(std::move(p));
    }
  }

  // A front view of the plane of a region: the patch and the homography from its pixels to
  // the image's. False if stereo finds no plane for it. The patch frames the component's own
  // outline on the plane, not its image rectangle: seen obliquely, the rectangle's far corners
  // reach well beyond the logo on the plane and would leave it less than half the patch's side.
  bool rectify(const cv::Mat& comp, const cv::Rect& box, double min_side, cv::Mat* patch, cv::Matx33d* to_image) {
    const DisparityPlane plane = stereo.fitPlane(comp, box, true);
    const Surface s = makeSurface(plane, frame->camera, up_cam);
    if (!s.valid) return false;
    const StereoCamera& cam = frame->camera;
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
    const double k = std::min(opt.sift_max_side / std::max(w, h), 1.3 * cam.fx / centre.z());
    if (opt.debug) std::fprintf(stderr, "  rectified: %.2f x %.2f m at %.0f px/m\n", w, h, k);
    const int pw = std::max(8, static_cast<int>(std::lround(w * k))), ph = std::max(8, static_cast<int>(std::lround(h * k)));
    // Patch pixel (i, j) -> plane point: o + (x0 + i / k) e1 + (z1 - j / k) e2 (offset along n).
    const Eigen::Vector3d o = s.offset * s.n_away;
    Eigen::Matrix3d a;  // columns: d/di, d/dj, constant (camera frame)
    a.col(0) = s.e1 / k;
    a.col(1) = -s.e2 / k;
    a.col(2) = o + (x0 - s.e1.dot(o)) * s.e1 + (z1 - s.e2.dot(o)) * s.e2;
    Eigen::Matrix3d kmat;
    kmat << cam.fx, 0, cam.cx, 0, cam.fy, cam.cy, 0, 0, 1;
    const Eigen::Matrix3d hm = kmat * a;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) (*to_image)(r, c) = hm(r, c);
    cv::warpPerspective(gray_l, *patch, cv::Mat(*to_image), cv::Size(pw, ph), cv::INTER_LINEAR | cv::WARP_INVERSE_MAP,
                        cv::BORDER_CONSTANT, cv::Scalar(128));
    return true;
  }

  bool plausible(const cv::Mat& h, const cv::Size& model) const {
    const float w = static_cast<float>(model.width), hh = static_cast<float>(model.height);
    std::vector<cv::Point2f> c = {{0, 0}, {w, 0}, {w, hh}, {0, hh}}, q;
    cv::perspectiveTransform(c, q, h);
    if (!cv::isContourConvex(q)) return false;
    const double a = cv::contourArea(q, true);
    if (a < area(opt.min_area_symbol)) return false;  // negative: mirrored
    const double d1 = cv::norm(q[2] - q[0]), d2 = cv::norm(q[3] - q[1]);
    if (std::max(d1, d2) > 5 * std::min(d1, d2)) return false;
    for (int i = 0; i < 4; ++i) {
      const double s = cv::norm(q[(i + 1) % 4] - q[i]), t = cv::norm(q[(i + 2) % 4] - q[(i + 1) % 4]);
      if (s < 4 * scale || std::max(s, t) > 8 * std::min(s, t)) return false;
    }
    return true;
  }

  // Moves the percept's point to pixel (u, v) of surface s.
  void relocate(Percept* p, const Surface& s, double u, double v) {
    p->pixel = cv::Point2d(u, v);
    p->localised = false;
    const StereoPoint sp = stereo.locate(s.disparity, u, v);
    if (!sp.valid) return;
    p->localised = true;
    p->position_camera = sp.position;
    p->covariance_camera = sp.covariance;
    placeInOdom(*frame, p);
  }

  // Moves a Color percept's point to its patch's centre on its plane (seen at a grazing angle,
  // the centroid of its image lies towards its near edge), kept within where its plane's
  // points are (a plane fitted to part of a cut-off or occluded patch is not known beyond).
  void relocateToCentre(Percept* p, const Surface& s, const cv::Mat& comp) {
    std::vector<cv::Point2f> planar;
    Eigen::Vector3d x;
    for (const cv::Point2f& q : p->outline)
      if (s.point(frame->camera, q.x, q.y, &x)) planar.push_back(s.planar(x));
    if (planar.size() < 3) return;
    const cv::Moments mo = cv::moments(planar);
    if (std::abs(mo.m00) < 1e-9) return;
    const Eigen::Vector3d c = s.offset * s.n_away + (mo.m10 / mo.m00) * s.e1 + (mo.m01 / mo.m00) * s.e2;
    const StereoCamera& cam = frame->camera;
    const cv::Rect& in = s.disparity.inlier_box;
    const double u = std::clamp(cam.fx * c.x() / c.z() + cam.cx, double(in.x), double(in.x + in.width - 1));
    const double v = std::clamp(cam.fy * c.y() / c.z() + cam.cy, double(in.y), double(in.y + in.height - 1));
    const cv::Point2d q = nearestInMask(comp, p->roi, u, v);
    relocate(p, s, q.x, q.y);
  }

  // An outline of the left image on the surface's plane, odom x y (points off the plane skipped).
  std::vector<Eigen::Vector2d> footprintOf(const std::vector<cv::Point2f>& outline, const Surface& s) const {
    std::vector<Eigen::Vector2d> out;
    Eigen::Vector3d x;
    for (const cv::Point2f& q : outline)
      if (s.point(frame->camera, q.x, q.y, &x)) out.push_back((frame->left_in_odom * x).head<2>());
    return out;
  }

  // ------------------------------------------------------------------ Color
  void recogniseColors(std::vector<Percept>& out) {
    const cv::Size size = hsv.size();
    for (const AppearanceModel* m : colors) {
      cv::Mat mask = inHsvRange(hsv, {m->hue_centre - m->hue_tolerance, m->sat_min, m->val_min},
                                {m->hue_centre + m->hue_tolerance, 255, 255});
      forEachBlob(&mask, area(opt.min_area_color), [&](Percept p, const cv::Mat& comp) {
        const cv::Rect box = p.roi;
        std::vector<std::vector<cv::Point>> contours;
        cv::findContours(comp.clone(), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
        if (contours.empty()) return;
        p.outline = outlineOf(contours, box);
        // The patch's plane: its colour edges and markings, a little beyond its outline.
        const int grow = std::max(1, static_cast<int>(std::lround(2 * scale)));
        const cv::Rect gbox = cv::Rect(box.x - grow, box.y - grow, box.width + 2 * grow, box.height + 2 * grow) &
                              cv::Rect(0, 0, size.width, size.height);
        cv::Mat gmask = cv::Mat::zeros(gbox.size(), CV_8UC1);
        comp.copyTo(gmask(cv::Rect(box.x - gbox.x, box.y - gbox.y, box.width, box.height)));
        const Surface s = localise(&p, dilated(gmask, grow), gbox);
        if (s.valid) relocateToCentre(&p, s, comp);
        Measurement me;
        me.model = m;
        me.hue_correlation = correlation(p.hue, m->hue_histogram);
        me.size_truncated = p.truncated;
        bool flat = false;
        if (s.valid) {
          const double tilt = std::abs(s.n_away.dot(up_cam));
          flat = tilt > 0.85 && s.disparity.points >= 8;
          if (flat && frame->has_pose && p.localised) flat = std::abs(p.position.z()) < 0.05;  // on the ground
          std::vector<cv::Point2f> planar;
          Eigen::Vector3d x;
          for (const cv::Point2f& q : p.outline)
            if (s.point(frame->camera, q.x, q.y, &x)) planar.push_back(s.planar(x));
          if (planar.size() >= 3) {
            const cv::RotatedRect r = cv::minAreaRect(planar);
            me.size_m = std::max(r.size.width, r.size.height);
          }
          if (m->on_ground && flat && frame->has_pose) p.footprint = {footprintOf(p.outline, s)};
        }
        if (m->on_ground && !flat) return;
        std::vector<Measurement> ms{me};
        if (!decide(&p, ms)) return;
        out.push_back(std::move(p));
      });
    }
  }

  // ------------------------------------------------------------------ openings on a wall
  struct Hole {
    std::vector<cv::Point> contour;  // image
    cv::Rect box;
    std::vector<cv::Point2f> metric;  // on the wall's plane, m
    float width = 0, height = 0;
  };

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
        if (!s.point(frame->camera, q.x + box.x, q.y + box.y, &x)) continue;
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

  // The wall mask of a component seen squarely (rectified onto its plane, metric) correlated
  // with the model's silhouette at the best offset: 1 = the same pattern of wall and
  // openings. Unseen parts count as "unknown" (0.5).
  double silhouetteMatch(const cv::Mat& wall_mask, const cv::Rect& box, const Surface& s, const cv::Mat& model) const {
    const StereoCamera& cam = frame->camera;
    float x0 = 1e9f, x1 = -1e9f, z0 = 1e9f, z1 = -1e9f;
    Eigen::Vector3d x;
    for (const cv::Point2f& q : {cv::Point2f(box.x, box.y), cv::Point2f(box.x + box.width, box.y),
                                 cv::Point2f(box.x, box.y + box.height), cv::Point2f(box.x + box.width, box.y + box.height)}) {
      if (!s.point(cam, q.x, q.y, &x)) return 0;
      const cv::Point2f m = s.planar(x);
      z0 = std::min(z0, m.y), z1 = std::max(z1, m.y);
    }
    // Along the wall: the region's width at its middle row (a slanted wall's corners reach far).
    for (const cv::Point2f& q : {cv::Point2f(box.x, box.y + 0.5f * box.height), cv::Point2f(box.x + box.width, box.y + 0.5f * box.height)}) {
      if (!s.point(cam, q.x, q.y, &x)) return 0;
      const float m = s.planar(x).x;
      x0 = std::min(x0, m), x1 = std::max(x1, m);
    }
    const double k = kSilhouettePerMetre;
    const double mw = 1.3 * model.cols / k, mh = 1.3 * model.rows / k;
    if (x1 - x0 > mw) {  // at most 1.3 times the model (centred on the region)
      const double c = 0.5 * (x0 + x1);
      x0 = static_cast<float>(c - mw / 2), x1 = static_cast<float>(c + mw / 2);
    }
    if (frame->has_pose) {
      // Heights are known: compare from the ground to a little above the model's top.
      const double h = frame->left_in_odom.translation().z();
      z0 = static_cast<float>(std::max<double>(z0, -h - 0.02));
      z1 = static_cast<float>(std::min<double>(z1, model.rows / k - h + 0.05));
    } else if (z1 - z0 > mh) {
      const double c = 0.5 * (z0 + z1);
      z0 = static_cast<float>(c - mh / 2), z1 = static_cast<float>(c + mh / 2);
    }
    const int pw = static_cast<int>(std::lround((x1 - x0) * k)), ph = static_cast<int>(std::lround((z1 - z0) * k));
    if (pw < 10 || ph < 10) return 0;
    const Eigen::Vector3d o = s.offset * s.n_away;
    Eigen::Matrix3d a;
    a.col(0) = s.e1 / k;
    a.col(1) = -s.e2 / k;
    a.col(2) = o + (x0 - s.e1.dot(o)) * s.e1 + (z1 - s.e2.dot(o)) * s.e2;
    Eigen::Matrix3d kmat;
    kmat << cam.fx, 0, cam.cx, 0, cam.fy, cam.cy, 0, 0, 1;
    const Eigen::Matrix3d hm = kmat * a;
    cv::Mat h(3, 3, CV_64F);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) h.at<double>(r, c) = hm(r, c);
    cv::Mat wall_f, obs, valid;
    wall_mask.convertTo(wall_f, CV_32F, 1.0 / 255);
    cv::warpPerspective(wall_f, obs, h, cv::Size(pw, ph), cv::INTER_LINEAR | cv::WARP_INVERSE_MAP, cv::BORDER_CONSTANT,
                        cv::Scalar(-1));
    obs.setTo(0.5f, obs < 0);  // outside the image: unknown
    cv::Mat result;
    if (frame->has_pose) {
      // Heights are known (odom's z = 0 is the ground): only the offset along the wall is
      // searched. Row j of the patch is at height z1 - j / k + camera height; model row i at
      // (rows - 0.5 - i) / k.
      const double top = z1 + frame->left_in_odom.translation().z();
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
    return std::isfinite(best) ? std::max(0.0, best) : 0.0;
  }

  // ------------------------------------------------------------------ Shape
  void recogniseShapes(std::vector<Percept>& out) {
    for (size_t si = 0; si < shapes.size(); ++si) {
      const AppearanceModel* m = shapes[si];
      cv::Mat mask = inHsvRange(hsv, m->wall_lo, m->wall_hi);
      forEachBlob(&mask, area(opt.min_area_shape), [&](Percept p, const cv::Mat& comp) {
        const cv::Rect box = p.roi;
        // The wall's plane: from the wall and its openings (the filled component).
        cv::Mat filled = comp.clone();
        {
          std::vector<std::vector<cv::Point>> outer;
          cv::findContours(comp.clone(), outer, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
          cv::drawContours(filled, outer, -1, 255, cv::FILLED);
          p.outline = outlineOf(outer, box);
        }
        const Surface s = localise(&p, filled, box, true);
        if (opt.debug)
          std::fprintf(stderr, "shape %s: component %dx%d at (%d,%d) plane %s tilt %.2f\n", m->name.c_str(), box.width, box.height,
                       box.x, box.y, s.valid ? "ok" : "none", s.valid ? s.n_away.dot(up_cam) : 0.0);
        if (!s.valid || std::abs(s.n_away.dot(up_cam)) > 0.35) return;  // a wall stands upright
        Measurement me;
        me.model = m;
        me.hue_correlation = correlation(p.hue, m->hue_histogram);
        me.size_truncated = false;  // the visible width itself must be enough
        {
          float x0 = 1e9f, x1 = -1e9f;
          Eigen::Vector3d x;
          for (const cv::Point2f& q : p.outline)
            if (s.point(frame->camera, q.x, q.y, &x)) {
              const float e = s.planar(x).x;
              x0 = std::min(x0, e), x1 = std::max(x1, e);
            }
          if (x1 > x0) me.size_m = x1 - x0;
        }
        // Contour descriptor: the wall's openings against the model's, by size and Hu moments.
        const std::vector<Hole> holes = holesOf(comp, box, s, area(12));
        double best = 0;
        int matched = 0;
        cv::Point2d matched_centre(0, 0);
        for (const Hole& h : holes) {
          double hb = 0;
          for (const Opening& o : m->openings) {
            const double rw = h.width / o.width, rh = h.height / o.height;
            if (rw < 0.7 || rw > 1.45 || rh < 0.7 || rh > 1.45) continue;
            const double d = cv::matchShapes(h.metric, o.outline, cv::CONTOURS_MATCH_I1, 0);
            const double size_term = std::exp(-0.5 * (std::log(rw) * std::log(rw) + std::log(rh) * std::log(rh)) / (0.15 * 0.15));
            hb = std::max(hb, std::exp(-d / 0.25) * size_term);
          }
          if (opt.debug)
            std::fprintf(stderr, "  hole %dx%d at (%d,%d): %.3f x %.3f m, best %.2f\n", h.box.width, h.box.height, h.box.x, h.box.y,
                         h.width, h.height, hb);
          if (hb > 0.4) {
            ++matched;
            matched_centre += cv::Point2d(h.box.x + 0.5 * h.box.width, h.box.y + 0.5 * h.box.height);
          }
          best = std::max(best, hb);
        }
        if (matched > 0) {  // the percept stands for the facade its openings are in
          const cv::Point2d c = matched_centre * (1.0 / matched);
          relocate(&p, s, c.x, c.y);
        } else {  // else for the face stereo measured (of two in view, the plane is one's)
          const cv::Point2d q = nearestInMask(comp, box, s.disparity.inlier_u, s.disparity.inlier_v);
          relocate(&p, s, q.x, q.y);
        }
        const double openings_score = matched >= 2 ? std::min(1.0, best + 0.1 * (matched - 1)) : 0.85 * best;
        // The silhouette of the wall on this plane: where its stereo points are (a side wall of
        // the same colour, at another depth, is left out).
        const int margin = std::max(2, static_cast<int>(std::lround(4 * scale)));
        const cv::Rect on_plane =
            (cv::Rect(s.disparity.inlier_box.x - margin, s.disparity.inlier_box.y - margin,
                      s.disparity.inlier_box.width + 2 * margin, s.disparity.inlier_box.height + 2 * margin) & box);
        const double silhouette = on_plane.area() > 0 ? silhouetteMatch(mask, on_plane, s, silhouettes[si]) : 0.0;
        if (opt.debug) std::fprintf(stderr, "  openings %.2f silhouette %.2f\n", openings_score, silhouette);
        me.shape_match = std::max(openings_score, silhouette);
        std::vector<Measurement> ms{me};
        if (!decide(&p, ms)) return;
        out.push_back(std::move(p));
      });
    }
  }

  // ------------------------------------------------------------------ Texture
  // Texture: a facade family's windows. A window is a dark, nearly rectangular region framed by
  // pale, unsaturated wall; neighbouring windows of similar size make a facade.
  struct Window {
    cv::Rect box;
    cv::Point2d centre;
    int label;
    bool partial;  // cut by the image border
  };
  int windowRing() const { return std::max(2, static_cast<int>(std::lround(2 * scale))); }

  // The windows of the frame for model `m`; `wallish` gets the pale, unsaturated wall.
  std::vector<Window> windowsOf(const AppearanceModel& m, cv::Mat* wallish) const {
    const cv::Size size = hsv.size();
    std::vector<cv::Mat> ch;
    cv::split(hsv, ch);
    const cv::Mat& S = ch[1];
    const cv::Mat& V = ch[2];
    cv::Mat vmax;
    const int r = std::max(5, static_cast<int>(std::lround(40 * scale)));  // wider than a window seen from close
    cv::dilate(V, vmax, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(2 * r + 1, 2 * r + 1)));
    cv::Mat vf, mf, dark;
    V.convertTo(vf, CV_32F);
    vmax.convertTo(mf, CV_32F);
    const double thr = m.dark_ratio + 0.16;
    dark = (vf < thr * mf) & (S <= 120) & (vmax >= 60);
    *wallish = (vf >= 0.75 * mf) & (S <= m.wall_sat_max);
    cv::Mat labels, stats, centroids;
    const int n = cv::connectedComponentsWithStats(dark, labels, stats, centroids, 8, CV_32S);
    std::vector<Window> wins;
    const int ring = windowRing();
    for (int c = 1; c < n; ++c) {
      const int a = stats.at<int>(c, cv::CC_STAT_AREA);
      if (a < area(10) || a > area(4000)) continue;
      const cv::Rect box(stats.at<int>(c, 0), stats.at<int>(c, 1), stats.at<int>(c, 2), stats.at<int>(c, 3));
      if (a < 0.6 * box.area()) continue;  // a window is (nearly) a rectangle
      const double aspect = box.height / static_cast<double>(box.width);
      if (aspect < 0.3 || aspect > 5) continue;
      const bool partial = touchesBorder(box, size);
      // Framed by a pale, unsaturated wall.
      const cv::Rect outer = cv::Rect(box.x - ring, box.y - ring, box.width + 2 * ring, box.height + 2 * ring) &
                             cv::Rect(0, 0, size.width, size.height);
      const cv::Mat lab = labels(outer);
      const cv::Mat wl = (*wallish)(outer);
      int ring_n = 0, ring_wall = 0;
      for (int y = 0; y < outer.height; ++y)
        for (int x = 0; x < outer.width; ++x) {
          if (lab.at<int>(y, x) == c) continue;
          const int gx = x + outer.x, gy = y + outer.y;
          if (gx >= box.x && gx < box.x + box.width && gy >= box.y && gy < box.y + box.height) continue;
          ++ring_n;
          ring_wall += wl.at<uint8_t>(y, x) ? 1 : 0;
        }
      if (ring_n == 0 || ring_wall < 0.6 * ring_n) continue;
      wins.push_back({box, {centroids.at<double>(c, 0), centroids.at<double>(c, 1)}, c, partial});
    }
    return wins;
  }

  // Neighbouring windows of similar size, in groups of at least min_windows.
  static std::vector<std::vector<int>> windowGroups(const std::vector<Window>& wins, int min_windows) {
    std::vector<int> parent(wins.size());
    std::iota(parent.begin(), parent.end(), 0);
    std::function<int(int)> root = [&](int i) { return parent[i] == i ? i : parent[i] = root(parent[i]); };
    for (size_t i = 0; i < wins.size(); ++i)
      for (size_t j = i + 1; j < wins.size(); ++j) {
        const Window &a = wins[i], &b = wins[j];
        const double sa = std::max(a.box.width, a.box.height), sb = std::max(b.box.width, b.box.height);
        if (std::max(sa, sb) > 3 * std::min(sa, sb)) continue;
        if (cv::norm(a.centre - b.centre) > 2.6 * std::max(sa, sb)) continue;
        parent[root(static_cast<int>(i))] = root(static_cast<int>(j));
      }
    std::vector<std::vector<int>> groups(wins.size());
    for (size_t i = 0; i < wins.size(); ++i) groups[root(static_cast<int>(i))].push_back(static_cast<int>(i));
    std::vector<std::vector<int>> out;
    for (std::vector<int>& g : groups)
      if (static_cast<int>(g.size()) >= min_windows) out.push_back(std::move(g));
    return out;
  }

  // A window's own disparity: matches on its glass edges.
  bool windowDisparity(const cv::Rect& b, double prior, double* d) {
    std::vector<double> ds;
    const double margin = std::max(3.0 * scale, 0.35 * prior);
    for (double f : {0.25, 0.5, 0.75})
      for (int u : {b.x, b.x + b.width - 1}) {
        double di;
        if (stereo.match(u, static_cast<int>(b.y + f * b.height), &di, nullptr, prior - margin, prior + margin))
          ds.push_back(di);
      }
    if (ds.size() < 2) return false;
    std::nth_element(ds.begin(), ds.begin() + ds.size() / 2, ds.end());
    *d = ds[ds.size() / 2];
    return true;
  }

  // The windows of `g` not on the plane `s` stereo found for the group (a corner in view: they
  // belong to another face).
  std::vector<int> offPlane(const std::vector<Window>& wins, const std::vector<int>& g, const Surface& s) {
    std::vector<int> off;
    for (int i : g) {
      double d;
      const cv::Rect b = wins[i].box;
      const double at = s.disparity.at(b.x + 0.5 * b.width, b.y + 0.5 * b.height);
      if (windowDisparity(b, at, &d) && std::abs(d - at) > std::max(0.5, 0.06 * d)) off.push_back(i);
    }
    return off;
  }

  // The share of the group's whole windows whose size on the wall fits the family's, and the
  // width (m) they span along it; false if none could be measured.
  bool windowFit(const AppearanceModel& m, const std::vector<Window>& wins, const std::vector<int>& g, const Surface& s,
                 double* fit_share, double* span) const {
    int fit = 0, counted = 0;
    float x0 = 1e9f, x1 = -1e9f;
    for (int i : g) {
      if (wins[i].partial) continue;  // a cut window has no size
      const cv::Rect b = wins[i].box;
      Eigen::Vector3d c00, c10, c01;
      if (!s.point(frame->camera, b.x, b.y + b.height * 0.5, &c00) ||
          !s.point(frame->camera, b.x + b.width, b.y + b.height * 0.5, &c10) ||
          !s.point(frame->camera, b.x + b.width * 0.5, b.y, &c01))
        continue;
      Eigen::Vector3d c11;
      if (!s.point(frame->camera, b.x + b.width * 0.5, b.y + b.height, &c11)) continue;
      const double w = (c10 - c00).norm(), h = (c11 - c01).norm();
      ++counted;
      if (w >= 0.7 * m.window_width_m[0] && w <= 1.3 * m.window_width_m[1] && h >= 0.7 * m.window_height_m[0] &&
          h <= 1.3 * m.window_height_m[1])
        ++fit;
      x0 = std::min(x0, s.planar(c00).x);
      x1 = std::max(x1, s.planar(c10).x);
      x0 = std::min(x0, s.planar(c10).x);
      x1 = std::max(x1, s.planar(c00).x);
    }
    if (counted < 1) return false;
    *fit_share = fit / static_cast<double>(counted);
    *span = x1 - x0;
    return true;
  }

  // The percept of window group `g` for model `m`, if it is a facade of the family; a group
  // spanning two faces is split into `queue` instead.
  bool facadePercept(const AppearanceModel& m, const std::vector<Window>& wins, const std::vector<int>& g,
                     const cv::Mat& wallish, std::vector<std::vector<int>>* queue, Percept* p) {
    const cv::Size size = hsv.size();
    const int ring = windowRing();
    cv::Rect box = wins[g[0]].box;
    for (int i : g) box |= wins[i].box;
    const int grow = ring + 1;
    box = cv::Rect(box.x - grow, box.y - grow, box.width + 2 * grow, box.height + 2 * grow) & cv::Rect(0, 0, size.width, size.height);
    cv::Mat wmask = cv::Mat::zeros(box.size(), CV_8UC1);
    for (int i : g) {
      const cv::Rect b = wins[i].box;
      cv::rectangle(wmask, cv::Rect(b.x - box.x - ring, b.y - box.y - ring, b.width + 2 * ring, b.height + 2 * ring), 255, cv::FILLED);
    }
    // The wall between the windows is the family's plaster (pale, unsaturated).
    const cv::Mat wl = wallish(box);
    int between = 0, plaster = 0;
    for (int y = 0; y < box.height; ++y)
      for (int x = 0; x < box.width; ++x) {
        if (wmask.at<uint8_t>(y, x)) continue;
        ++between;
        plaster += wl.at<uint8_t>(y, x) ? 1 : 0;
      }
    if (between > 0 && plaster < 0.5 * between) return false;
    p->roi = box;
    p->truncated = false;
    cv::Point2d mean(0, 0);
    for (int i : g) mean += wins[i].centre;
    mean *= 1.0 / g.size();
    p->pixel = nearestInMask(wmask, box, mean.x, mean.y);
    std::vector<cv::Point> pts;
    for (int i : g) {
      const cv::Rect b = wins[i].box;
      pts.push_back(b.tl());
      pts.push_back(b.br());
      pts.emplace_back(b.x + b.width, b.y);
      pts.emplace_back(b.x, b.y + b.height);
    }
    std::vector<cv::Point> hull;
    cv::convexHull(pts, hull);
    for (const cv::Point& q : hull) p->outline.emplace_back(static_cast<float>(q.x), static_cast<float>(q.y));
    p->hue = roiHistogram(hsv, box, wmask);
    Surface s = localise(p, wmask, box, true);
    if (!s.valid || std::abs(s.n_away.dot(up_cam)) > 0.35) return false;  // windows are in a wall
    // Windows of another face (a corner in view) do not sit on this plane: they make a group
    // of their own.
    const std::vector<int> off = offPlane(wins, g, s);
    if (!off.empty()) {
      std::vector<int> on;
      for (int i : g)
        if (std::find(off.begin(), off.end(), i) == off.end()) on.push_back(i);
      if (static_cast<int>(off.size()) >= opt.min_windows) queue->push_back(off);
      if (static_cast<int>(on.size()) >= opt.min_windows) queue->push_back(on);
      return false;
    }
    // Windows of two faces may be grouped: the percept stands for the face stereo found,
    // where its matched points are.
    relocate(p, s, s.disparity.inlier_u, s.disparity.inlier_v);
    // Texture descriptor: the windows' sizes on the wall against the facade family's.
    Measurement me;
    me.model = &m;
    if (!windowFit(m, wins, g, s, &me.texture_match, &me.size_m)) return false;
    std::vector<Measurement> ms{me};
    if (!decide(p, ms)) return false;
    return true;
  }

  void recogniseTextures(std::vector<Percept>& out) {
    for (const AppearanceModel* m : textures) {
      cv::Mat wallish;
      const std::vector<Window> wins = windowsOf(*m, &wallish);
      std::vector<std::vector<int>> queue = windowGroups(wins, opt.min_windows);
      for (size_t qi = 0; qi < queue.size() && qi < 64; ++qi) {
        const std::vector<int> g = queue[qi];  // a copy: the queue may grow
        Percept p;
        if (facadePercept(*m, wins, g, wallish, &queue, &p)) out.push_back(std::move(p));
      }
    }
  }
};

Recognizer::Recognizer(const ModelLibrary& models, RecognizerOptions options)
    : models_(models), options_(options), impl_(std::make_unique<Impl>(models_, options_)) {}

Recognizer::~Recognizer() = default;

std::vector<Percept> Recognizer::recognise(const StereoFrame& frame) {
  const auto t0 = Clock::now();
  Impl& im = *impl_;
  CV_Assert(frame.left.type() == CV_8UC3 && frame.right.type() == CV_8UC3 && frame.left.size() == frame.right.size());
  im.frame = &frame;
  im.scale = frame.left.cols / 320.0;
  cv::cvtColor(frame.left, im.hsv, cv::COLOR_RGB2HSV);
  cv::cvtColor(frame.left, im.gray_l, cv::COLOR_RGB2GRAY);
  cv::cvtColor(frame.right, im.gray_r, cv::COLOR_RGB2GRAY);
  im.stereo.setImages(im.gray_l, im.gray_r, frame.camera);
  im.up_cam = frame.has_pose ? Eigen::Vector3d(frame.left_in_odom.linear().transpose() * Eigen::Vector3d::UnitZ())
                             : Eigen::Vector3d(0, -1, 0);
  timing_ = {};
  timing_.prepare_ms = msSince(t0);
  std::vector<Percept> out;
  auto t = Clock::now();
  if (options_.symbols) im.recogniseSymbols(out);
  timing_.symbol_ms = msSince(t);
  t = Clock::now();
  if (options_.colors) im.recogniseColors(out);
  timing_.color_ms = msSince(t);
  t = Clock::now();
  if (options_.shapes) im.recogniseShapes(out);
  timing_.shape_ms = msSince(t);
  t = Clock::now();
  if (options_.textures) im.recogniseTextures(out);
  timing_.texture_ms = msSince(t);
  timing_.total_ms = msSince(t0);
  im.frame = nullptr;
  return out;
}

}  // namespace landmark_anchoring
