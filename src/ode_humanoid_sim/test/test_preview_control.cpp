// Cart-table ZMP preview control: gains, a ZMP step, and a check through the model equation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "ode_humanoid_sim/preview_control.h"

namespace ode_humanoid_sim {
namespace {

TEST(PreviewControl, GainsSettleWithinThePreview) {
  PreviewOptions o;
  o.dt = 0.005;
  o.com_height = 0.26;
  o.preview_time = 1.6;
  const ZmpPreviewController c(o);
  ASSERT_EQ(c.horizon(), 320);
  EXPECT_GT(c.integralGain(), 0.0);
  const auto& g = c.previewGains();
  // The preview gains fall off: the far future hardly matters (the horizon is long enough).
  EXPECT_LT(std::abs(g.back()), 1e-3 * std::abs(g.front()));
  // A constant reference p: the steady state x = p at rest needs zero jerk, i.e. the gains
  // on the position and on the reference cancel: G_x(0) + sum G_d = 0 (with no error sum).
  double sum = 0;
  for (double v : g) sum += v;
  EXPECT_NEAR(c.stateGain()(0) + sum, 0.0, 1e-3 * c.stateGain()(0));
}

TEST(PreviewControl, RefusesBadOptions) {
  PreviewOptions o;
  o.dt = 0;
  EXPECT_THROW(ZmpPreviewController{o}, std::invalid_argument);
  o = PreviewOptions();
  o.com_height = -1;
  EXPECT_THROW(ZmpPreviewController{o}, std::invalid_argument);
  o = PreviewOptions();
  o.preview_time = 0.001;
  EXPECT_THROW(ZmpPreviewController{o}, std::invalid_argument);
}

// The ZMP reference steps by 10 cm at t = 2 s; the CoM follows, starting early.
TEST(PreviewControl, CoMFollowsAZmpStepAndTheCartTableEquationHolds) {
  PreviewOptions o;
  o.dt = 0.005;
  o.com_height = 0.26;
  o.preview_time = 1.6;
  const ZmpPreviewController c(o);
  const int n = c.horizon(), samples = 1200;  // 6 s
  std::vector<double> ref(samples + n + 1);
  for (size_t k = 0; k < ref.size(); ++k) ref[k] = k * o.dt >= 2.0 ? 0.1 : 0.0;
  CartState s;
  std::vector<double> pos, zmp;
  double worst = 0, worst_away = 0, sq = 0;
  for (int k = 0; k < samples; ++k) {
    pos.push_back(s.x(0));
    zmp.push_back(c.zmp(s.x));
    const double e = std::abs(zmp.back() - ref[k]);
    worst = std::max(worst, e);
    sq += e * e;
    if (std::abs(k * o.dt - 2.0) > 0.1) worst_away = std::max(worst_away, e);
    c.update(&s, &ref[k]);
  }
  // The CoM starts before the step (preview), ends on the new ZMP and at rest.
  EXPECT_GT(pos[static_cast<int>(1.9 / o.dt)], 0.005);
  EXPECT_LT(pos[static_cast<int>(1.0 / o.dt)], 0.002);
  EXPECT_NEAR(s.x(0), 0.1, 1e-3);
  EXPECT_NEAR(s.x(1), 0.0, 1e-3);
  // The ZMP follows the step: within 1 cm 0.1 s away from it, never more than half the step.
  EXPECT_LT(worst_away, 0.01);
  EXPECT_LT(worst, 0.05);
  EXPECT_LT(std::sqrt(sq / samples), 0.01);
  // Independently of C x: the ZMP from the cart-table equation with the CoM acceleration
  // taken by finite differences of the sampled positions, p = x - z_c / g * x''.
  double diff = 0;
  for (int k = 1; k + 1 < samples; ++k) {
    const double acc = (pos[k + 1] - 2 * pos[k] + pos[k - 1]) / (o.dt * o.dt);
    const double p = pos[k] - o.com_height / o.gravity * acc;
    diff = std::max(diff, std::abs(p - zmp[k]));
  }
  EXPECT_LT(diff, 1e-3);
}

TEST(PreviewControl, PredictIsTheSampledModelWithinAPeriod) {
  PreviewOptions o;
  const ZmpPreviewController c(o);
  CartState s;
  s.x << 0.01, 0.2, -0.5;
  std::vector<double> ref(c.horizon() + 1, 0.05);
  const Eigen::Vector3d before = s.x;
  const double u = c.update(&s, ref.data());
  EXPECT_LT((ZmpPreviewController::predict(before, u, o.dt) - s.x).norm(), 1e-12);
}

}  // namespace
}  // namespace ode_humanoid_sim
