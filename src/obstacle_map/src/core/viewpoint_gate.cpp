#include "obstacle_map/viewpoint_gate.h"

#include <cmath>
#include <stdexcept>

namespace obstacle_map {

void validate(const ViewpointOptions& o) {
  if (!(o.min_distance >= 0 && std::isfinite(o.min_distance)))
    throw std::invalid_argument("viewpoint min_distance must be >= 0 and finite");
  if (!(o.min_angle >= 0 && std::isfinite(o.min_angle))) throw std::invalid_argument("viewpoint min_angle must be >= 0 and finite");
}

ViewpointGate::ViewpointGate(const ViewpointOptions& options) : options_(options) { validate(options_); }

bool ViewpointGate::accept(const Eigen::Isometry3d& camera) {
  if (last_) {
    const double moved = (camera.translation() - last_->translation()).norm();
    const double turned = Eigen::AngleAxisd(last_->linear().transpose() * camera.linear()).angle();
    if (moved < options_.min_distance && turned < options_.min_angle) return false;
  }
  last_ = camera;
  return true;
}

}  // namespace obstacle_map
