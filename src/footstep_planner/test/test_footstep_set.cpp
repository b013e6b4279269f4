// The footstep sets: ours inside the walking controller's limits, humanoid_navigation's ASIMO
// and NAO sets loaded as published, errors naming the file and key.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "footstep_planner/footstep_set.h"
#include "ril_common/input_error.h"

namespace footstep_planner {
namespace {

using ril_common::Foot;
using ril_common::Footstep;
using ril_common::Pose2;

TEST(FootstepSet, HumanoidStepsPassTheWalkingControllersLimitsForBothFeet) {
  const FootstepPlannerOptions o = loadFootstepPlannerOptions(CONFIG_DIR "/footsteps_humanoid.yaml");
  const ril_common::StepLimits limits = ril_common::loadStepLimits(STEP_LIMITS);
  EXPECT_DOUBLE_EQ(o.foot_separation, limits.standing_separation);
  EXPECT_DOUBLE_EQ(o.foot_size_x, limits.foot_length);
  EXPECT_DOUBLE_EQ(o.foot_size_y, limits.foot_width);
  EXPECT_DOUBLE_EQ(o.origin_shift_x, limits.foot_front_offset);
  EXPECT_DOUBLE_EQ(o.min_duration, limits.min_duration);
  EXPECT_DOUBLE_EQ(o.max_foot_speed, limits.max_foot_speed);
  ASSERT_GE(o.footsteps.size(), 8u);
  // From a standing stance, at some heading: each step of the set, by either foot.
  const Pose2 body{1.3, -0.4, 0.7};
  const Pose2 left = ril_common::compose(body, {0, limits.standing_separation / 2, 0});
  const Pose2 right = ril_common::compose(body, {0, -limits.standing_separation / 2, 0});
  for (size_t i = 0; i < o.footsteps.size(); ++i) {
    const StepDisplacement& d = o.footsteps[i];
    for (const Foot swing : {Foot::kLeft, Foot::kRight}) {
      const Pose2& stance = swing == Foot::kLeft ? right : left;
      const Pose2& from = swing == Foot::kLeft ? left : right;
      const double side = swing == Foot::kLeft ? 1 : -1;
      Footstep step{swing, ril_common::compose(stance, {d.x, side * d.y, side * d.theta}), 0};
      const double travel = std::hypot(step.target.x - from.x, step.target.y - from.y);
      step.duration = std::max(o.step_duration, travel / limits.max_foot_speed * 1.0001);
      const auto v = ril_common::checkSteps(limits, left, right, {step});
      EXPECT_TRUE(v.ok()) << "entry " << i << ": " << v.message;
    }
  }
  // The bounds of the planner's own (closing) steps: at their corners, still inside.
  for (const double x : {o.max_inverse_step.x, o.max_step.x})
    for (const double y : {o.max_inverse_step.y, o.max_step.y}) {
      Footstep step{Foot::kLeft, ril_common::compose(right, {x, y, 0}), 3.0};
      EXPECT_TRUE(ril_common::checkSteps(limits, left, right, {step}).ok()) << x << ", " << y;
    }
  EXPECT_LE(o.max_step.theta, limits.max_yaw);
  EXPECT_GE(o.max_inverse_step.theta, -limits.max_yaw);
}

TEST(FootstepSet, LoadsHumanoidNavigationsAsimoSet) {
  const FootstepPlannerOptions o = loadFootstepPlannerOptions(CONFIG_DIR "/footsteps_asimo.yaml");
  ASSERT_EQ(o.footsteps.size(), 14u);
  EXPECT_DOUBLE_EQ(o.footsteps[1].x, 0.22);
  EXPECT_DOUBLE_EQ(o.footsteps[3].theta, 0.70);
  EXPECT_DOUBLE_EQ(o.footsteps[13].theta, -0.25);
  EXPECT_DOUBLE_EQ(o.foot_size_x, 0.16);
  EXPECT_DOUBLE_EQ(o.foot_size_y, 0.10);
  EXPECT_DOUBLE_EQ(o.foot_separation, 0.14);
  EXPECT_DOUBLE_EQ(o.max_step.y, 0.28);
  EXPECT_DOUBLE_EQ(o.max_inverse_step.theta, -0.4);
  EXPECT_DOUBLE_EQ(o.step_cost, 0.1);
  EXPECT_EQ(o.num_angle_bins, 64);
  EXPECT_EQ(o.step_range_x.size(), 4u);
  EXPECT_LT(o.min_separation, 0);  // not in the file: unchecked
  // The bounds (foot/max, step_range): the long step inside, one beyond them not; its set
  // holds steps outside them too (0.15, 0.11, -0.4), as humanoid_navigation allows.
  EXPECT_TRUE(o.withinBounds(o.footsteps[1]));
  EXPECT_FALSE(o.withinBounds(o.footsteps[5]));
  EXPECT_FALSE(o.withinBounds({0.25, 0.14, 0}));
  EXPECT_FALSE(o.withinBounds({0.0, 0.10, 0}));
}

// Issue 19: on maps of coarse cells the ASIMO set plans on the map's own cell, 32 bins, 1000000
// states, refined; maps of 1 cm and 2 cm cells keep its own lattice.
TEST(FootstepSet, CoarseMapsOnlyOnMapsOfCoarseCells) {
  const FootstepPlannerOptions o = loadFootstepPlannerOptions(CONFIG_DIR "/footsteps_asimo.yaml");
  EXPECT_DOUBLE_EQ(o.coarse_maps.resolution, 0.04);
  for (const double fine : {0.01, 0.02, double(0.02f), 0.039}) {
    const FootstepPlannerOptions f = o.forMap(fine);
    EXPECT_EQ(f.cell_size, o.cell_size) << fine;
    EXPECT_EQ(f.num_angle_bins, o.num_angle_bins) << fine;
    EXPECT_EQ(f.max_states, o.max_states) << fine;
    EXPECT_EQ(f.refine, o.refine) << fine;
    EXPECT_EQ(f.coarse_maps.resolution, o.coarse_maps.resolution) << fine;
  }
  for (const double coarse : {0.04, double(0.04f), 0.05, 0.1}) {
    const FootstepPlannerOptions c = o.forMap(coarse);
    EXPECT_DOUBLE_EQ(c.cell_size, coarse);
    EXPECT_EQ(c.num_angle_bins, 32);
    EXPECT_EQ(c.max_states, 1000000);
    EXPECT_TRUE(c.refine);
    EXPECT_EQ(c.coarse_maps.resolution, 0.0) << "applied once";
    EXPECT_EQ(c.footsteps.size(), o.footsteps.size());
  }
  // The humanoid set (the route demo's, on 2 cm grids): its own lattice up to 2 cm maps.
  const FootstepPlannerOptions h = loadFootstepPlannerOptions(CONFIG_DIR "/footsteps_humanoid.yaml");
  for (const double fine : {0.01, 0.02, double(0.02f)}) {
    EXPECT_EQ(h.forMap(fine).cell_size, h.cell_size);
    EXPECT_EQ(h.forMap(fine).num_angle_bins, h.num_angle_bins);
    EXPECT_EQ(h.forMap(fine).max_states, h.max_states);
  }
  EXPECT_DOUBLE_EQ(h.forMap(0.05).cell_size, 0.025);
  EXPECT_EQ(h.forMap(0.05).num_angle_bins, 72);
  EXPECT_EQ(h.forMap(0.05).max_states, 1000000);
  EXPECT_FALSE(h.forMap(0.05).refine);
}

TEST(FootstepSet, LoadsHumanoidNavigationsNaoSet) {
  const FootstepPlannerOptions o = loadFootstepPlannerOptions(CONFIG_DIR "/footsteps_nao.yaml");
  ASSERT_EQ(o.footsteps.size(), 12u);
  EXPECT_DOUBLE_EQ(o.footsteps[6].x, 0.015);
  EXPECT_DOUBLE_EQ(o.foot_size_y, 0.088);
  EXPECT_DOUBLE_EQ(o.origin_shift_y, 0.006);
  EXPECT_DOUBLE_EQ(o.cell_size, 0.005);
  EXPECT_EQ(o.num_angle_bins, 128);
  ASSERT_EQ(o.step_range_x.size(), 12u);
  // The step_range polygon: (0.07, 0.10) is inside, (0.07, 0.15) beyond its slanted front.
  EXPECT_TRUE(o.withinBounds({0.07, 0.10, 0}));
  EXPECT_FALSE(o.withinBounds({0.07, 0.15, 0}));
}

class TempFile {
 public:
  explicit TempFile(const std::string& text) : path_(::testing::TempDir() + "fp_set_" + std::to_string(counter_++) + ".yaml") {
    std::ofstream(path_) << text;
  }
  ~TempFile() { std::remove(path_.c_str()); }
  const std::string& path() const { return path_; }

 private:
  static int counter_;
  std::string path_;
};
int TempFile::counter_ = 0;

std::string loadError(const std::string& text) {
  const TempFile f(text);
  try {
    loadFootstepPlannerOptions(f.path());
  } catch (const ril_common::InputError& e) {
    EXPECT_EQ(e.source(), f.path());
    return e.reason();
  }
  return "(no error)";
}

TEST(FootstepSet, FlatSlashKeysAsRosparamReadsThem) {
  // humanoid_navigation's older files spell the keys flat.
  const TempFile f(
      "footsteps/x: [0.0, 0.1]\nfootsteps/y: [0.14, 0.14]\nfootsteps/theta: [0.0, 0.0]\n"
      "foot/separation: 0.14\nfoot:\n  max:\n    step/x: 0.15\n");
  const FootstepPlannerOptions o = loadFootstepPlannerOptions(f.path());
  ASSERT_EQ(o.footsteps.size(), 2u);
  EXPECT_DOUBLE_EQ(o.footsteps[1].x, 0.1);
  EXPECT_DOUBLE_EQ(o.max_step.x, 0.15);
}

TEST(FootstepSet, ErrorsNameTheFileAndKey) {
  const std::string steps = "footsteps: {x: [0.0, 0.1], y: [0.14, 0.14], theta: [0.0, 0.0]}\n";
  EXPECT_NE(loadError("step_cost: 0.1\n").find("footsteps/x"), std::string::npos);
  EXPECT_NE(loadError("").find("expected a map"), std::string::npos);
  EXPECT_NE(loadError("footsteps: {x: [0.0, 0.1], y: [0.14], theta: [0.0, 0.0]}\n").find("'footsteps/y'"),
            std::string::npos);
  EXPECT_NE(loadError(steps + "foot: {size: {x: wide}}\n").find("'foot/size/x' is not a number"), std::string::npos);
  EXPECT_NE(loadError(steps + "accuracy: {num_angle_bins: 2}\n").find("'accuracy/num_angle_bins'"), std::string::npos);
  EXPECT_NE(loadError(steps + "foot: {separation: 0.5}\n").find("'foot/separation'"), std::string::npos);
  EXPECT_NE(loadError("footsteps: [").find("line"), std::string::npos);
  EXPECT_NE(loadError(steps + "search: {max_expansions_retry: 0.5}\n").find("'search/max_expansions_retry'"),
            std::string::npos);
  EXPECT_NE(loadError(steps + "search: {refine: maybe}\n").find("'search/refine'"), std::string::npos);
  EXPECT_NE(loadError(steps + "coarse_maps: {resolution: -0.05}\n").find("'coarse_maps/resolution'"), std::string::npos);
  EXPECT_NE(loadError(steps + "coarse_maps: {num_angle_bins: 2}\n").find("'coarse_maps/num_angle_bins'"), std::string::npos);
  EXPECT_NE(loadError(steps + "coarse_maps: {max_states: 10}\n").find("'coarse_maps/max_states'"), std::string::npos);
  EXPECT_NE(loadError(steps + "coarse_maps: {refine: maybe}\n").find("'coarse_maps/refine'"), std::string::npos);
  EXPECT_NE(loadError(steps + "body_path: {iterations: 0}\n").find("'body_path/iterations' must be >= 1"),
            std::string::npos);
  EXPECT_NE(loadError(steps + "body_path: {iterations: -5}\n").find("'body_path/iterations' is not an integer"),
            std::string::npos);
  // The wall-clock bound it replaced: refused, not silently ignored.
  EXPECT_NE(loadError(steps + "body_path: {time: 0.05}\n").find("'body_path/time' is no longer read"),
            std::string::npos);
  // A set entry closer than foot/min_separation.
  EXPECT_NE(loadError("footsteps: {x: [0.0], y: [0.10], theta: [0.0]}\nfoot: {min_separation: 0.01}\n")
                .find("entry 0"),
            std::string::npos);
  try {
    loadFootstepPlannerOptions("/nonexistent/footsteps.yaml");
    ADD_FAILURE() << "no error";
  } catch (const ril_common::InputError& e) {
    EXPECT_EQ(e.source(), "/nonexistent/footsteps.yaml");
  }
}

}  // namespace
}  // namespace footstep_planner
