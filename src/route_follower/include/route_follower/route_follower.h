// The paper's action anchoring (Fig. 6), ROS-free: each symbolic action of a route is
// grounded into a dynamic procedure — walk along the street to an end condition, turn at a
// crossroads — whose goals go to the footstep planner, with the end conditions, counts and
// expectations (!VIEW) decided from the anchored landmarks. The follower knows the route and
// what the robot perceives (anchors, its odometry); never the city's layout.
//
// Streets are straight: the follower keeps a street line (a point and a direction in odom),
// starting from the robot's start pose (it starts on a street, facing along it), re-centred
// on every crossroads anchored on it and turned with every turn. See the package README.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "ril_common/grid_map.h"
#include "ril_common/footsteps.h"

namespace route_follower {

using ril_common::Pose2;

// The route as the interpreter gives it (ril_msgs/SymbolicRoute, in the core's terms).
struct RouteLandmark {
  std::string symbol;  // LM3
  std::string name;    // KarStadt
  bool definite = false;
};
struct RouteRelation {
  std::string relation;  // TO, FROM, VIA, ALONG, AROUND, LOC
  std::string region;    // LEFT, RIGHT, FORWARD, BACKWARD, AT, ACROSS, PAST, ...
  std::vector<RouteLandmark> landmarks;
  int count = 0;  // NTH(n); 0: none
};
struct RouteAction {
  int segment = 1;
  std::string primitive;  // BE_AT, GO, VIEW, CH_ORIENT
  std::string command;    // START, STOP, BE, GO, CROSS, PASS, FOLLOW, ROTATE, TURN
  std::vector<RouteRelation> relations;
  std::string script;     // the action's line in the Fig. 4 form
};

// A landmark as anchoring has it (ril_msgs/Anchor): where, and which route symbol it grounds.
struct SeenLandmark {
  int id = -1;
  std::string symbol;  // "" if it grounds none
  std::string name;
  bool definite = false;
  double x = 0, y = 0;  // m, odom
  double confidence = 0;
};

struct FollowerOptions {
  double street_width = 0.8;      // m: a crossroads within 0.75 of it of the street line is on it
  double lookahead = 1.0;         // m: walking goal this far ahead while no end is in sight
  double renew_within = 0.6;      // m: a new walking goal when the robot is this close to the last
  double arrive_xy = 0.10;        // m: a goal is reached when the robot stands this close
  double arrive_yaw = 0.20;       // rad
  double goal_shift = 0.10;       // m: an end goal moves (new anchor position) by more: sent again
  double block_length = 2.0;      // m: crossroads spacing assumed until two have been seen
  double at_crossroads = 0.35;    // m: a crossroads this close is the one the robot stands at
  double across_beyond = 0.25;    // m: CROSS ends this far beyond the crossroads' far edge
  double fallback_margin = 0.5;   // m: a landmark not seen when the robot is this far past the street's last crossroads: fall back
  double segment_timeout = 240;   // s (sim): a segment not done by then: lost
  double walk_limit = 1.5;        // a walk (to the n-th crossroads) longer than this times (n) blocks: lost
  // Keeping to the middle of the street: building fronts on both sides in the obstacle grid,
  // looked for up to front_search (m) to either side, at samples every 0.2 m from centre_from
  // to centre_to (m) ahead; a pair whose fronts are front_gap_min..max (m) apart counts.
  double front_search = 1.0, centre_from = 0.3, centre_to = 1.7;
  double front_gap_min = 0.9, front_gap_max = 1.4;
  // Or between its kerb lines (the ground markings grid): marking cells up to kerb_search (m)
  // to either side, centre_from..centre_to ahead; a line is marking cells at one distance from
  // the street line (within a cell or two) along at least kerb_min_length (m), and two lines
  // kerb_gap_min..max (m) apart whose middle lies within kerb_max_shift (m) of the street line
  // are the street's kerbs (of several such pairs, the one nearest the line): other lines
  // along the street (a parking lot's border, beyond the pavement) do not lead it astray.
  double kerb_search = 0.8, kerb_min_length = 0.4, kerb_max_shift = 0.25;
  double kerb_gap_min = 0.7, kerb_gap_max = 0.82;
  // The kerbs also give the street's direction: the street line turns by this share of the
  // angle the two lines make with it (fitted over the stretch ahead, at least kerb_fit_span
  // m of it seen) at every frame, so that a drifting heading estimate (odom) does not turn the
  // robot off the street where it sees no kerbs (across a crossroads, after a turn). 0: off.
  double kerb_align_gain = 0.25, kerb_fit_span = 0.8;
  double crossroads_range = 3.0;  // m: with no kerbs in sight, centred on a crossroads this near ahead (else on the fronts)
  double goal_clearance = 0.2;    // m: a goal is moved sideways until the grid is free this far around it
  double goal_sidestep = 0.3;     // m: by this much at most
  int max_planner_failures = 3;   // plans failed one after the other: the route is blocked
  int max_resends = 3;            // the robot stands short of a turn's or walk's end: asked again
};

// Throws std::invalid_argument naming the first option out of range (every length, angle and
// time > 0, kerb_gap_max >= kerb_gap_min, kerb_align_gain in [0, 1], max_planner_failures >= 1,
// max_resends >= 0).
void checkOptions(const FollowerOptions& options);

struct FollowerInput {
  double time = 0;                  // s, sim
  Pose2 robot;                      // base_link in odom
  bool standing = true;             // the walking controller stands (no plan under way)
  bool fallen = false;
  std::vector<SeenLandmark> landmarks;
  bool planner_failed = false;      // the planner could not reach the last goal sent
  bool planner_not_ready = false;   // it could not plan yet (no stance or map): send again
  std::string planner_reason;
  const ril_common::OccupancyGrid* obstacles = nullptr;  // the obstacle grid (odom), if any
  const ril_common::OccupancyGrid* markings = nullptr;   // the ground markings (kerb lines; odom), if any
};

struct FollowerOutput {
  std::optional<Pose2> goal;  // a new goal for the planner (body pose in odom), only when it changed
  bool finished = false;
  bool success = false;
  std::string reason;
};

struct ViewOutcome {
  size_t action = 0;  // index in the route's actions
  std::string symbol, name, side;
  bool confirmed = false;
  double confidence = 0;
  std::string text() const;  // "LM3 KarStadt RIGHT confirmed 0.92"
};

class RouteFollower {
 public:
  // Throws std::invalid_argument for options checkOptions refuses.
  RouteFollower(std::vector<RouteAction> actions, FollowerOptions options = {});

  FollowerOutput update(const FollowerInput& in);

  // Feedback.
  int segment() const;                  // 1-based segment of the action under way
  int segmentCount() const { return segment_count_; }
  int segmentsDone() const;
  std::string actionScript() const;     // the action under way, Fig. 4 form
  const std::string& state() const { return state_; }
  double progress() const;              // 0..1 over the procedures
  const std::vector<std::string>& log() const { return log_; }
  const std::vector<ViewOutcome>& views() const { return views_; }
  bool finished() const { return finished_; }
  double streetHeading() const { return line_.heading(); }  // rad in odom: the street line's direction
  // The procedures the route was grounded into, one line each (for the log and tests).
  std::vector<std::string> plan() const;

  // Everything learnt on the way (the task under way, the street line, the goal sent, the
  // counts, the expectations met, the log), as JSON: a follower of the same route made anew
  // (its node died and was respawned) resumes from it, deciding on as this one would.
  std::string saveProgress() const;
  // Throws std::invalid_argument naming the field when `json` is malformed or is the progress
  // of another route (another plan); the follower is then unchanged.
  void resume(const std::string& json);

 private:
  enum class Kind { kWalk, kTurn };
  enum class End { kUnset, kCrossroads, kLandmark, kAcross };
  struct Task {
    Kind kind = Kind::kWalk;
    size_t action = 0;  // the action it grounds (feedback)
    int segment = 1;
    End end = End::kUnset;
    int count = 1;                // the n-th crossroads
    RouteLandmark landmark;       // End::kLandmark
    std::string side;             // LEFT, RIGHT or "" (anywhere)
    bool destination = false;
    bool from_crossroads = false; // End::kAcross: the robot stands at the crossroads it crosses (it walked or turned there)
    double turn = 0;              // rad, left positive (Kind::kTurn)
    std::vector<size_t> views;    // indices into views_
  };
  struct Line {
    double x = 0, y = 0, ux = 1, uy = 0;
    double along(double px, double py) const { return (px - x) * ux + (py - y) * uy; }
    double lateral(double px, double py) const { return -(px - x) * uy + (py - y) * ux; }  // left positive
    double heading() const;
  };

  void compile();
  Task& walkFor(int segment, size_t action);
  Task& walkOnFor(int segment, size_t action);
  void startTask(const FollowerInput& in);
  void finish(FollowerOutput* out, bool success, const std::string& reason);
  void note(const std::string& line);
  void checkViews(const FollowerInput& in, const std::vector<size_t>& which);
  // Move the street line sideways onto the middle between the kerb lines / the building fronts
  // ahead; false if the grids do not show them.
  bool centreOnKerbs(const FollowerInput& in);
  // Turns the street line by kerb_align_gain of `angle` (rad, left positive) about the point
  // `at` m along it.
  void turnLine(double angle, double at);
  bool centreOnFronts(const FollowerInput& in);
  bool centreOnCrossroads(const FollowerInput& in);
  void shiftLine(double left);  // m, left positive
  Pose2 clearOf(const FollowerInput& in, const Pose2& goal, double slide = 0) const;
  std::vector<SeenLandmark> crossroadsAhead(const FollowerInput& in) const;
  const SeenLandmark* findLandmark(const FollowerInput& in, const Task& task) const;
  std::optional<Pose2> walkEnd(const FollowerInput& in, Task& task);
  void blockAround(const FollowerInput& in, double at, std::optional<double>* behind, std::optional<double>* next) const;
  std::optional<double> blindBlockMiddle(const FollowerInput& in) const;
  bool streetEnded(const FollowerInput& in) const;
  bool walkedTooFar(const FollowerInput& in, const Task& task) const;
  bool send(const Pose2& goal, FollowerOutput* out);
  bool reached(const FollowerInput& in, const Pose2& goal, bool with_yaw) const;
  bool resend(const FollowerInput& in, FollowerOutput* out);

  std::vector<RouteAction> actions_;
  FollowerOptions options_;
  std::vector<Task> tasks_;
  std::vector<ViewOutcome> views_;
  std::vector<size_t> start_views_;  // the START's expectations
  std::vector<std::string> log_;
  int segment_count_ = 1;

  bool started_ = false, finished_ = false;
  size_t current_ = 0;
  bool task_started_ = false;
  double task_start_time_ = 0;
  double walk_start_along_ = 0;
  bool start_at_crossroads_ = false;  // the task began with the robot at last_crossroads_
  std::optional<Pose2> crossing_;     // the crossroads a CROSS walk crosses (on the street line)
  std::optional<Pose2> street_entry_;  // the crossroads where the robot turned into this street, if at one
  Line line_;
  std::optional<Pose2> sent_;       // the last goal sent
  bool sent_is_end_ = false;        // it is the task's end (not a walking goal on the way)
  int planner_failures_ = 0;
  int resends_ = 0;             // of the task's end goal
  bool retry_ = false;          // send the goal again even if unchanged
  double carrot_extra_ = 0;     // m, added to the lookahead after failed walking goals
  bool fallback_noted_ = false;
  std::array<int, 4> centred_by_{};  // frames of the walk centred on: kerbs, a crossroads, fronts, nothing
  std::optional<Pose2> last_crossroads_;  // where the robot last stood at a crossroads
  std::optional<double> measured_block_;  // m, between the last two crossroads walked
  int segments_done_ = 0;
  std::string state_ = "waiting";
};

}  // namespace route_follower
