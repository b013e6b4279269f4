#include "route_grounding/grounding_harness.h"

#include <cmath>
#include <cstdio>

#include "route_grounding/route_conversion.h"

namespace route_grounding {

namespace la = landmark_anchoring;
namespace ril = ril_interpreter;
using ril_common::OccupancyGrid;
using ril_common::Pose2;

namespace {

constexpr double kDegrees = 180.0 / M_PI;

double wrap(double a) { return std::atan2(std::sin(a), std::cos(a)); }

Eigen::Isometry3d isometry(double x, double y, double yaw) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  t.translation() = Eigen::Vector3d(x, y, 0);
  return t;
}

Pose2D poseOf(const Eigen::Isometry3d& t) {
  const Eigen::Vector3d x = t.linear().col(0);
  return {t.translation().x(), t.translation().y(), std::atan2(x.y(), x.x())};
}

// The left camera's optical frame (REP-103: z forward, x right, y down) on the robot.
Eigen::Isometry3d cameraOnBase(const Eigen::Vector3d& eye) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear().col(0) = -Eigen::Vector3d::UnitY();
  t.linear().col(1) = -Eigen::Vector3d::UnitZ();
  t.linear().col(2) = Eigen::Vector3d::UnitX();
  t.translation() = eye;
  return t;
}

std::string refusal(const ril::SymbolicRoute& route) {
  std::string out = "route refused:";
  for (const ril::Diagnostic& d : route.diagnostics)
    if (d.severity == ril::Severity::kError) out += " " + d.message + ";";
  return out;
}

std::string format(const char* f, double a, double b, double c) {
  char buf[96];
  std::snprintf(buf, sizeof buf, f, a, b, c);
  return buf;
}

std::string node(const Eigen::Vector2i& n) { return "I(" + std::to_string(n.x()) + "," + std::to_string(n.y()) + ")"; }

}  // namespace

Verdict judgeArrival(const Destination& d, const Pose2D& pose, double pitch, double street_width) {
  const Eigen::Vector2d from = d.segment.from.cast<double>() * pitch;
  const Eigen::Vector2d u = (d.segment.to - d.segment.from).cast<double>().normalized();
  const Eigen::Vector2d p(pose.x, pose.y);
  const double along = (p - from).dot(u), lateral = u.x() * (p - from).y() - u.y() * (p - from).x();
  const std::string segment = node(d.segment.from) + "-" + node(d.segment.to);
  if (std::abs(lateral) > street_width / 2)
    return {false, format("%.2f m off the street of ", lateral, 0, 0) + segment};
  if (std::abs(along - d.along) > d.tolerance)
    return {false, format("%.2f m along ", along - d.along, 0, 0) + segment + " from its destination" +
                       format(" (tolerance %.2f m)", d.tolerance, 0, 0)};
  const double heading_error = wrap(pose.yaw - d.heading);
  if (!d.side.empty() && std::abs(heading_error) > M_PI / 4)
    return {false, format("heading %.0f deg off the street's %.0f deg: ", heading_error * kDegrees, d.heading * kDegrees, 0) +
                       d.landmark + " not on the " + d.side};
  return {true, ""};
}

GroundingHarness::GroundingHarness(const ode_humanoid_sim::WorldModel& world, const ril::Interpreter& interpreter,
                                   const la::ModelLibrary& models, HarnessOptions options)
    : world_(world), interpreter_(interpreter), options_(options), perception_(world, models, options.perception) {}

RunOutcome GroundingHarness::run(const GeneratedRoute& route, bool english) const {
  // One stream per route, the same however many routes run before it.
  std::seed_seq seed{uint32_t(route.seed), uint32_t(route.index)};
  std::mt19937 rng(seed);
  return run(english ? route.english : route.ril, route.start, route.destination, rng());
}

// Every box of the world that stands above the ground, in odom: the obstacle grid as the
// OctoMap would give it once it has seen everything (a stand-in too: nothing hidden, no noise).
OccupancyGrid GroundingHarness::obstacleGrid(const Eigen::Isometry3d& odom_from_world) const {
  Eigen::AlignedBox2d extent;
  for (const ode_humanoid_sim::WorldBox& b : world_.staticBoxes())
    for (int c = 0; c < 8; ++c) extent.extend((odom_from_world * b.bounds().corner(Eigen::AlignedBox3d::CornerType(c))).head<2>());
  const double r = options_.grid_resolution, margin = 1.0;
  const Eigen::Vector2d lo = extent.min() - Eigen::Vector2d::Constant(margin);
  const Eigen::Vector2d size = extent.sizes() + Eigen::Vector2d::Constant(2 * margin);
  OccupancyGrid grid(int(std::ceil(size.x() / r)), int(std::ceil(size.y() / r)), r, lo.x(), lo.y());
  for (const ode_humanoid_sim::WorldBox& b : world_.staticBoxes()) {
    if (b.bounds().max().z() <= kGroundTop) continue;
    const Eigen::Isometry3d box_from_odom = b.pose.inverse() * odom_from_world.inverse();
    Eigen::AlignedBox2d cover;
    for (int c = 0; c < 8; ++c) cover.extend((odom_from_world * b.bounds().corner(Eigen::AlignedBox3d::CornerType(c))).head<2>());
    int x0, y0, x1, y1;
    grid.cellOf(cover.min().x(), cover.min().y(), &x0, &y0);
    grid.cellOf(cover.max().x(), cover.max().y(), &x1, &y1);
    for (int iy = std::max(0, y0); iy <= std::min(grid.height - 1, y1); ++iy)
      for (int ix = std::max(0, x0); ix <= std::min(grid.width - 1, x1); ++ix) {
        // A cell is occupied when the box covers any of it (thin walls are not lost).
        const Eigen::Vector3d q = box_from_odom * Eigen::Vector3d(grid.cellCentreX(ix), grid.cellCentreY(iy), 0);
        if (std::abs(q.x()) <= b.size.x() / 2 + r / 2 && std::abs(q.y()) <= b.size.y() / 2 + r / 2)
          grid.at(ix, iy) = OccupancyGrid::kOccupied;
      }
  }
  return grid;
}

// The robot one frame on towards `goal`: `step` m along the straight line, facing along it, and
// once there `step` rad a frame on the spot to the goal's heading (at once if step is 0). True
// once there.
bool GroundingHarness::stepTowards(const ril_common::Pose2& goal, double step, ril_common::Pose2* robot) {
  const double dx = goal.x - robot->x, dy = goal.y - robot->y, d = std::hypot(dx, dy);
  if (step > 0 && d > step) {
    *robot = {robot->x + step * dx / d, robot->y + step * dy / d, std::atan2(dy, dx)};
    return false;
  }
  const double turn = wrap(goal.yaw - robot->yaw);
  if (step > 0 && std::abs(turn) > step) {
    *robot = {goal.x, goal.y, wrap(robot->yaw + std::copysign(step, turn))};
    return false;
  }
  *robot = goal;
  return true;
}

// The sim time the humanoid takes from `from` to `to` (walking, then turning on the spot), at
// least a frame's.
double GroundingHarness::motionTime(const ril_common::Pose2& from, const ril_common::Pose2& to) const {
  const double walk = std::hypot(to.x - from.x, to.y - from.y) / options_.walk_speed;
  return std::max(options_.frame_period, walk + std::abs(wrap(to.yaw - from.yaw)) / options_.turn_speed);
}

// The robot's base on its way from `from` to `goal`, every teleport_sight m: facing the way, then
// turning on the spot to the goal's heading (every teleport_sight rad); neither end.
std::vector<Eigen::Isometry3d> GroundingHarness::wayViews(const ril_common::Pose2& from, const ril_common::Pose2& goal) const {
  std::vector<Eigen::Isometry3d> out;
  const double step = options_.teleport_sight, d = std::hypot(goal.x - from.x, goal.y - from.y);
  const double way = d > step ? std::atan2(goal.y - from.y, goal.x - from.x) : from.yaw;
  for (double s = step; s < d; s += step)
    out.push_back(isometry(from.x + s * (goal.x - from.x) / d, from.y + s * (goal.y - from.y) / d, way));
  const double turn = wrap(goal.yaw - way);
  for (double t = step; t < std::abs(turn); t += step)
    out.push_back(isometry(goal.x, goal.y, way + std::copysign(t, turn)));
  return out;
}

// The planner's first check: a stance for the feet at the goal, clear of every obstacle.
bool GroundingHarness::stanceFree(const OccupancyGrid& grid, const ril_common::Pose2& goal) const {
  const double c = options_.stance_clearance;
  for (double dy = -c; dy <= c + 1e-9; dy += grid.resolution)
    for (double dx = -c; dx <= c + 1e-9; dx += grid.resolution) {
      int ix, iy;
      if (dx * dx + dy * dy <= c * c && grid.cellOf(goal.x + dx, goal.y + dy, &ix, &iy) &&
          OccupancyGrid::isObstacle(grid.at(ix, iy)))
        return false;
    }
  return true;
}

RunOutcome GroundingHarness::run(const std::string& text, const Pose2D& start, const Destination& destination,
                                 uint32_t seed) const {
  RunOutcome out;
  out.end = start;
  const ril::SymbolicRoute route = interpreter_.interpret(text);
  out.executable = route.executable && !route.actions.empty();
  if (!out.executable) {
    out.reason = out.failure = refusal(route);
    return out;
  }
  out.actions = followerRoute(route, interpreter_.lexicon());
  route_follower::RouteFollower follower(out.actions, options_.follower);
  la::AnchorManager anchors(options_.anchoring);
  anchors.setRoute(anchoringRoute(route, interpreter_.lexicon()));
  const Eigen::Isometry3d world_from_odom = isometry(start.x, start.y, start.yaw);
  const Eigen::Isometry3d odom_from_world = world_from_odom.inverse();
  const Eigen::Isometry3d camera_on_base = cameraOnBase(options_.eye);
  const OccupancyGrid grid = obstacleGrid(odom_from_world);
  std::mt19937 rng(seed);
  ril_common::Pose2 robot;  // odom: the start pose is its origin
  std::optional<ril_common::Pose2> walking_to;  // the goal under way (walk_step > 0)
  bool planner_failed = false;
  double time = 0;  // s of sim time
  for (out.frames = 0; time < options_.time_limit && !out.finished; ++out.frames) {
    const Eigen::Isometry3d base = isometry(robot.x, robot.y, robot.yaw);
    la::StereoFrame frame;
    frame.time = time;
    frame.left_in_odom = base * camera_on_base;
    anchors.update(perception_.perceive(world_from_odom * frame.left_in_odom, odom_from_world, rng), frame, &base);

    route_follower::FollowerInput in;
    in.time = frame.time;
    in.robot = robot;
    in.standing = !walking_to;
    in.landmarks = followerLandmarks(anchors);
    in.planner_failed = planner_failed;
    in.planner_reason = "no free stance at the goal";
    in.obstacles = &grid;
    const route_follower::FollowerOutput step = follower.update(in);
    planner_failed = false;
    if (step.goal) {
      out.last_goal = poseOf(world_from_odom * isometry(step.goal->x, step.goal->y, step.goal->yaw));
      if (stanceFree(grid, *step.goal))
        walking_to = step.goal;
      else
        planner_failed = true;
    }
    const ril_common::Pose2 from = robot;
    std::vector<Eigen::Isometry3d> way;  // teleported: anchoring sees the way, the follower only the goal
    if (walking_to && options_.walk_step <= 0 && options_.teleport_sight > 0) way = wayViews(robot, *walking_to);
    if (walking_to && stepTowards(*walking_to, options_.walk_step, &robot)) walking_to.reset();
    const double took = motionTime(from, robot);
    for (size_t k = 0; k < way.size(); ++k) {
      frame.time = time + took * double(k + 1) / double(way.size() + 1);
      frame.left_in_odom = way[k] * camera_on_base;
      anchors.update(perception_.perceive(world_from_odom * frame.left_in_odom, odom_from_world, rng), frame, &way[k]);
    }
    time += took;
    out.finished = step.finished;
    out.follower_success = step.success;
    out.reason = step.reason;
  }
  out.end = poseOf(world_from_odom * isometry(robot.x, robot.y, robot.yaw));
  out.state = follower.state();
  out.log = follower.log();
  out.views = follower.views();
  for (const la::Anchor& a : anchors.anchors()) {
    const Eigen::Vector3d w = world_from_odom * a.position;
    out.anchors.push_back("anchor " + std::to_string(a.id) + " " + a.name + (a.symbol.empty() ? "" : " " + a.symbol) +
                          format(" at (%.2f, %.2f)", w.x(), w.y(), 0) + " " + la::toString(a.state));
  }
  if (!out.finished) {
    out.reason = format("not finished after %.0f s of sim time", options_.time_limit, 0, 0);
    out.failure = out.reason + " (" + out.state + ")";
  } else if (!out.follower_success) {
    out.failure = "follower: " + out.reason;
  } else {
    const Verdict v = judgeArrival(destination, out.end, world_.pitch(), world_.streetWidth());
    out.arrived = v.arrived;
    if (!v.arrived) out.failure = "ended elsewhere: " + v.why;
  }
  return out;
}

}  // namespace route_grounding
