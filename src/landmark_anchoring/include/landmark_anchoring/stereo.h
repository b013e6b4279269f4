// Stereo localisation of percepts (ROS-free): a rectified pinhole pair as camera_info
// describes it, sparse ZNCC matching along the rows, a robust disparity plane per image
// region, and the 3-D point of a pixel of that region with its covariance.
//
// A plane in the left camera's optical frame has a disparity that is affine in the pixel
// coordinates, d(u, v) = a u + b v + c (rectified pair), so a region's surface is found from
// a few dozen matched points even where its texture is weak, and the point of any pixel of
// the region follows from d(u, v): Z = fx b / d, X = (u - cx) Z / fx, Y = (v - cy) Z / fy.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

#include "ril_common/stereo_camera.h"

namespace landmark_anchoring {

using ril_common::StereoCamera;

// One stereo frame: the images of both cameras (RGB8, as sim_node publishes them), the
// camera, where the left optical frame was in `odom` when the pair was taken, and when.
struct StereoFrame {
  cv::Mat left, right;  // CV_8UC3, RGB
  StereoCamera camera;
  Eigen::Isometry3d left_in_odom = Eigen::Isometry3d::Identity();
  bool has_pose = true;  // false: no transform to odom was available (positions stay in the camera frame)
  double time = 0.0;     // s
};

// d(u, v) = a u + b v + c over a region of the left image.
struct DisparityPlane {
  bool valid = false;
  double a = 0, b = 0, c = 0;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();  // of (a, b, c), px^2
  double residual = 0;  // px, RMS of the inliers
  int points = 0;       // inliers
  int matched = 0;      // points matched before the robust fit
  double inlier_u = 0, inlier_v = 0;  // centroid of the inliers, left image
  cv::Rect inlier_box;                 // bounding box of the inliers, left image

  double at(double u, double v) const { return a * u + b * v + c; }
  double sigmaAt(double u, double v) const;  // px, standard error of d(u, v)
  // The plane in the left optical frame: n . X = 1 / k with n unit; returns the unit normal
  // pointing towards the camera.
  Eigen::Vector3d normal(const StereoCamera& cam) const;
};

// A point seen in the left image, located by stereo.
struct StereoPoint {
  bool valid = false;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();      // m, left optical frame
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();    // m^2
  double disparity = 0;                                     // px
};

struct StereoOptions {
  int patch_radius = 4;        // ZNCC window (2r+1)^2
  double min_depth = 0.2;      // m: largest disparity searched
  double max_depth = 12.0;     // m: smallest disparity searched
  double min_score = 0.85;     // ZNCC of an accepted match
  double uniqueness = 0.03;    // the best score must beat any other (beyond +-1 px) by this
  double min_gradient = 6.0;   // grey levels per px along x at a sampled point
  int max_points = 120;        // sampled per region
  double ransac_threshold = 0.35;  // px
  int ransac_iterations = 60;
  double plane_score = 0.97;       // ZNCC of a point matched again on its region's first plane
  double plane_threshold = 0.21;   // px: inlier threshold of those points' plane
  double pixel_sigma = 0.5;    // px: uncertainty of a designated pixel
  double disparity_floor = 0.08;  // px: lower bound of a plane's disparity error
};

// How fitPlane searches a region's points.
struct PlaneSearch {
  // Only near the region's own disparity (regionDisparity), so that repeated texture cannot
  // match a neighbour.
  bool near_region_disparity = false;
  // Leave out points whose disparity range the image's left border cuts (within the range's
  // largest disparity of it): their true match may lie outside the right image, and the best
  // one inside is then a wrong one. A region seen only there gets no plane.
  bool complete_range_only = false;
};
constexpr PlaneSearch kNearRegionDisparity{true, false};

// Matches points of the left image in the right one. Holds the frame's grey images.
class StereoMatcher {
 public:
  explicit StereoMatcher(StereoOptions options = {}) : options_(options) {}
  // Grey CV_8UC1 images of the same size.
  void setImages(const cv::Mat& left_gray, const cv::Mat& right_gray, const StereoCamera& cam);

  // The disparity of left pixel (u, v) (subpixel) searched in [d_lo, d_hi] (default: the
  // range of min_depth .. max_depth; cut at the image's left border unless complete_range),
  // false if no unique match.
  bool match(int u, int v, double* disparity, double* score = nullptr, double d_lo = -1, double d_hi = -1,
             bool complete_range = false) const;

  // The disparity of a whole region (its bounding box matched as one template along the
  // rows): unique even where the region's texture repeats (rows of windows), but only an
  // average over a slanted surface. False if no clear match.
  bool regionDisparity(const cv::Rect& roi, double* disparity) const;

  // The robust disparity plane of the pixels of `mask` (CV_8UC1 of the image's size, or of
  // `roi`'s size when roi is not empty: then mask(0,0) is roi's top-left pixel), its points
  // searched as `search` says. The inliers of a first fit are matched
  // again on it (matchOnPlane), those that match it closely fitted again, and that plane
  // aligned with the images on their windows' pixels (alignPlane).
  DisparityPlane fitPlane(const cv::Mat& mask, const cv::Rect& roi = {}, PlaneSearch search = {}) const;

  // The point of pixel (u, v) on a fitted plane, with its covariance.
  StereoPoint locate(const DisparityPlane& plane, double u, double v) const;

  const StereoOptions& options() const { return options_; }
  const StereoCamera& camera() const { return cam_; }

 private:
  static constexpr int kMaxPatchRadius = 8, kWindowMax = (2 * kMaxPatchRadius + 1) * (2 * kMaxPatchRadius + 1);
  // The ZNCC of the left image's window w with the right image's at every whole disparity
  // d_lo..d_hi (w.x - d_hi >= 0): (*scores)[d - d_lo], -2 where either window is flat; the
  // left window's sum of squared deviations from its mean.
  void windowScores(const cv::Rect& w, int d_lo, int d_hi, std::vector<double>* scores, double* left_var) const;
  // The zero-mean window of left pixel (u, v) and its variance; false at the border or flat.
  bool leftWindow(int u, int v, float* window, double* variance) const;
  // The disparity of left pixel (u, v) within 2 px of a plane, its window warped by the plane
  // (each pixel matched at the plane's disparity there): unbiased on a slanted surface. False
  // if flat or if the best match is not inside that range.
  bool matchOnPlane(int u, int v, const DisparityPlane& plane, double* disparity) const;
  // Gauss-Newton on the plane's a, b, c over the pixels of `mask` (at roi) within the windows
  // of the points `at`: the left image against the right one shifted by d(u, v) at every
  // pixel. False (the plane unchanged) if degenerate or if it moves more than 1 px.
  bool alignPlane(const cv::Mat& mask, const cv::Rect& roi, const std::vector<cv::Point>& at, DisparityPlane* plane) const;
  // RANSAC and least squares over points (u, v, d); the inliers' indices.
  DisparityPlane robustPlane(const std::vector<Eigen::Vector3d>& pts, double threshold, std::vector<int>* inliers) const;

  StereoOptions options_;
  StereoCamera cam_;
  cv::Mat left_, right_;
  cv::Mat gradient_;  // |d left / dx|, CV_16S
  cv::Mat right_sum_, right_squares_;  // the right image's integral images (CV_64F): a window's sums at once
};

// Triangulation of a pixel at a given disparity, with the covariance from pixel and
// disparity standard deviations.
StereoPoint triangulate(const StereoCamera& cam, double u, double v, double disparity,
                        double sigma_pixel, double sigma_disparity);

// The point where the ray of pixel (u, v) meets the plane n . X = offset (left optical frame).
bool intersectRay(const StereoCamera& cam, double u, double v, const Eigen::Vector3d& n, double offset,
                  Eigen::Vector3d* point);

}  // namespace landmark_anchoring
