#include "landmark_anchoring/stereo.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace landmark_anchoring {

double DisparityPlane::sigmaAt(double u, double v) const {
  const Eigen::Vector3d j(u, v, 1.0);
  return std::sqrt(std::max(0.0, j.dot(covariance * j)));
}

Eigen::Vector3d DisparityPlane::normal(const StereoCamera& cam) const {
  // fx b = a fx X + b fy Y + (a cx + b cy + c) Z for the plane's points.
  const Eigen::Vector3d n(a * cam.fx, b * cam.fy, a * cam.cx + b * cam.cy + c);
  return -n.normalized();
}

StereoPoint triangulate(const StereoCamera& cam, double u, double v, double d, double sigma_pixel,
                        double sigma_disparity) {
  StereoPoint p;
  if (!(d > 1e-6)) return p;
  const double z = cam.fx * cam.baseline / d;
  p.position = Eigen::Vector3d((u - cam.cx) * z / cam.fx, (v - cam.cy) * z / cam.fy, z);
  // Jacobian of (X, Y, Z) with respect to (u, v, d).
  Eigen::Matrix3d j;
  j << z / cam.fx, 0, -p.position.x() / d,  //
      0, z / cam.fy, -p.position.y() / d,    //
      0, 0, -z / d;
  const Eigen::Vector3d var(sigma_pixel * sigma_pixel, sigma_pixel * sigma_pixel, sigma_disparity * sigma_disparity);
  p.covariance = j * var.asDiagonal() * j.transpose();
  p.disparity = d;
  p.valid = true;
  return p;
}

bool intersectRay(const StereoCamera& cam, double u, double v, const Eigen::Vector3d& n, double offset,
                  Eigen::Vector3d* point) {
  const Eigen::Vector3d r = cam.ray(u, v);
  const double den = n.dot(r);
  if (std::abs(den) < 1e-9) return false;
  const double t = offset / den;
  if (!(t > 0)) return false;
  *point = t * r;
  return true;
}

void StereoMatcher::setImages(const cv::Mat& left_gray, const cv::Mat& right_gray, const StereoCamera& cam) {
  CV_Assert(left_gray.type() == CV_8UC1 && right_gray.type() == CV_8UC1 && left_gray.size() == right_gray.size());
  left_ = left_gray;
  right_ = right_gray;
  cam_ = cam;
  cv::integral(right_, right_sum_, right_squares_, CV_64F, CV_64F);
  gradient_.create(left_.size(), CV_16S);
  for (int y = 0; y < left_.rows; ++y) {
    const uint8_t* l = left_.ptr<uint8_t>(y);
    int16_t* g = gradient_.ptr<int16_t>(y);
    g[0] = g[left_.cols - 1] = 0;
    for (int x = 1; x + 1 < left_.cols; ++x) g[x] = static_cast<int16_t>(std::abs(int(l[x + 1]) - int(l[x - 1])) / 2);
  }
}

namespace {

// The offset (-0.5 .. 0.5) of the peak of the parabola through three scores around a maximum.
double parabolaPeak(double s0, double s1, double s2) {
  const double den = s0 - 2 * s1 + s2;
  return den < -1e-9 ? std::clamp(0.5 * (s0 - s2) / den, -0.5, 0.5) : 0.0;
}

}  // namespace

bool StereoMatcher::leftWindow(int u, int v, float* window, double* variance) const {
  const int r = options_.patch_radius;
  if (r > kMaxPatchRadius || u - r < 0 || v - r < 0 || u + r >= left_.cols || v + r >= left_.rows) return false;
  const int n = (2 * r + 1) * (2 * r + 1);
  double mean = 0;
  int k = 0;
  for (int y = -r; y <= r; ++y) {
    const uint8_t* row = left_.ptr<uint8_t>(v + y);
    for (int x = -r; x <= r; ++x) mean += (window[k++] = row[u + x]);
  }
  mean /= n;
  double var = 0;
  for (int i = 0; i < n; ++i) {
    window[i] -= static_cast<float>(mean);
    var += window[i] * window[i];
  }
  *variance = var;
  return var >= n * 4.0;  // else a flat patch
}

void StereoMatcher::windowScores(const cv::Rect& w, int d_lo, int d_hi, std::vector<double>* scores, double* left_var) const {
  // The window's products with the right image at every disparity at once, in integers: the
  // innermost loop runs along a right row (vectorised), the sums are exact. A row's products
  // fit 32 bits (320 px x 255 x 255).
  const int nd = d_hi - d_lo + 1, n = w.area();
  thread_local std::vector<int64_t> cross;
  thread_local std::vector<int32_t> row_cross;
  cross.assign(nd, 0);
  int64_t left_sum = 0, left_squares = 0;
  for (int y = w.y; y < w.y + w.height; ++y) {
    const uint8_t* lrow = left_.ptr<uint8_t>(y) + w.x;
    const uint8_t* rrow = right_.ptr<uint8_t>(y) + w.x - d_hi;  // rrow[x + k]: disparity d_hi - k
    row_cross.assign(nd, 0);
    for (int x = 0; x < w.width; ++x) {
      const int32_t l = lrow[x];
      left_sum += l, left_squares += l * l;
      const uint8_t* rr = rrow + x;
      for (int k = 0; k < nd; ++k) row_cross[k] += l * rr[k];
    }
    for (int k = 0; k < nd; ++k) cross[k] += row_cross[k];
  }
  *left_var = left_squares - static_cast<double>(left_sum) * left_sum / n;
  scores->assign(nd, -2.0);
  // The right window's sums from the integral images (exact: sums of whole grey levels).
  const double *sum_top = right_sum_.ptr<double>(w.y), *sum_bottom = right_sum_.ptr<double>(w.y + w.height);
  const double *sq_top = right_squares_.ptr<double>(w.y), *sq_bottom = right_squares_.ptr<double>(w.y + w.height);
  for (int d = d_lo; d <= d_hi; ++d) {
    const int x0 = w.x - d, x1 = w.x - d + w.width;
    const double sum = sum_bottom[x1] - sum_bottom[x0] - sum_top[x1] + sum_top[x0];
    const double sum2 = sq_bottom[x1] - sq_bottom[x0] - sq_top[x1] + sq_top[x0];
    const double rvar = sum2 - sum * sum / n;
    if (rvar < 1e-6 || *left_var < 1e-6) continue;
    (*scores)[d - d_lo] = (cross[d_hi - d] - left_sum * sum / n) / std::sqrt(*left_var * rvar);
  }
}

bool StereoMatcher::match(int u, int v, double* disparity, double* score_out, double d_lo, double d_hi,
                          bool complete_range) const {
  const int r = options_.patch_radius;
  if (u - r < 0 || v - r < 0 || u + r >= left_.cols || v + r >= left_.rows) return false;
  if (d_hi < 0) d_hi = cam_.disparityAt(options_.min_depth);
  if (d_lo < 0) d_lo = cam_.disparityAt(options_.max_depth);
  const int d_max = std::min(static_cast<int>(std::ceil(d_hi)) + 1, u - r);
  if (complete_range && d_max < static_cast<int>(std::ceil(d_hi)) + 1) return false;
  const int d_min = std::max(0, static_cast<int>(std::floor(d_lo)) - 1);
  if (d_max <= d_min + 2) return false;
  const int n = (2 * r + 1) * (2 * r + 1);
  thread_local std::vector<double> scores;
  double left_var;
  windowScores(cv::Rect(u - r, v - r, 2 * r + 1, 2 * r + 1), d_min, d_max, &scores, &left_var);
  if (left_var < n * 4.0) return false;  // a flat patch
  const int best = static_cast<int>(std::max_element(scores.begin(), scores.end()) - scores.begin());
  if (scores[best] < options_.min_score) return false;
  for (int k = 0; k < static_cast<int>(scores.size()); ++k)
    if (std::abs(k - best) > 1 && scores[k] > scores[best] - options_.uniqueness) return false;
  const int last = static_cast<int>(scores.size()) - 1;
  const double sub = best > 0 && best < last ? parabolaPeak(scores[best - 1], scores[best], scores[best + 1]) : 0.0;
  *disparity = d_min + best + sub;
  if (score_out) *score_out = scores[best];
  return true;
}

bool StereoMatcher::matchOnPlane(int u, int v, const DisparityPlane& plane, double* disparity) const {
  const int r = options_.patch_radius, reach = 2;
  float lp[kWindowMax];
  double lvar;
  if (!leftWindow(u, v, lp, &lvar)) return false;
  const int n = (2 * r + 1) * (2 * r + 1);
  // Each window pixel's own column on the plane, linearly interpolated along the row; the
  // offsets shift it by whole pixels, so its weights are the same at every offset.
  int columns[kWindowMax];
  double weights[kWindowMax];
  for (int y = -r, k = 0; y <= r; ++y)
    for (int x = -r; x <= r; ++x, ++k) {
      const double c = u + x - plane.at(u + x, v + y);
      columns[k] = static_cast<int>(std::floor(c));
      weights[k] = c - columns[k];
      if (columns[k] - reach < 0 || columns[k] + reach + 1 >= right_.cols) return false;
    }
  double scores[2 * reach + 1];
  for (int o = -reach; o <= reach; ++o) {
    double sum = 0, sum2 = 0, cross = 0;
    for (int y = -r, k = 0; y <= r; ++y) {
      const uint8_t* row = right_.ptr<uint8_t>(v + y) - o;
      for (int x = -r; x <= r; ++x, ++k) {
        const double f = weights[k], p = (1 - f) * row[columns[k]] + f * row[columns[k] + 1];
        sum += p;
        sum2 += p * p;
        cross += p * lp[k];
      }
    }
    const double rvar = sum2 - sum * sum / n;
    scores[o + reach] = rvar > 1e-6 ? cross / std::sqrt(lvar * rvar) : -2.0;
  }
  const int best = static_cast<int>(std::max_element(scores, scores + 2 * reach + 1) - scores);
  if (best == 0 || best == 2 * reach || scores[best] < options_.plane_score) return false;  // not near the plane
  *disparity = plane.at(u, v) + best - reach + parabolaPeak(scores[best - 1], scores[best], scores[best + 1]);
  return true;
}

namespace {

// Least squares d = a u + b v + c over the points `idx`; returns false if degenerate.
bool fitAffine(const std::vector<Eigen::Vector3d>& pts, const std::vector<int>& idx, Eigen::Vector3d* abc,
               Eigen::Matrix3d* normal_inverse) {
  Eigen::Matrix3d ata = Eigen::Matrix3d::Zero();
  Eigen::Vector3d atb = Eigen::Vector3d::Zero();
  for (int i : idx) {
    const Eigen::Vector3d row(pts[i].x(), pts[i].y(), 1.0);
    ata += row * row.transpose();
    atb += row * pts[i].z();
  }
  Eigen::FullPivLU<Eigen::Matrix3d> lu(ata);
  if (lu.rank() < 3) return false;
  *abc = lu.solve(atb);
  if (normal_inverse) *normal_inverse = lu.inverse();
  return true;
}

}  // namespace

bool StereoMatcher::regionDisparity(const cv::Rect& roi_in, double* disparity) const {
  const cv::Rect roi = roi_in & cv::Rect(0, 0, left_.cols, left_.rows);
  if (roi.width < 4 || roi.height < 4) return false;
  const int d_max = std::min(static_cast<int>(std::ceil(cam_.disparityAt(options_.min_depth))), roi.x);
  const int d_min = std::max(0, static_cast<int>(std::floor(cam_.disparityAt(options_.max_depth))));
  if (d_max <= d_min + 2) return false;
  thread_local std::vector<double> scores;
  double left_var;
  windowScores(roi, d_min, d_max, &scores, &left_var);
  // The largest disparity of equal scores, as cv::matchTemplate's first maximum along the strip.
  int best = static_cast<int>(scores.size()) - 1;
  for (int k = best - 1; k >= 0; --k)
    if (scores[k] > scores[best]) best = k;
  if (!(scores[best] > 0.5)) return false;
  const int last = static_cast<int>(scores.size()) - 1;
  const double sub = best > 0 && best < last ? parabolaPeak(scores[best - 1], scores[best], scores[best + 1]) : 0.0;
  *disparity = d_min + best + sub;
  return true;
}

DisparityPlane StereoMatcher::robustPlane(const std::vector<Eigen::Vector3d>& pts, double thr, std::vector<int>* inliers_out) const {
  DisparityPlane plane;
  if (pts.size() < 6) return plane;
  // RANSAC over minimal triples, deterministic (fixed-seed LCG), then least squares.
  uint32_t seed = 12345u + static_cast<uint32_t>(pts.size());
  auto next = [&seed](size_t n) {
    seed = seed * 1664525u + 1013904223u;
    return static_cast<int>((seed >> 8) % n);
  };
  std::vector<int> best_inliers;
  for (int it = 0; it < options_.ransac_iterations; ++it) {
    const int i0 = next(pts.size()), i1 = next(pts.size()), i2 = next(pts.size());
    if (i0 == i1 || i1 == i2 || i0 == i2) continue;
    Eigen::Vector3d abc;
    if (!fitAffine(pts, {i0, i1, i2}, &abc, nullptr)) continue;
    std::vector<int> inliers;
    for (int i = 0; i < static_cast<int>(pts.size()); ++i)
      if (std::abs(abc.x() * pts[i].x() + abc.y() * pts[i].y() + abc.z() - pts[i].z()) < 1.5 * thr) inliers.push_back(i);
    if (inliers.size() > best_inliers.size()) best_inliers.swap(inliers);
  }
  if (best_inliers.size() < 5) return plane;
  Eigen::Vector3d abc;
  Eigen::Matrix3d inv;
  for (int round = 0; round < 2; ++round) {  // refit, then keep the points within the threshold
    if (!fitAffine(pts, best_inliers, &abc, &inv)) return plane;
    std::vector<int> inliers;
    for (int i = 0; i < static_cast<int>(pts.size()); ++i)
      if (std::abs(abc.x() * pts[i].x() + abc.y() * pts[i].y() + abc.z() - pts[i].z()) < (round ? thr : 1.5 * thr))
        inliers.push_back(i);
    if (inliers.size() < 5) return plane;
    best_inliers.swap(inliers);
  }
  if (!fitAffine(pts, best_inliers, &abc, &inv)) return plane;
  double ss = 0;
  for (int i : best_inliers) {
    const double e = abc.x() * pts[i].x() + abc.y() * pts[i].y() + abc.z() - pts[i].z();
    ss += e * e;
    plane.inlier_u += pts[i].x();
    plane.inlier_v += pts[i].y();
  }
  plane.inlier_u /= best_inliers.size();
  plane.inlier_v /= best_inliers.size();
  {
    int u0 = 1 << 30, v0 = 1 << 30, u1 = -1, v1 = -1;
    for (int i : best_inliers) {
      u0 = std::min(u0, static_cast<int>(pts[i].x())), u1 = std::max(u1, static_cast<int>(pts[i].x()));
      v0 = std::min(v0, static_cast<int>(pts[i].y())), v1 = std::max(v1, static_cast<int>(pts[i].y()));
    }
    plane.inlier_box = cv::Rect(u0, v0, u1 - u0 + 1, v1 - v0 + 1);
  }
  const int n = static_cast<int>(best_inliers.size());
  plane.residual = std::sqrt(ss / n);
  const double sigma2 = std::max(ss / std::max(1, n - 3), 0.05 * 0.05);
  plane.a = abc.x();
  plane.b = abc.y();
  plane.c = abc.z();
  plane.covariance = sigma2 * inv;
  plane.points = n;
  plane.valid = true;
  *inliers_out = best_inliers;
  return plane;
}

DisparityPlane StereoMatcher::fitPlane(const cv::Mat& mask, const cv::Rect& roi_in, PlaneSearch search) const {
  const cv::Rect roi = roi_in.empty() ? cv::Rect(0, 0, left_.cols, left_.rows) : roi_in;
  double d_lo = -1, d_hi = -1, d0;
  if (search.near_region_disparity && regionDisparity(roi, &d0)) {
    const double margin = std::max(3.0 * cam_.width / 320.0, 0.35 * d0);
    d_lo = std::max(0.0, d0 - margin);
    d_hi = d0 + margin;
  }
  CV_Assert(mask.type() == CV_8UC1 && mask.rows == roi.height && mask.cols == roi.width);
  const int r = options_.patch_radius;
  // Candidates: textured pixels of the mask, spread over a grid.
  const int area = cv::countNonZero(mask);
  if (area < 4) return {};
  const int step = std::max(2, static_cast<int>(std::sqrt(area / (3.0 * options_.max_points))));
  std::vector<cv::Point> candidates;
  for (int y = step / 2; y < roi.height; y += step) {
    const uint8_t* m = mask.ptr<uint8_t>(y);
    for (int x = step / 2; x < roi.width; x += step) {
      if (!m[x]) continue;
      const int u = roi.x + x, v = roi.y + y;
      if (u < r || v < r || u + r >= left_.cols || v + r >= left_.rows) continue;
      // The strongest horizontal gradient in the cell.
      int best = -1, bu = u, bv = v;
      for (int dy = -step / 2; dy <= step / 2; ++dy)
        for (int dx = -step / 2; dx <= step / 2; ++dx) {
          const int uu = u + dx, vv = v + dy;
          if (uu < r + 1 || vv < r || uu + r + 1 >= left_.cols || vv + r >= left_.rows) continue;
          const int g = gradient_.at<int16_t>(vv, uu);
          if (g > best) best = g, bu = uu, bv = vv;
        }
      if (best >= options_.min_gradient) candidates.emplace_back(bu, bv);
    }
  }
  if (static_cast<int>(candidates.size()) > options_.max_points) {
    std::vector<cv::Point> kept;
    const double stride = static_cast<double>(candidates.size()) / options_.max_points;
    for (int i = 0; i < options_.max_points; ++i) kept.push_back(candidates[static_cast<size_t>(i * stride)]);
    candidates.swap(kept);
  }
  std::vector<Eigen::Vector3d> pts;
  for (const cv::Point& p : candidates) {
    double d;
    if (match(p.x, p.y, &d, nullptr, d_lo, d_hi, search.complete_range_only)) pts.emplace_back(p.x, p.y, d);
  }
  std::vector<int> inliers;
  DisparityPlane plane = robustPlane(pts, options_.ransac_threshold, &inliers);
  plane.matched = static_cast<int>(pts.size());
  if (!plane.valid) return plane;
  // The inliers again, each window following the plane: a square window on a slanted surface
  // (the ground some metres ahead) matches at the disparity of its sharper, nearer rows, a
  // bias of 0.1-0.3 px there (several per cent of the distance at 3-4 m). A window across a
  // fold (two faces of a corner) or next to an occluder matches no one plane closely: left out.
  std::vector<Eigen::Vector3d> on_plane;
  for (int i : inliers) {
    double d;
    if (matchOnPlane(static_cast<int>(pts[i].x()), static_cast<int>(pts[i].y()), plane, &d))
      on_plane.emplace_back(pts[i].x(), pts[i].y(), d);
  }
  DisparityPlane refined = robustPlane(on_plane, options_.plane_threshold, &inliers);
  if (!refined.valid) return plane;
  refined.matched = plane.matched;
  // A region smaller than a window (a patch far ahead, ten rows high) gives points that all
  // see the same pixels: their plane's tilt is the windows' average. Aligning the images on
  // every pixel is not.
  std::vector<cv::Point> at;
  for (int i : inliers) at.emplace_back(static_cast<int>(on_plane[i].x()), static_cast<int>(on_plane[i].y()));
  alignPlane(mask, roi, at, &refined);
  return refined;
}

bool StereoMatcher::alignPlane(const cv::Mat& mask, const cv::Rect& roi, const std::vector<cv::Point>& at,
                               DisparityPlane* plane) const {
  const int r = options_.patch_radius;
  // The pixels of the region the points' windows cover.
  cv::Mat use = cv::Mat::zeros(roi.size(), CV_8UC1);
  for (const cv::Point& q : at)
    cv::rectangle(use, cv::Rect(q.x - roi.x - r, q.y - roi.y - r, 2 * r + 1, 2 * r + 1), 255, cv::FILLED);
  use &= mask;
  // At most about 2000 of them, on a regular grid (a large region has more than it needs).
  const int step = std::max(1, static_cast<int>(std::sqrt(cv::countNonZero(use) / 2000.0)));
  std::vector<cv::Point> px;
  for (int y = 0; y < use.rows; y += step)
    for (int x = 0; x < use.cols; x += step) {
      const int u = x + roi.x, v = y + roi.y;
      if (use.at<uint8_t>(y, x) && u > 0 && u + 1 < left_.cols && v >= 0 && v < left_.rows) px.emplace_back(u, v);
    }
  if (px.size() < 20) return false;
  const double uc = plane->inlier_u, vc = plane->inlier_v;
  // d = p0 (u - uc) + p1 (v - vc) + p2, Gauss-Newton on L(u, v) - R(u - d, v), Huber weights.
  Eigen::Vector3d p(plane->a, plane->b, plane->at(uc, vc));
  const Eigen::Vector3d p_start = p;
  for (int it = 0; it < 10; ++it) {
    Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
    Eigen::Vector3d g = Eigen::Vector3d::Zero();
    for (const cv::Point& q : px) {
      const Eigen::Vector3d j0(q.x - uc, q.y - vc, 1.0);
      const double x = q.x - p.dot(j0);
      const int x0 = static_cast<int>(std::floor(x));
      if (x0 < 1 || x0 + 2 >= right_.cols) continue;
      const uint8_t* row = right_.ptr<uint8_t>(q.y);
      const double f = x - x0, rv = (1 - f) * row[x0] + f * row[x0 + 1];
      const double gx = 0.5 * ((1 - f) * (row[x0 + 1] - row[x0 - 1]) + f * (row[x0 + 2] - row[x0]));
      const double res = left_.at<uint8_t>(q.y, q.x) - rv;
      const double w = std::abs(res) <= 8.0 ? 1.0 : 8.0 / std::abs(res);
      const Eigen::Vector3d j = gx * j0;
      h += w * j * j.transpose();
      g += w * j * res;
    }
    Eigen::FullPivLU<Eigen::Matrix3d> lu(h);
    if (lu.rank() < 3) return false;
    const Eigen::Vector3d step = -lu.solve(g);
    p += step;
    if (std::abs(p.z() - p_start.z()) > 1.0) return false;  // left the plane it started from
    if (step.z() * step.z() < 1e-6) break;
  }
  plane->a = p.x();
  plane->b = p.y();
  plane->c = p.z() - p.x() * uc - p.y() * vc;
  return true;
}

StereoPoint StereoMatcher::locate(const DisparityPlane& plane, double u, double v) const {
  if (!plane.valid) return {};
  const double sd = std::hypot(plane.sigmaAt(u, v), options_.disparity_floor);
  return triangulate(cam_, u, v, plane.at(u, v), options_.pixel_sigma, sd);
}

}  // namespace landmark_anchoring
