#include "footstep_planner/route_follower_ros.h"

#include "footstep_planner/footstep_planner_ros.h"

#include <ril_msgs/PlanFootsteps.h>
#include <std_msgs/String.h>
#include <std_srvs/Trigger.h>
#include <tf2/utils.h>

#include <cmath>
#include <stdexcept>

namespace footstep_planner {

using ril_msgs::FootstepPlannerStatus;

std::vector<RouteAction> routeFromMsg(const ril_msgs::SymbolicRoute& route) {
  std::vector<RouteAction> out;
  for (const ril_msgs::SymbolicAction& a : route.actions) {
    RouteAction action;
    action.segment = int(a.segment);
    action.primitive = a.action;
    action.command = a.command;
    action.script = a.script;
    for (const ril_msgs::SpatialRelation& r : a.relations) {
      RouteRelation relation;
      relation.relation = r.relation;
      relation.region = r.region;
      relation.count = int(r.count);
      for (const std::string& id : r.landmark_ids)
        for (const ril_msgs::LandmarkRef& l : a.landmarks)
          if (l.id == id) relation.landmarks.push_back({l.id, l.name, bool(l.definite)});
      action.relations.push_back(relation);
    }
    out.push_back(action);
  }
  return out;
}

std::vector<SeenLandmark> landmarksFromMsg(const ril_msgs::Anchors& anchors) {
  std::vector<SeenLandmark> out;
  for (const ril_msgs::Anchor& a : anchors.anchors)
    out.push_back({a.id, a.symbol, a.name, bool(a.definite), a.position[0], a.position[1], a.confidence});
  return out;
}

namespace {

FollowerOptions readOptions(ros::NodeHandle& pnh) {
  FollowerOptions o;
  const auto positive = [&](const char* name, double* value) {
    *value = pnh.param(name, *value);
    if (!(*value > 0)) throw std::runtime_error(std::string("~") + name + " must be > 0");
  };
  positive("street_width", &o.street_width);
  positive("lookahead", &o.lookahead);
  positive("renew_within", &o.renew_within);
  positive("arrive_xy", &o.arrive_xy);
  positive("arrive_yaw", &o.arrive_yaw);
  positive("goal_shift", &o.goal_shift);
  positive("block_length", &o.block_length);
  positive("at_crossroads", &o.at_crossroads);
  positive("across_beyond", &o.across_beyond);
  positive("fallback_margin", &o.fallback_margin);
  positive("segment_timeout", &o.segment_timeout);
  positive("walk_limit", &o.walk_limit);
  positive("crossroads_range", &o.crossroads_range);
  positive("kerb_search", &o.kerb_search);
  positive("kerb_min_length", &o.kerb_min_length);
  positive("kerb_max_shift", &o.kerb_max_shift);
  positive("kerb_gap_min", &o.kerb_gap_min);
  positive("kerb_gap_max", &o.kerb_gap_max);
  if (o.kerb_gap_max < o.kerb_gap_min) throw std::runtime_error("~kerb_gap_max must be >= ~kerb_gap_min");
  positive("goal_clearance", &o.goal_clearance);
  positive("goal_sidestep", &o.goal_sidestep);
  o.max_planner_failures = pnh.param("max_planner_failures", o.max_planner_failures);
  if (o.max_planner_failures < 1) throw std::runtime_error("~max_planner_failures must be >= 1");
  o.max_resends = pnh.param("max_resends", o.max_resends);
  if (o.max_resends < 0) throw std::runtime_error("~max_resends must be >= 0");
  return o;
}

}  // namespace

RouteFollowerRos::RouteFollowerRos(ros::NodeHandle nh, ros::NodeHandle pnh)
    : options_(readOptions(pnh)),
      frame_(pnh.param<std::string>("frame_id", "odom")),
      route_timeout_(pnh.param("route_timeout", 10.0)),
      lock_step_(pnh.param("lock_step", false)),
      wait_for_map_(pnh.param("wait_for_map", false)),
      replay_(pnh.param("replay", false)),
      server_(nh, "follow_route", false) {
  // Latched: the interpreter gets the route even if it subscribes after the goal came.
  route_pub_ = nh.advertise<std_msgs::String>("ril/route", 1, true);
  route_sub_ = nh.subscribe("ril/symbolic_route", 1, &RouteFollowerRos::onRoute, this);
  anchors_sub_ = nh.subscribe("anchoring/anchors", 10, &RouteFollowerRos::onAnchors, this);
  odom_sub_ = nh.subscribe("odom", 10, &RouteFollowerRos::onOdometry, this);
  walking_sub_ = nh.subscribe("walking_status", 10, &RouteFollowerRos::onWalkingStatus, this);
  planner_sub_ = nh.subscribe("footstep_planner/status", 10, &RouteFollowerRos::onPlannerStatus, this);
  grid_sub_ = nh.subscribe<nav_msgs::OccupancyGrid>(
      "obstacle_grid", 1, [this](const nav_msgs::OccupancyGrid::ConstPtr& m) { onGrid(m, &grids_, "obstacle_grid"); });
  markings_sub_ = nh.subscribe<nav_msgs::OccupancyGrid>(
      "ground_markings", 1, [this](const nav_msgs::OccupancyGrid::ConstPtr& m) { onGrid(m, &markings_, "ground_markings"); });
  plan_client_ = nh.serviceClient<ril_msgs::PlanFootsteps>("footstep_planner/plan_footsteps");
  stop_client_ = nh.serviceClient<std_srvs::Trigger>("stop_walking");
  if (lock_step_) ack_ = ode_humanoid_sim::FrameAcknowledger(nh, pnh, "route_follower/frame_ack");
  interpreter_timer_ = nh.createWallTimer(ros::WallDuration(0.2), &RouteFollowerRos::checkInterpreter, this);
  server_.registerGoalCallback([this] { onGoal(); });
  server_.registerPreemptCallback([this] { onPreempt(); });
  server_.start();
}

void RouteFollowerRos::onGoal() {
  const auto goal = server_.acceptNewGoal();
  if (follower_) stopWalking();
  follower_.reset();
  pending_text_.clear();
  if (!goal->route_text.empty()) {
    pending_text_ = goal->route_text;
    pending_since_ = ros::WallTime::now();
    std_msgs::String text;
    text.data = goal->route_text;
    route_pub_.publish(text);
  } else {
    if (!goal->route.text.empty()) {  // so that anchoring reads it too
      std_msgs::String text;
      text.data = goal->route.text;
      route_pub_.publish(text);
    }
    start(goal->route);
  }
}

void RouteFollowerRos::onPreempt() {
  stopWalking();
  follower_.reset();
  pending_text_.clear();
  server_.setPreempted(ril_msgs::FollowRouteResult(), "preempted");
}

void RouteFollowerRos::onRoute(const ril_msgs::SymbolicRoute::ConstPtr& msg) {
  if (pending_text_.empty() || msg->text != pending_text_) return;
  pending_text_.clear();
  start(*msg);
}

void RouteFollowerRos::start(const ril_msgs::SymbolicRoute& route) {
  route_ = route;
  if (!route.executable || route.actions.empty()) {
    ril_msgs::FollowRouteResult result;
    result.success = false;
    result.reason = "route refused: ";
    for (const ril_msgs::Diagnostic& d : route.diagnostics)
      if (d.severity == ril_msgs::Diagnostic::ERROR) result.reason += d.message + "; ";
    result.diagnostics = route.diagnostics;
    ROS_WARN("%s", result.reason.c_str());
    server_.setAborted(result, result.reason);
    return;
  }
  for (const ril_msgs::Diagnostic& d : route.diagnostics)
    ROS_WARN("route line %u: %s", d.line, d.message.c_str());
  follower_.emplace(routeFromMsg(route), options_);
  started_ = ros::Time::now();
  walked_ = 0;
  planner_failed_ = false;
  ROS_INFO("following a route of %d segments", follower_->segmentCount());
  onFrameData();  // the frame lock-step held for the route
}

void RouteFollowerRos::onOdometry(const nav_msgs::Odometry::ConstPtr& msg) {
  const nav_msgs::Odometry* last = odom_.latest();
  if (last && follower_)
    walked_ += std::hypot(msg->pose.pose.position.x - last->pose.pose.position.x,
                          msg->pose.pose.position.y - last->pose.pose.position.y);
  odom_.add(msg->header.stamp, *msg);
  onFrameData();
}

void RouteFollowerRos::onWalkingStatus(const ril_msgs::WalkingStatus::ConstPtr& msg) {
  walking_.add(msg->header.stamp, *msg);
  onFrameData();
}

void RouteFollowerRos::onPlannerStatus(const ril_msgs::FootstepPlannerStatus::ConstPtr& msg) {
  // Re-plans the planner made by itself (the map changed) and could not solve.
  if (msg->trigger == "map" && msg->status != FootstepPlannerStatus::SOLVED) {
    planner_failed_ = true;
    planner_reason_ = msg->reason;
  }
}

void RouteFollowerRos::onGrid(const nav_msgs::OccupancyGrid::ConstPtr& msg, StampedHistory<OccupancyGrid>* history,
                              const char* topic) {
  try {
    history->add(msg->header.stamp, gridFromMsg(*msg));
  } catch (const std::invalid_argument& e) {
    ROS_WARN_THROTTLE(5.0, "%s ignored: %s", topic, e.what());
    return;
  }
  onFrameData();
}

void RouteFollowerRos::onAnchors(const ril_msgs::Anchors::ConstPtr& msg) {
  frame_anchors_ = msg;
  onFrameData();
}

// A frame is acted on when its anchors are in (with ~wait_for_map, its obstacle grid and ground
// markings too; in lock-step, the odometry and walking status of its stamp, which the simulator
// sends just before the frame). In lock-step the simulation waits for that, and also while no
// route is under way (none given yet, or its text still at the interpreter), so that a run
// starts at the same sim time and sees the same frames however long start-up took.
void RouteFollowerRos::onFrameData() {
  if (!frame_anchors_) return;
  const ros::Time stamp = frame_anchors_->header.stamp;
  const bool following = follower_ && server_.isActive();
  const auto has = [&](const auto& h) { return h.latestStamp() && *h.latestStamp() >= stamp; };
  if (wait_for_map_ && !(has(grids_) && has(markings_))) return;
  if (lock_step_ && !(has(odom_) && has(walking_))) return;
  if (lock_step_ && !following) return;
  const ril_msgs::Anchors::ConstPtr anchors = frame_anchors_;
  frame_anchors_.reset();
  if (following) step(stamp, landmarksFromMsg(*anchors), anchors->anchors);
  ack_.acknowledge(stamp);
}

void RouteFollowerRos::checkInterpreter(const ros::WallTimerEvent&) {
  if (pending_text_.empty() || (ros::WallTime::now() - pending_since_).toSec() <= route_timeout_) return;
  pending_text_.clear();
  ril_msgs::FollowRouteResult result;
  result.reason = "the interpreter did not answer on ril/symbolic_route";
  server_.setAborted(result, result.reason);
}

void RouteFollowerRos::step(const ros::Time& stamp, const std::vector<SeenLandmark>& landmarks,
                            const std::vector<ril_msgs::Anchor>& anchors) {
  // The robot as it was at the frame (the simulator publishes its state at each frame's stamp).
  const nav_msgs::Odometry* odom = odom_.at(stamp);
  const ril_msgs::WalkingStatus* walking = walking_.at(stamp);
  if (!odom) return;
  FollowerInput in;
  in.time = stamp.toSec();
  const auto& p = odom->pose.pose;
  in.robot = {p.position.x, p.position.y, tf2::getYaw(p.orientation)};
  // A status older than the last goal may not know of its plan yet.
  in.standing = walking && walking->state == ril_msgs::WalkingStatus::STANDING && walking->header.stamp >= goal_sent_;
  in.fallen = walking && walking->state == ril_msgs::WalkingStatus::FALLEN;
  in.landmarks = landmarks;
  in.obstacles = grids_.at(stamp);
  in.markings = markings_.at(stamp);
  in.planner_failed = planner_failed_;
  in.planner_not_ready = planner_not_ready_;
  in.planner_reason = planner_reason_;
  planner_failed_ = planner_not_ready_ = false;
  const FollowerOutput out = follower_->update(in);
  if (out.goal) sendGoal(*out.goal, stamp);

  ril_msgs::FollowRouteFeedback feedback;
  feedback.segment = follower_->segment();
  feedback.segment_count = follower_->segmentCount();
  feedback.action = follower_->actionScript();
  feedback.state = follower_->state();
  feedback.progress = follower_->progress();
  feedback.distance_walked = walked_;
  for (const ril_msgs::Anchor& a : anchors)
    if (!a.symbol.empty()) feedback.anchors.push_back(a);
  for (const ViewOutcome& v : follower_->views()) feedback.views.push_back(v.text());
  server_.publishFeedback(feedback);
  if (out.finished)
    end(out.success, out.reason + (in.fallen && !walking->fall_reason.empty() ? " (" + walking->fall_reason + ")" : ""));
}

bool RouteFollowerRos::sendGoal(const Pose2& goal, const ros::Time& stamp) {
  ril_msgs::PlanFootsteps call;
  call.request.goal.header.stamp = stamp;
  call.request.goal.header.frame_id = frame_;
  call.request.goal.pose = poseToMsg(goal);
  call.request.execute = true;
  goal_sent_ = stamp;
  if (replay_) return true;  // a recorded run: the bag's walk is what came of it
  if (!plan_client_.call(call)) {
    planner_failed_ = true;
    planner_reason_ = "service " + plan_client_.getService() + " is not available";
    return false;
  }
  if (call.response.status.status == FootstepPlannerStatus::NO_MAP) {
    planner_not_ready_ = true;  // e.g. the soles not on tf yet, right after start-up
    return false;
  }
  if (call.response.status.status != FootstepPlannerStatus::SOLVED) {
    planner_failed_ = true;
    planner_reason_ = call.response.status.reason;
    ROS_WARN("goal (%.2f, %.2f, %.2f) not planned: %s", goal.x, goal.y, goal.yaw, planner_reason_.c_str());
    return false;
  }
  return true;
}

void RouteFollowerRos::end(bool success, const std::string& reason) {
  if (!success) stopWalking();
  ril_msgs::FollowRouteResult result;
  result.success = success;
  result.reason = reason;
  if (const nav_msgs::Odometry* odom = odom_.latest()) {
    result.final_pose.header = odom->header;
    result.final_pose.pose = odom->pose.pose;
  }
  result.segments_done = follower_->segmentsDone();
  result.distance_walked = walked_;
  result.sim_time = (ros::Time::now() - started_).toSec();
  result.diagnostics = route_.diagnostics;
  result.log = follower_->log();
  for (const ViewOutcome& v : follower_->views()) result.log.push_back("view: " + v.text());
  ROS_INFO("route %s: %s", success ? "done" : "failed", reason.c_str());
  if (success)
    server_.setSucceeded(result, reason);
  else
    server_.setAborted(result, reason);
  follower_.reset();
}

void RouteFollowerRos::stopWalking() {
  if (replay_) return;
  std_srvs::Trigger stop;
  if (!stop_client_.call(stop)) ROS_WARN("could not stop the walk: %s is not available", stop_client_.getService().c_str());
}

}  // namespace footstep_planner
