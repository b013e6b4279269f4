#include "ode_humanoid_sim/preview_control.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace ode_humanoid_sim {

ZmpPreviewController::ZmpPreviewController(const PreviewOptions& options) : options_(options) {
  const auto bad = [](const std::string& why) { throw std::invalid_argument("preview control: " + why); };
  if (!(options.dt > 0)) bad("dt must be > 0");
  if (!(options.com_height > 0)) bad("com_height must be > 0");
  if (!(options.gravity > 0)) bad("gravity must be > 0");
  if (!(options.zmp_weight > 0) || !(options.jerk_weight > 0)) bad("the weights must be > 0");
  const int n = static_cast<int>(std::lround(options.preview_time / options.dt));
  if (n < 1) bad("preview_time must cover at least one period");
  const double dt = options.dt;
  a_ << 1, dt, dt * dt / 2, 0, 1, dt, 0, 0, 1;
  b_ << dt * dt * dt / 6, dt * dt / 2, dt;
  c_ << 1, 0, -options.com_height / options.gravity;

  // Katayama's augmented (incremental) system, state (e[k], x[k] - x[k-1]):
  // A~ = [1 CA; 0 A], B~ = [CB; B], weight Q~ = diag(Q_e, 0, 0, 0).
  Eigen::Matrix4d at = Eigen::Matrix4d::Zero();
  at(0, 0) = 1;
  at.block<1, 3>(0, 1) = c_ * a_;
  at.block<3, 3>(1, 1) = a_;
  Eigen::Vector4d bt;
  bt(0) = c_ * b_;
  bt.tail<3>() = b_;
  Eigen::Matrix4d q = Eigen::Matrix4d::Zero();
  q(0, 0) = options.zmp_weight;
  const double r = options.jerk_weight;
  // Riccati iteration P <- A'PA - A'PB (R + B'PB)^-1 B'PA + Q until it settles.
  Eigen::Matrix4d p = q;
  bool converged = false;
  for (int it = 0; it < 200000; ++it) {
    const double s = r + bt.dot(p * bt);
    const Eigen::RowVector4d pba = bt.transpose() * p * at;
    Eigen::Matrix4d next = at.transpose() * p * at - pba.transpose() * pba / s + q;
    next = 0.5 * (next + next.transpose()).eval();
    const double change = (next - p).norm();
    p = next;
    if (change <= 1e-11 * p.norm()) {
      converged = true;
      break;
    }
  }
  if (!converged) bad("the Riccati iteration did not converge");
  const double s = r + bt.dot(p * bt);
  const Eigen::RowVector4d k = bt.transpose() * p * at / s;
  gi_ = k(0);
  gx_ = k.tail<3>();
  // Preview gains: G_d[1] = -G_i, G_d[j] = (R + B'PB)^-1 B' X[j-1], X[j] = Ac' X[j-1],
  // X[1] = -Ac' P I, Ac = A~ - B~ K.
  const Eigen::Matrix4d ac = at - bt * k;
  Eigen::Vector4d x = -ac.transpose() * p * Eigen::Vector4d::UnitX();
  preview_gains_.resize(n);
  preview_gains_[0] = -gi_;
  for (int j = 1; j < n; ++j) {
    preview_gains_[j] = bt.dot(x) / s;
    x = ac.transpose() * x;
  }
}

double ZmpPreviewController::update(CartState* state, const double* ref) const {
  state->error_sum += zmp(state->x) - ref[0];
  double u = -gi_ * state->error_sum - gx_ * state->x;
  for (size_t j = 0; j < preview_gains_.size(); ++j) u -= preview_gains_[j] * ref[j + 1];
  state->x = a_ * state->x + b_ * u;
  return u;
}

Eigen::Vector3d ZmpPreviewController::predict(const Eigen::Vector3d& x, double u, double t) {
  return Eigen::Vector3d(x(0) + x(1) * t + x(2) * t * t / 2 + u * t * t * t / 6,
                         x(1) + x(2) * t + u * t * t / 2, x(2) + u * t);
}

}  // namespace ode_humanoid_sim
