#include "obstacle_map/row_alignment.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

namespace obstacle_map {
namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("row alignment: " + what);
}

// A tracked corner: its left ray (normalised) and how far it moved across the rows (normalised).
struct Track {
  double x, y, dv;
};

// How a turn of the right camera moves ray (x, y) across the rows, per rad of pitch and of roll.
double pitchTerm(const Track& t) { return 1 + t.y * t.y; }
double rollTerm(const Track& t) { return -t.x; }

// pitch and roll by least squares over `tracks`.
RowMisalignment fit(const std::vector<Track>& tracks) {
  double a = 0, b = 0, c = 0, p = 0, q = 0;  // normal equations [a b; b c] (pitch roll) = (p q)
  for (const Track& t : tracks) {
    const double gp = pitchTerm(t), gr = rollTerm(t);
    a += gp * gp, b += gp * gr, c += gr * gr, p += gp * t.dv, q += gr * t.dv;
  }
  RowMisalignment m;
  m.tracks = static_cast<int>(tracks.size());
  const double det = a * c - b * b;
  if (det <= 1e-12) return m;
  m.pitch = (c * p - b * q) / det;
  m.roll = (a * q - b * p) / det;
  return m;
}

// px: the farthest a misalignment moves a pixel across the rows (at the image's corners).
double largestShift(const RowMisalignment& m, const ril_common::StereoCamera& cam) {
  double largest = 0;
  for (const double u : {0.0, cam.width - 1.0})
    for (const double v : {0.0, cam.height - 1.0}) {
      const Track t{(u - cam.cx) / cam.fx, (v - cam.cy) / cam.fy, 0};
      largest = std::max(largest, std::abs(m.pitch * pitchTerm(t) + m.roll * rollTerm(t)) * cam.fy);
    }
  return largest;
}

double residual(const Track& t, const RowMisalignment& m) {
  return std::abs(t.dv - m.pitch * pitchTerm(t) - m.roll * rollTerm(t));
}

}  // namespace

void validate(const RowAlignmentOptions& o) {
  require(o.max_corners >= 10, "max_corners must be at least 10");
  require(o.max_disparity > 0, "max_disparity must be > 0 px");
  require(o.max_offset > 0, "max_offset must be > 0 px");
  require(o.max_round_trip > 0, "max_round_trip must be > 0 px");
  require(o.min_tracks >= 3, "min_tracks must be at least 3");
  require(o.window >= 1, "window must be at least 1 fit");
  require(o.every >= 1, "every must be at least 1 pair");
  require(o.min_shift >= 0, "min_shift must be >= 0 px");
}

RowAlignment::RowAlignment(const RowAlignmentOptions& options) : options_(options) { validate(options_); }

RowMisalignment RowAlignment::measure(const cv::Mat& left, const cv::Mat& right,
                                      const ril_common::StereoCamera& cam) const {
  if (left.type() != CV_8UC1 || right.type() != CV_8UC1 || left.size() != right.size() || left.cols != cam.width ||
      left.rows != cam.height)
    throw std::invalid_argument("row alignment: grey images (CV_8UC1) of the camera's size");
  std::vector<cv::Point2f> corners, tracked, back;
  cv::goodFeaturesToTrack(left, corners, options_.max_corners, 0.01, 5.0);
  if (static_cast<int>(corners.size()) < options_.min_tracks) return {};
  std::vector<uchar> found, found_back;
  std::vector<float> error;
  const cv::Size window(15, 15);
  const cv::TermCriteria stop(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 30, 0.001);
  cv::calcOpticalFlowPyrLK(left, right, corners, tracked, found, error, window, 3, stop);
  cv::calcOpticalFlowPyrLK(right, left, tracked, back, found_back, error, window, 3, stop);
  std::vector<Track> tracks;
  for (size_t i = 0; i < corners.size(); ++i) {
    if (!found[i] || !found_back[i] || cv::norm(back[i] - corners[i]) > options_.max_round_trip) continue;
    const double disparity = corners[i].x - tracked[i].x, dv = tracked[i].y - corners[i].y;
    if (disparity < 0 || disparity > options_.max_disparity || std::abs(dv) > options_.max_offset) continue;
    tracks.push_back({(corners[i].x - cam.cx) / cam.fx, (corners[i].y - cam.cy) / cam.fy, dv / cam.fy});
  }
  if (static_cast<int>(tracks.size()) < options_.min_tracks) return {};
  // Twice: fit, then keep the tracks within 3 robust sigmas of it (a corner of a repeated
  // pattern tracked one period over can still move across the rows).
  RowMisalignment m = fit(tracks);
  for (int round = 0; round < 2; ++round) {
    std::vector<double> r;
    for (const Track& t : tracks) r.push_back(residual(t, m));
    std::vector<double> sorted = r;
    std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
    const double limit = std::max(0.05 / cam.fy, 3 * 1.4826 * sorted[sorted.size() / 2]);
    std::vector<Track> kept;
    for (size_t i = 0; i < tracks.size(); ++i)
      if (r[i] <= limit) kept.push_back(tracks[i]);
    if (static_cast<int>(kept.size()) < options_.min_tracks) return {};
    tracks.swap(kept);
    m = fit(tracks);
  }
  return m;
}

const RowMisalignment& RowAlignment::observe(const cv::Mat& left, const cv::Mat& right,
                                             const ril_common::StereoCamera& cam) {
  if (observed_++ % options_.every != 0) return estimate_;
  const RowMisalignment m = measure(left, right, cam);
  if (m.tracks < options_.min_tracks) return estimate_;
  fits_.push_back(m);
  if (static_cast<int>(fits_.size()) > options_.window) fits_.pop_front();
  const auto median = [this](double RowMisalignment::*field) {
    std::vector<double> v;
    for (const RowMisalignment& f : fits_) v.push_back(f.*field);
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  };
  estimate_.pitch = median(&RowMisalignment::pitch);
  estimate_.roll = median(&RowMisalignment::roll);
  estimate_.tracks = m.tracks;
  return estimate_;
}

bool RowAlignment::aligns(const ril_common::StereoCamera& cam) const {
  return hasEstimate() && largestShift(estimate_, cam) >= options_.min_shift;
}

cv::Mat RowAlignment::align(const cv::Mat& right, const ril_common::StereoCamera& cam) const {
  if (!aligns(cam)) return right;
  // The calibrated camera's ray r is the turned one's R^T r: its pixel K R^T K^-1 u.
  const cv::Matx33d k(cam.fx, 0, cam.cx, 0, cam.fy, cam.cy, 0, 0, 1);
  const double p = estimate_.pitch, r = estimate_.roll;
  const cv::Matx33d pitch(1, 0, 0, 0, std::cos(p), -std::sin(p), 0, std::sin(p), std::cos(p));
  const cv::Matx33d roll(std::cos(r), -std::sin(r), 0, std::sin(r), std::cos(r), 0, 0, 0, 1);
  const cv::Matx33d to_turned = k * (pitch * roll).t() * k.inv();
  cv::Mat out;
  cv::warpPerspective(right, out, to_turned, right.size(), cv::INTER_LINEAR | cv::WARP_INVERSE_MAP, cv::BORDER_REPLICATE);
  return out;
}

}  // namespace obstacle_map
