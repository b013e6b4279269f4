// Which stereo frames bring new evidence to the obstacle model (ROS-free). A frame seen from
// where the last inserted one was repeats its measurement, stereo's errors included: a
// periodic facade (rows of windows) matched one period off gives the same false points frame
// after frame, and the OctoMap's update takes every frame as an independent measurement, so a
// robot standing or creeping would confirm its own mistakes (two hits make an obstacle at the
// route demo's threshold). Such false points lie at a fixed disparity from the camera and move
// with it; a real obstacle stays. A frame is inserted only when the camera has moved or
// turned enough since the last inserted one (as RTAB-Map's RGBD/LinearUpdate and
// AngularUpdate).
#pragma once

#include <Eigen/Geometry>
#include <optional>

namespace obstacle_map {

struct ViewpointOptions {
  double min_distance = 0.05;  // m the camera moves between inserted frames ...
  double min_angle = 0.05;     // ... or rad it turns; both 0: every frame
};

// Throws std::invalid_argument naming the option at fault.
void validate(const ViewpointOptions& options);

class ViewpointGate {
 public:
  explicit ViewpointGate(const ViewpointOptions& options = {});

  // True for the first camera pose and for one min_distance from, or min_angle turned from,
  // the last pose accepted (which it then becomes); false otherwise.
  bool accept(const Eigen::Isometry3d& camera);
  void reset() { last_.reset(); }

 private:
  ViewpointOptions options_;
  std::optional<Eigen::Isometry3d> last_;
};

}  // namespace obstacle_map
