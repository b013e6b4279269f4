// Footstep plans: the shared step limits file, the check and its messages, the foot gap.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "ril_common/footsteps.h"

namespace ril_common {
namespace {

const std::string kLimits = std::string(TEST_DATA_DIR) + "/step_limits.yaml";

TEST(StepLimits, LoadsTheSharedConfigFile) {
  const StepLimits l = loadStepLimits(kLimits);
  EXPECT_DOUBLE_EQ(l.max_forward, 0.08);
  EXPECT_DOUBLE_EQ(l.max_backward, 0.04);
  EXPECT_DOUBLE_EQ(l.max_lateral, 0.05);
  EXPECT_DOUBLE_EQ(l.max_yaw, 0.35);
  EXPECT_DOUBLE_EQ(l.standing_separation, 0.10);
  EXPECT_DOUBLE_EQ(l.foot_length, 0.16);
  EXPECT_DOUBLE_EQ(l.foot_width, 0.09);
  EXPECT_DOUBLE_EQ(l.max_foot_speed, 0.28);
}

TEST(StepLimits, NamesTheFileAndTheKeyWhenWrong) {
  const std::string path = ::testing::TempDir() + "/bad_limits.yaml";
  {
    std::ofstream f(path);
    f << "max_forward: 0.08\nmax_backward: fast\n";
  }
  try {
    loadStepLimits(path);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("'max_backward' is not a number"), std::string::npos) << e.what();
  }
  {
    std::ofstream f(path);
    f << "max_forward: 0.08\n";
  }
  EXPECT_THROW(loadStepLimits(path), std::runtime_error);
  EXPECT_THROW(loadStepLimits(path + ".missing"), std::runtime_error);
  std::remove(path.c_str());
}

TEST(Footsteps, PoseAlgebra) {
  const Pose2 a{1.0, 2.0, M_PI / 2};
  const Pose2 b = compose(a, {0.1, 0.0, 0.2});
  EXPECT_NEAR(b.x, 1.0, 1e-12);
  EXPECT_NEAR(b.y, 2.1, 1e-12);
  const Pose2 d = relative(a, b);
  EXPECT_NEAR(d.x, 0.1, 1e-12);
  EXPECT_NEAR(d.y, 0.0, 1e-12);
  EXPECT_NEAR(d.yaw, 0.2, 1e-12);
  EXPECT_NEAR(wrapAngle(3 * M_PI), M_PI, 1e-12);
}

TEST(Footsteps, FootGap) {
  const StepLimits l = loadStepLimits(kLimits);
  EXPECT_NEAR(footGap(l, {0, 0.05, 0}, {0, -0.05, 0}), 0.01, 1e-12);   // side by side
  EXPECT_NEAR(footGap(l, {0, 0.03, 0}, {0, -0.03, 0}), -0.03, 1e-12);  // 3 cm overlap
  EXPECT_NEAR(footGap(l, {0.5, 0, 0}, {0, 0, 0}), 0.5 - 0.16, 1e-12);  // one ahead
  // Turned in place by 0.35 rad about the middle: the left heel comes towards the right foot.
  const Pose2 mid{0, 0, 0.35};
  EXPECT_LT(footGap(l, compose(mid, {0, 0.05, 0}), {0, -0.05, 0}), 0.01);
}

TEST(Footsteps, CheckNamesTheFirstBadStepAndTheLimit) {
  const StepLimits l = loadStepLimits(kLimits);
  const Pose2 left{0, 0.05, 0}, right{0, -0.05, 0};
  std::vector<Footstep> steps = {{Foot::kLeft, {0.06, 0.05, 0}, 0.5},
                                 {Foot::kRight, {0.12, -0.05, 0}, 0.5},
                                 {Foot::kLeft, {0.24, 0.05, 0}, 0.5}};  // 0.12 ahead of the right
  StepViolation v = checkSteps(l, left, right, steps);
  ASSERT_FALSE(v.ok());
  EXPECT_EQ(v.step, 2);
  EXPECT_EQ(v.limit, "max_forward");
  EXPECT_EQ(v.message, "step 2 (left foot): forward step 0.120 m breaks max_forward 0.080 m");
  EXPECT_EQ(checkSteps(l, left, right, steps, 10).step, 12);
  steps.resize(2);
  EXPECT_TRUE(checkSteps(l, left, right, steps).ok());

  const auto first = [&](const Footstep& s) { return checkSteps(l, left, right, {s}); };
  EXPECT_EQ(first({Foot::kRight, {-0.05, -0.05, 0}, 0.5}).limit, "max_backward");
  EXPECT_EQ(first({Foot::kLeft, {0, 0.16, 0}, 0.5}).limit, "max_lateral");
  EXPECT_EQ(first({Foot::kRight, {0, -0.16, 0}, 0.5}).limit, "max_lateral");
  EXPECT_EQ(first({Foot::kLeft, {0, 0.07, 0.5}, 0.5}).limit, "max_yaw");
  EXPECT_EQ(first({Foot::kLeft, {0, 0.0, 0}, 0.5}).limit, "min_separation");  // feet overlap
  EXPECT_EQ(first({Foot::kLeft, {0.2, -0.2, 0}, 0.5}).limit, "max_forward");
  EXPECT_EQ(first({Foot::kLeft, {0.0, -0.15, 0}, 0.5}).limit, "min_separation");  // crossed over
  EXPECT_EQ(first({Foot::kLeft, {0.0, 0.1, 0}, 0.1}).limit, "min_duration");
  EXPECT_EQ(first({Foot::kLeft, {0.0, 0.1, 0}, 9.0}).limit, "max_duration");
  // 0.15 m of travel in 0.5 s: 0.30 m/s.
  const StepViolation fast = checkSteps(l, {-0.07, 0.05, 0}, right, {{Foot::kLeft, {0.08, 0.05, 0}, 0.5}});
  EXPECT_EQ(fast.limit, "max_foot_speed");
  EXPECT_EQ(fast.message, "step 0 (left foot): foot speed 0.300 m/s breaks max_foot_speed 0.280 m/s");
  EXPECT_TRUE(checkSteps(l, {-0.07, 0.05, 0}, right, {{Foot::kLeft, {0.08, 0.05, 0}, 0.6}}).ok());
  EXPECT_TRUE(first({Foot::kLeft, {0.08, 0.09, 0.3}, 0.5}).ok());
}

}  // namespace
}  // namespace ril_common
