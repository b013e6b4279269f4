// ZMP preview control of the cart-table model (Kajita et al., "Biped walking pattern generation
// by using preview control of zero-moment point", ICRA 2003), one horizontal axis at a time.
//
// The cart (the CoM) moves at the constant height z_c; its jerk is the input. With the state
// x = (position, velocity, acceleration) sampled every dt the model is
//   x[k+1] = A x[k] + B u[k],  p[k] = C x[k] = position - z_c / g * acceleration  (the ZMP),
// and the controller (Katayama's servo form, an integral of the ZMP error plus a preview of the
// ZMP reference over N samples) is
//   u[k] = -G_i sum_{i<=k} (p[i] - p_ref[i]) - G_x x[k] - sum_{j=1..N} G_d[j] p_ref[k+j].
// The gains come from the discrete algebraic Riccati equation, solved once at construction.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace ode_humanoid_sim {

struct PreviewOptions {
  double dt = 0.005;           // s, control period
  double com_height = 0.25;    // m, z_c: height of the CoM above the ground
  double preview_time = 1.6;   // s, N = preview_time / dt samples of future reference
  double zmp_weight = 1.0;     // Q_e, weight of the ZMP error
  double jerk_weight = 1e-6;   // R, weight of the input (jerk)
  double gravity = 9.81;       // m/s^2
};

struct CartState {
  Eigen::Vector3d x = Eigen::Vector3d::Zero();  // m, m/s, m/s^2
  double error_sum = 0.0;                       // m, sum of the ZMP errors so far
};

class ZmpPreviewController {
 public:
  // Throws std::invalid_argument for options out of range (non-positive dt, height, weights,
  // a preview shorter than one period) or if the Riccati iteration does not converge.
  explicit ZmpPreviewController(const PreviewOptions& options);

  const PreviewOptions& options() const { return options_; }
  int horizon() const { return static_cast<int>(preview_gains_.size()); }  // N
  double integralGain() const { return gi_; }
  const Eigen::RowVector3d& stateGain() const { return gx_; }
  const std::vector<double>& previewGains() const { return preview_gains_; }  // G_d[1..N]

  // One control period. `ref` holds the ZMP reference at samples k .. k+N (horizon() + 1
  // values). Advances `state` to sample k+1 and returns the jerk applied.
  double update(CartState* state, const double* ref) const;

  // The ZMP of a cart state.
  double zmp(const Eigen::Vector3d& x) const { return x(0) - options_.com_height / options_.gravity * x(2); }
  // The state `t` seconds after `x` under constant jerk u (0 <= t <= dt for the sampled model).
  static Eigen::Vector3d predict(const Eigen::Vector3d& x, double u, double t);

 private:
  PreviewOptions options_;
  Eigen::Matrix3d a_;
  Eigen::Vector3d b_;
  Eigen::RowVector3d c_;
  double gi_ = 0.0;
  Eigen::RowVector3d gx_;
  std::vector<double> preview_gains_;
};

}  // namespace ode_humanoid_sim
