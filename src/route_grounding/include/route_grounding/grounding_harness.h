// The fast grounding harness for the route follower core (issue 16), ROS-free: one route,
// end to end, without physics or rendering. The real interpreter core reads the route text
// (RIL or English); the symbolic route goes to the real AnchorManager and RouteFollower as the
// ROS nodes give it to them (route_conversion.h); they run frame by frame at 10 Hz of sim
// time. The robot is at each goal the follower gives by the next frame, standing (teleport;
// exact odometry: odom is the world seen from the start pose), unless the goal has no free
// stance, which the planner would refuse; anchoring sees the way there as the walking robot
// would (HarnessOptions::teleport_sight). With HarnessOptions::walk_step it walks there
// instead, straight, that far a frame, and turns on the spot, so that the follower acts on
// every view of the way too (the real robot does). PerceptionStandIn reports what recognition
// would see. Arrival is judged by shared/CITY.md's rule against the generator's Destination.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "ril_common/grid_map.h"
#include "route_follower/route_follower.h"
#include "landmark_anchoring/anchoring.h"
#include "ril_interpreter/interpreter.h"
#include "route_grounding/perception_stand_in.h"
#include "route_grounding/route_generator.h"

namespace route_grounding {

struct HarnessOptions {
  double frame_period = 0.1;  // s of sim time: the cameras' 10 Hz, a frame in which the robot stands
  // The humanoid's pace: a frame in which the robot moves lasts as long as the humanoid takes
  // for that motion, so that the times anchoring and the follower go by (an anchor lost after
  // 1 s unseen, a turn held for 2 s) are the real robot's, not those of a robot 25 times as fast.
  double walk_speed = 0.12;   // m/s
  double turn_speed = 0.5;    // rad/s
  double walk_step = 0;       // m a frame towards the goal, facing the way, then rad a frame turning on the spot; 0: teleport
  // Teleporting, anchoring still sees the way, every this many m (and rad, turning on the spot at
  // the goal), as the walking robot would: what lies between two goals is not skipped. 0: not.
  double teleport_sight = 0.3;
  double time_limit = 1800;   // s of sim time: a route not finished by then fails
  // The left camera on the robot (base_link, its heading x): the humanoid's eyes (URDF).
  Eigen::Vector3d eye = Eigen::Vector3d(0.055, 0.035, 0.534);
  double grid_resolution = 0.05;  // m: the obstacle grid the follower gets (every box of the world)
  double stance_clearance = 0.1;  // m: a goal this close to an obstacle has no free stance
  route_follower::FollowerOptions follower;
  landmark_anchoring::AnchoringOptions anchoring;
  StandInOptions perception;
};

// Whether a pose stands at a destination (shared/CITY.md): on its segment's street, within the
// tolerance of its point along it, and, when the STOP names a side, heading along the segment
// so that the landmark is on that side.
struct Verdict {
  bool arrived = false;
  std::string why;  // what is wrong ("" when arrived), or where it stands
};
Verdict judgeArrival(const Destination& destination, const Pose2D& pose, double pitch, double street_width);

struct RunOutcome {
  bool executable = false;  // the interpreter's verdict on the text
  bool finished = false;    // the follower ended the route (arrived or gave up)
  bool follower_success = false;
  bool arrived = false;     // the judge's verdict
  std::string reason;       // the follower's reason, or why the run ended
  std::string failure;      // "" when arrived: where and why not
  std::string state;        // the follower's task when it ended
  Pose2D end;               // world
  std::optional<Pose2D> last_goal;  // world
  std::vector<route_follower::RouteAction> actions;  // the route as the follower got it
  std::vector<std::string> log;     // the follower's
  std::vector<route_follower::ViewOutcome> views;  // the route's expectations (START, PASS, PAST)
  // Every anchor at the end: "anchor 3 CrossRoads LM5 at (2.01, 3.98) TRACKED", world frame.
  std::vector<std::string> anchors;
  int frames = 0;
};

class GroundingHarness {
 public:
  // Keeps references to all three: they must outlive the harness.
  GroundingHarness(const ode_humanoid_sim::WorldModel& world, const ril_interpreter::Interpreter& interpreter,
                   const landmark_anchoring::ModelLibrary& models, HarnessOptions options = {});

  // A generated route, told in RIL or in English; the perception's noise is seeded from the
  // route's seed and index.
  RunOutcome run(const GeneratedRoute& route, bool english = false) const;
  // Any route text from `start` (world), judged against `destination`.
  RunOutcome run(const std::string& text, const Pose2D& start, const Destination& destination, uint32_t seed) const;

  const PerceptionStandIn& perception() const { return perception_; }

 private:
  ril_common::OccupancyGrid obstacleGrid(const Eigen::Isometry3d& odom_from_world) const;
  bool stanceFree(const ril_common::OccupancyGrid& grid, const ril_common::Pose2& goal) const;
  static bool stepTowards(const ril_common::Pose2& goal, double step, ril_common::Pose2* robot);
  std::vector<Eigen::Isometry3d> wayViews(const ril_common::Pose2& from, const ril_common::Pose2& goal) const;
  double motionTime(const ril_common::Pose2& from, const ril_common::Pose2& to) const;

  const ode_humanoid_sim::WorldModel& world_;
  const ril_interpreter::Interpreter& interpreter_;
  HarnessOptions options_;
  PerceptionStandIn perception_;
};

}  // namespace route_grounding
