// Landmark recognition in a stereo frame (ROS-free): percepts, per feature class of the
// lexicon.
//
// - Symbol (logos): saturated regions whose hue histogram correlates with a logo's, SIFT
//   keypoints of the region matched to the logo's (ratio test), a homography by RANSAC
//   (geometric check); the percept is the logo's quadrilateral.
// - Color (crossroads patches, parking): hue segmentation with the model's hue band, on a
//   horizontal plane on the ground, within the size range of the class.
// - Shape (town hall, railway station): the wall of the model's colour on a vertical plane,
//   its openings (windows, doors) mapped onto the plane in metres and compared with the
//   model's (size and Hu-moment contour match): the building's contour descriptor.
// - Texture (ordinary buildings): windows (dark, rectangular, in a pale, unsaturated wall,
//   framed) grouped on a vertical plane, their sizes in metres against the facade family's.
// Each percept is located by stereo (disparity plane of its region) and, given the camera's
// pose, in odom. Every candidate is measured against the models of its class, turned into a
// knoxel by the sensor model h and given the membership in g(model) as its confidence: the
// best model names the percept; below `accept` it is kept as a weak candidate only.
#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "landmark_anchoring/appearance.h"
#include "landmark_anchoring/conceptual_space.h"
#include "landmark_anchoring/stereo.h"

namespace landmark_anchoring {

// pi_i of the paper: a region of the left image recognised as a landmark of the lexicon.
struct Percept {
  std::string name;  // the lexicon landmark it was recognised as (KarStadt, Building, ...)
  FeatureClass feature_class = FeatureClass::kShape;
  bool definite = true;
  cv::Rect roi;                        // in the left image
  std::vector<cv::Point2f> outline;    // region outline (logo quadrilateral, contour), left image
  cv::Point2d pixel;                   // the point the percept stands for, left image
  bool truncated = false;              // the region reaches the image border
  Measurement measurement;
  Knoxel knoxel;                       // h(measurement)
  HueHistogram hue{};                  // of the region
  double confidence = 0;               // membership of the knoxel in g(name)
  bool weak = false;                   // below the acceptance threshold: a candidate only
  std::string runner_up;               // the second best model of the class ("" if none)
  double runner_up_confidence = 0;
  // Stereo localisation.
  bool localised = false;
  Eigen::Vector3d position_camera = Eigen::Vector3d::Zero();    // m, left optical frame
  Eigen::Matrix3d covariance_camera = Eigen::Matrix3d::Zero();  // m^2
  Eigen::Vector3d position = Eigen::Vector3d::Zero();           // m, odom (camera frame if no pose)
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();             // surface normal (odom), towards the camera
  // A patch on the ground: the outline of what the view shows of it on its plane, odom x y (m);
  // several when anchoring merges the pieces of a patch split by something in front of it.
  std::vector<std::vector<Eigen::Vector2d>> footprint;
  int stereo_points = 0;               // matched points on the region's plane
  double stereo_residual = 0;          // px, RMS disparity residual of the plane
  double distance = 0;                 // m from the left camera
  double bearing = 0;                  // rad about odom z from the camera's heading, left positive
};

struct RecognizerOptions {
  double accept = 0.5;      // confidence of a recognised percept
  double candidate = 0.15;  // weak candidates down to this are kept (ambiguity resolution)
  bool symbols = true, colors = true, shapes = true, textures = true;
  // Symbol
  int sat_min = 90, val_min = 50;  // saturated pixels that may be part of a logo
  double min_hue_correlation = 0.5;  // to try SIFT against a logo
  int sift_max_side = 120;           // px: larger regions are scaled down for SIFT
  double sift_contrast = 0.03;
  double ratio = 0.8;                // Lowe's ratio test
  double ransac_px = 4.0;            // homography reprojection threshold, px of 320 x 240
  int min_sift_matches = 6;
  // s: a region of a walk (frames with a pose, time going on) on which SIFT found no logo is
  // not searched again for this long while it stays where it was (0.25 m), the camera within
  // 0.5 m of where it saw it, and the region within 1.3 times its area then: a traffic cone
  // or a red wall walked past costs one SIFT a second, not ten. 0: SIFT on every frame.
  double sift_revisit = 1.0;
  // Regions smaller than this (px of a 320 x 240 image; scaled with the image) are skipped.
  int min_area_symbol = 150, min_area_color = 80, min_area_shape = 250;
  int min_windows = 3;
  StereoOptions stereo;
  bool debug = false;  // print every candidate's measurements to stderr
};

// Throws std::invalid_argument unless accept is in (0, 1] and candidate in [0, accept].
void checkOptions(const RecognizerOptions& options);

struct RecognitionTiming {
  double total_ms = 0, prepare_ms = 0, symbol_ms = 0, color_ms = 0, shape_ms = 0, texture_ms = 0;
  int sift_searches = 0;  // regions SIFT ran on
};

class Recognizer {
 public:
  // Throws std::invalid_argument for options checkOptions refuses.
  explicit Recognizer(const ModelLibrary& models, RecognizerOptions options = {});
  ~Recognizer();

  // Every percept of the frame: recognised ones (weak == false) and weak candidates.
  std::vector<Percept> recognise(const StereoFrame& frame);
  const RecognitionTiming& timing() const { return timing_; }
  const ModelLibrary& models() const { return models_; }
  const RecognizerOptions& options() const { return options_; }

 private:
  struct Impl;
  const ModelLibrary& models_;
  RecognizerOptions options_;
  RecognitionTiming timing_;
  std::unique_ptr<Impl> impl_;
};

// Fills position, covariance, normal, distance and bearing of a percept from its camera-frame
// values and the frame's pose.
void placeInOdom(const StereoFrame& frame, Percept* p);

}  // namespace landmark_anchoring
