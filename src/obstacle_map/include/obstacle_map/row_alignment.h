// Online row alignment of a rectified stereo pair (ROS-free): a rig whose calibration has aged
// a little (the right camera pitched or rolled by a milliradian) leaves the right image's rows
// a fraction of a pixel off the left's, and a semi-global matcher turns that offset into
// disparity errors of pixels along nearly horizontal edges: points above a flat street. The
// offset shows in any pair of the run: corners of the left image tracked into the right one
// (pyramidal Lucas-Kanade) move by their disparity along the row and by the misalignment
// across it. A small turn of the right camera by a pitch and a roll moves the ray (x, y) of a
// pixel (normalised coordinates) across the rows by pitch (1 + y^2) - roll x; fitted per frame
// by least squares, the median of the last frames' fits (the rig's error is constant over a
// run; a frame of few corners on a repeated pattern can fit anything), the
// right image is turned back by the rotation's homography before matching. (A yaw moves
// pixels along the rows only: a disparity bias the rows cannot show.)
#pragma once

#include <deque>

#include <opencv2/core.hpp>

#include "ril_common/stereo_camera.h"

namespace obstacle_map {

struct RowAlignmentOptions {
  bool enabled = true;             // for the node: off, the pair is matched as it comes
  int max_corners = 400;           // left-image corners tracked per frame
  double max_disparity = 64.0;     // px: a track moving farther along the row is a mismatch
  double max_offset = 3.0;         // px: a track moving farther across the rows is a mismatch
  double max_round_trip = 0.3;     // px: tracked back into the left image it must land this close
  int min_tracks = 30;             // a frame with fewer good tracks leaves the estimate as it is
  int window = 15;                 // fits whose median is the estimate
  // Pairs: every n-th pair observed is measured (a rig's calibration ages over minutes, not
  // frames; the tracking cost an eighth of the obstacle map's time at every frame).
  int every = 5;
  // px: an estimate moving no pixel across the rows by more than this leaves the right image as
  // it is (resampling it smooths its noise, which costs the matcher more than a row offset of
  // a twentieth of a pixel does).
  double min_shift = 0.05;
};

// Throws std::invalid_argument naming the option at fault.
void validate(const RowAlignmentOptions& options);

// The right camera's turn off its calibration, about the x (pitch) and z (roll) axes of its
// optical frame (REP-103: x right, y down, z forward), rad.
struct RowMisalignment {
  double pitch = 0, roll = 0;
  int tracks = 0;  // of the fit
};

class RowAlignment {
 public:
  explicit RowAlignment(const RowAlignmentOptions& options = {});

  // The misalignment the grey pair (CV_8UC1, the camera's size) shows; tracks 0 (nothing
  // fitted) if too few corners track. std::invalid_argument for other images.
  RowMisalignment measure(const cv::Mat& left, const cv::Mat& right, const ril_common::StereoCamera& camera) const;
  // Measures every `every`-th pair it is given and, if it fits, takes it into the estimate
  // (the median of the last `window` fits); returns the estimate.
  const RowMisalignment& observe(const cv::Mat& left, const cv::Mat& right, const ril_common::StereoCamera& camera);
  // `right` as the calibrated right camera would see it by the estimate (`right` itself if
  // none or if it moves no pixel by min_shift).
  cv::Mat align(const cv::Mat& right, const ril_common::StereoCamera& camera) const;
  // Whether align resamples (an estimate moving some pixel by min_shift or more).
  bool aligns(const ril_common::StereoCamera& camera) const;

  const RowMisalignment& estimate() const { return estimate_; }
  bool hasEstimate() const { return !fits_.empty(); }
  const RowAlignmentOptions& options() const { return options_; }

 private:
  RowAlignmentOptions options_;
  RowMisalignment estimate_;
  std::deque<RowMisalignment> fits_;  // the last fits
  long observed_ = 0;                  // pairs given to observe
};

}  // namespace obstacle_map
