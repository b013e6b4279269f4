#include "route_follower/route_follower_ros.h"

#include <boost/make_shared.hpp>
#include <ril_msgs/PlanFootsteps.h>
#include <std_srvs/Trigger.h>
#include <tf2/utils.h>
#include <xmlrpcpp/XmlRpcException.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "ril_common/ros/msg_conversion.h"
#include "route_follower/msg_conversion.h"

namespace route_follower {

using ril_msgs::FootstepPlannerStatus;

namespace {

// Each option's private parameter, its default the option's own; checked by the core.
FollowerOptions readOptions(ros::NodeHandle& pnh) {
  FollowerOptions o;
  for (auto [name, value] : {std::pair<const char*, double*>{"street_width", &o.street_width}, {"lookahead", &o.lookahead},
                             {"renew_within", &o.renew_within}, {"arrive_xy", &o.arrive_xy},
                             {"arrive_yaw", &o.arrive_yaw}, {"goal_shift", &o.goal_shift},
                             {"block_length", &o.block_length}, {"at_crossroads", &o.at_crossroads},
                             {"across_beyond", &o.across_beyond}, {"fallback_margin", &o.fallback_margin},
                             {"segment_timeout", &o.segment_timeout}, {"walk_limit", &o.walk_limit},
                             {"crossroads_range", &o.crossroads_range}, {"kerb_search", &o.kerb_search},
                             {"kerb_min_length", &o.kerb_min_length}, {"kerb_max_shift", &o.kerb_max_shift},
                             {"kerb_gap_min", &o.kerb_gap_min}, {"kerb_gap_max", &o.kerb_gap_max},
                             {"goal_clearance", &o.goal_clearance}, {"goal_sidestep", &o.goal_sidestep}})
    *value = pnh.param(name, *value);
  o.max_planner_failures = pnh.param("max_planner_failures", o.max_planner_failures);
  o.max_resends = pnh.param("max_resends", o.max_resends);
  checkOptions(o);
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
      frame_data_timeout_(pnh.param("frame_data_timeout", 10.0)),
      pnh_(pnh),
      server_(nh, "follow_route", false) {
  parse_client_ = nh.serviceClient<ril_msgs::ParseRoute>("ril/parse_route");
  // Latched: anchoring, the report and a bag get the route followed whenever they connect.
  route_pub_ = pnh.advertise<ril_msgs::SymbolicRoute>("route", 1, true);
  map_pub_ = pnh.advertise<ril_msgs::TopologicalMap>("topological_map", 1, true);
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
  if (lock_step_) {
    ack_ = ril_common::FrameAcknowledger(nh, pnh, "route_follower/frame_ack");
    frame_sub_ = nh.subscribe("stereo/left/camera_info", 10, &RouteFollowerRos::onCameraInfo, this);
  }
  // Wall time: sim time stands still while the simulation waits for this node, or has died.
  idle_timer_ = nh.createWallTimer(ros::WallDuration(0.1), [this](const ros::WallTimerEvent&) { onIdle(); });
  server_.registerGoalCallback([this] { onGoal(); });
  server_.registerPreemptCallback([this] { onPreempt(); });
  server_.start();
}

void RouteFollowerRos::onGoal() {
  const auto goal = server_.acceptNewGoal();
  if (follower_) stopWalking();
  follower_.reset();
  ril_msgs::ParseRoute parse;
  if (!goal->route_text.empty()) {
    if (!interpret(goal->route_text, ros::Duration(route_timeout_), &parse)) {
      ril_msgs::FollowRouteResult result;
      result.reason = "the interpreter did not answer on " + parse_client_.getService();
      ROS_WARN("%s", result.reason.c_str());
      server_.setAborted(result, result.reason);
      return;
    }
    publishRoute(parse.response.route, &parse.response.map);
    start(parse.response.route, goal->resume);
    return;
  }
  // An interpreted route: its topological map too if an interpreter is there to draw it.
  const bool mapped = !goal->route.text.empty() && interpret(goal->route.text, ros::Duration(0), &parse);
  publishRoute(goal->route, mapped ? &parse.response.map : nullptr);
  start(goal->route, goal->resume);
}

bool RouteFollowerRos::interpret(const std::string& text, const ros::Duration& wait, ril_msgs::ParseRoute* call) {
  if (wait.isZero() ? !parse_client_.exists() : !parse_client_.waitForExistence(wait)) return false;
  call->request.text = text;
  return parse_client_.call(*call);
}

void RouteFollowerRos::publishRoute(const ril_msgs::SymbolicRoute& route, const ril_msgs::TopologicalMap* map) {
  // Anchoring reads the route it anchors for from here (its ~route_topic and ~map_topic).
  route_pub_.publish(route);
  if (map) map_pub_.publish(*map);
}

void RouteFollowerRos::onPreempt() {
  stopWalking();
  follower_.reset();
  forgetProgress();
  server_.setPreempted(ril_msgs::FollowRouteResult(), "preempted");
}

void RouteFollowerRos::start(const ril_msgs::SymbolicRoute& route, bool resume) {
  route_ = route;
  if (!route.executable || route.actions.empty()) {
    ril_msgs::FollowRouteResult result;
    result.success = false;
    result.reason = "route refused: ";
    for (const ril_msgs::Diagnostic& d : route.diagnostics)
      if (d.severity == ril_msgs::Diagnostic::ERROR) result.reason += d.message + "; ";
    result.diagnostics = route.diagnostics;
    ROS_WARN_THROTTLE(1.0, "%s", result.reason.c_str());  // each in its result; a burst of goals logged once
    server_.setAborted(result, result.reason);
    return;
  }
  for (const ril_msgs::Diagnostic& d : route.diagnostics)
    ROS_WARN("route line %u: %s", d.line, d.message.c_str());
  follower_.emplace(routeFromMsg(route), options_);
  started_ = ros::Time::now();
  walked_ = 0;
  planner_failed_ = false;
  saved_progress_.clear();
  if (resume) resumeProgress();
  ROS_INFO("following a route of %d segments", follower_->segmentCount());
  onFrameData();  // the frame lock-step held for the route
}

// ~progress: what the follower had learnt, kept on the parameter server after every frame,
// where it outlives this node: a respawned follower given the same route with `resume` goes on
// from there (with the route's start time and the distance walked).
void RouteFollowerRos::saveProgress() {
  std::string progress = follower_->saveProgress();
  if (progress == saved_progress_) return;
  XmlRpc::XmlRpcValue value;
  value["follower"] = progress;
  value["started"] = started_.toSec();
  value["walked"] = walked_;
  pnh_.setParam("progress", value);
  saved_progress_ = std::move(progress);
}

void RouteFollowerRos::resumeProgress() {
  XmlRpc::XmlRpcValue value;
  if (!pnh_.getParam("progress", value)) {
    ROS_WARN("asked to resume the route, but %s holds no progress: starting it afresh", pnh_.resolveName("progress").c_str());
    return;
  }
  std::string why;
  try {
    if (value.getType() != XmlRpc::XmlRpcValue::TypeStruct || !value.hasMember("follower") || !value.hasMember("started") ||
        !value.hasMember("walked"))
      throw std::invalid_argument("not a struct of follower, started and walked");
    follower_->resume(static_cast<std::string>(value["follower"]));
    started_ = ros::Time(static_cast<double>(value["started"]));
    walked_ = static_cast<double>(value["walked"]);
    ROS_INFO("resumed the route at segment %d (%s)", follower_->segment(), follower_->state().c_str());
    return;
  } catch (const std::invalid_argument& e) {
    why = e.what();
  } catch (const XmlRpc::XmlRpcException& e) {  // a member of the wrong type
    why = e.getMessage();
  }
  ROS_WARN("cannot resume the route from %s (%s): starting it afresh", pnh_.resolveName("progress").c_str(), why.c_str());
}

void RouteFollowerRos::forgetProgress() {
  pnh_.deleteParam("progress");  // false when there is none: nothing to forget
  saved_progress_.clear();
}

void RouteFollowerRos::onOdometry(const nav_msgs::Odometry::ConstPtr& msg) {
  if (!ril_common::isValidPose(msg->pose.pose)) {
    ROS_WARN_THROTTLE(5.0, "%s ignored: its pose is not finite, or its orientation no quaternion", odom_sub_.getTopic().c_str());
    return;
  }
  last_odom_came_ = ros::WallTime::now();
  const nav_msgs::Odometry* last = odom_.latest();
  const double step = last ? std::hypot(msg->pose.pose.position.x - last->pose.pose.position.x,
                                        msg->pose.pose.position.y - last->pose.pose.position.y)
                           : 0.0;
  if (!odom_.add(msg->header.stamp, *msg, ros::Time::now())) {
    warnStale(odom_sub_.getTopic(), msg->header.stamp, *odom_.latestStamp());
    return;
  }
  if (follower_) walked_ += step;
  onFrameData();
}

void RouteFollowerRos::onWalkingStatus(const ril_msgs::WalkingStatus::ConstPtr& msg) {
  if (!walking_.add(msg->header.stamp, *msg, ros::Time::now())) {
    warnStale(walking_sub_.getTopic(), msg->header.stamp, *walking_.latestStamp());
    return;
  }
  onFrameData();
}

void RouteFollowerRos::warnStale(const std::string& topic, const ros::Time& stamp, const ros::Time& newest) {
  ROS_WARN_THROTTLE(5.0, "%s at %.3f s ignored: older than the newest (%.3f s) while the clock has not gone back",
                    topic.c_str(), stamp.toSec(), newest.toSec());
}

void RouteFollowerRos::onPlannerStatus(const ril_msgs::FootstepPlannerStatus::ConstPtr& msg) {
  // Re-plans the planner made by itself (the map changed) and could not solve.
  if (msg->trigger == "map" && msg->status != FootstepPlannerStatus::SOLVED) {
    planner_failed_ = true;
    planner_reason_ = msg->reason;
  }
  // A replay: what the planner answered the live follower's goals, by the goal's stamp.
  if (replay_ && msg->trigger == "service") {
    recorded_answers_[msg->goal.header.stamp] = *msg;
    while (recorded_answers_.size() > 100) recorded_answers_.erase(recorded_answers_.begin());
  }
}

// A replay: the live plan call's outcome for the goal sent at `stamp`, as sendGoal had it live.
void RouteFollowerRos::takeRecordedAnswer(const ros::Time& stamp) {
  const auto it = recorded_answers_.find(stamp);
  if (it == recorded_answers_.end()) return;
  takeAnswer(it->second);
}

void RouteFollowerRos::takeAnswer(const ril_msgs::FootstepPlannerStatus& status) {
  if (status.status == FootstepPlannerStatus::NO_MAP) {
    planner_not_ready_ = true;  // e.g. the soles not on tf yet, right after start-up
  } else if (status.status != FootstepPlannerStatus::SOLVED) {
    planner_failed_ = true;
    planner_reason_ = status.reason;
  }
}

void RouteFollowerRos::onGrid(const nav_msgs::OccupancyGrid::ConstPtr& msg, StampedHistory<ril_common::OccupancyGrid>* history,
                              const char* topic) {
  try {
    if (!history->add(msg->header.stamp, ril_common::gridFromMsg(*msg), ros::Time::now())) {
      warnStale(topic, msg->header.stamp, *history->latestStamp());
      return;
    }
  } catch (const std::invalid_argument& e) {
    ROS_WARN_THROTTLE(5.0, "%s ignored: %s", topic, e.what());
    return;
  }
  onFrameData();
}

void RouteFollowerRos::onAnchors(const ril_msgs::Anchors::ConstPtr& msg) {
  // Anchors of a frame already acted on (late, or from a second publisher) would take the place
  // of the next frame's own. Time gone back (a simulation reset, a bag looped) starts anew.
  if (ros::Time::now() < acknowledged_) acknowledged_ = ros::Time();
  if (!acknowledged_.isZero() && msg->header.stamp <= acknowledged_) {
    ROS_WARN_THROTTLE(5.0, "anchors at %.3f s ignored: the frame at %.3f s was acted on already",
                      msg->header.stamp.toSec(), acknowledged_.toSec());
    return;
  }
  const auto bad = [](const ril_msgs::Anchor& a) {
    return !std::isfinite(a.position[0]) || !std::isfinite(a.position[1]) || !std::isfinite(a.position[2]) ||
           !std::isfinite(a.confidence);
  };
  if (std::any_of(msg->anchors.begin(), msg->anchors.end(), bad)) {
    ROS_WARN_THROTTLE(5.0, "anchors at %.3f s: those not finite ignored", msg->header.stamp.toSec());
    auto kept = boost::make_shared<ril_msgs::Anchors>(*msg);
    kept->anchors.erase(std::remove_if(kept->anchors.begin(), kept->anchors.end(), bad), kept->anchors.end());
    frame_anchors_ = kept;
  } else {
    frame_anchors_ = msg;
  }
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
  const bool map_gone = grid_sub_.getNumPublishers() == 0 || markings_sub_.getNumPublishers() == 0;
  if (wait_for_map_ && !(has(grids_) && has(markings_)) && !(lock_step_ && (map_gone || overdue(stamp)))) return;
  if (lock_step_ && !(has(odom_) && has(walking_))) return;
  if (lock_step_ && !following) return;
  const ril_msgs::Anchors::ConstPtr anchors = frame_anchors_;
  frame_anchors_.reset();
  if (following) step(stamp, landmarksFromMsg(*anchors), anchors->anchors);
  ack_.acknowledge(stamp);
  acknowledged_ = std::max(acknowledged_, stamp);
}

void RouteFollowerRos::onCameraInfo(const sensor_msgs::CameraInfo::ConstPtr& msg) {
  if (msg->header.stamp <= last_frame_) return;
  last_frame_ = msg->header.stamp;
  last_frame_came_ = ros::WallTime::now();
}

// The simulator gone while a route is followed (no odometry for a second of wall time, and
// nothing that publishes it answers: PublisherWatch): the route ends there, with the robot's
// last known pose. A recorded run's bag that ends is no loss.
bool RouteFollowerRos::simulatorLost() {
  if (replay_ || !follower_ || !server_.isActive()) return false;
  const bool silent = (ros::WallTime::now() - last_odom_came_).toSec() >= 1.0;
  if (!odom_watch_.gone(odom_sub_.getTopic(), silent)) return false;
  ROS_ERROR("the simulator is lost: nothing that publishes %s answers", odom_sub_.getTopic().c_str());
  end(false, "simulator lost: nothing that publishes " + odom_sub_.getTopic() + " answers");
  return true;
}

bool RouteFollowerRos::overdue(const ros::Time& stamp) const {
  return stamp == last_frame_ && (ros::WallTime::now() - last_frame_came_).toSec() > frame_data_timeout_;
}

// The simulation holds until this node acknowledges the frame: without anchoring's anchors
// (anchoring has gone, or came back after the frame) the frame is acted on without landmarks.
void RouteFollowerRos::onIdle() {
  if (simulatorLost()) return;
  if (!lock_step_ || last_frame_ <= acknowledged_) return;
  if (!frame_anchors_ || frame_anchors_->header.stamp < last_frame_) {
    const bool gone = anchors_sub_.getNumPublishers() == 0;
    if (!gone && !overdue(last_frame_)) return;
    ROS_WARN_THROTTLE(10.0, "no anchors for the frame at %.3f s (%s): acted on without landmarks", last_frame_.toSec(),
                      gone ? "anchoring has gone" : "none came within ~frame_data_timeout");
    auto none = boost::make_shared<ril_msgs::Anchors>();
    none->header.stamp = last_frame_;
    frame_anchors_ = none;
  }
  onFrameData();
}

void RouteFollowerRos::step(const ros::Time& stamp, const std::vector<SeenLandmark>& landmarks,
                            const std::vector<ril_msgs::Anchor>& anchors) {
  // The robot as it was at the frame (the simulator publishes its state at each frame's stamp).
  const nav_msgs::Odometry* odom = odom_.at(stamp);
  const ril_msgs::WalkingStatus* walking = walking_.at(stamp);
  if (!odom) {
    ROS_WARN_THROTTLE(5.0, "no odometry at the frame of %.3f s (the oldest kept is %.3f s): frame skipped", stamp.toSec(),
                      odom_.oldestStamp() ? odom_.oldestStamp()->toSec() : 0.0);
    return;
  }
  if (replayed_goal_) takeRecordedAnswer(*replayed_goal_);
  replayed_goal_.reset();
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
  // A controller not ready yet (its state estimator calibrating) is as a planner that cannot
  // plan yet: the goal again, not a walk that fell short (also in a replay, from the bag).
  in.planner_not_ready = planner_not_ready_ || (walking && !walking->ready);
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
  else
    saveProgress();
}

bool RouteFollowerRos::sendGoal(const ril_common::Pose2& goal, const ros::Time& stamp) {
  ril_msgs::PlanFootsteps call;
  call.request.goal.header.stamp = stamp;
  call.request.goal.header.frame_id = frame_;
  call.request.goal.pose = ril_common::poseToMsg(goal);
  call.request.execute = true;
  goal_sent_ = stamp;
  if (replay_) {  // a recorded run: the bag's walk is what came of it, the bag's answer what the planner said
    replayed_goal_ = stamp;
    return true;
  }
  if (!plan_client_.call(call)) {
    planner_failed_ = true;
    planner_reason_ = "service " + plan_client_.getService() + " is not available";
    return false;
  }
  // The plan is with the controller from now: free-running, sim time went on while it was
  // made, and the statuses of that time, standing, knew nothing of it (lock-stepped, the same).
  goal_sent_ = std::max(goal_sent_, ros::Time::now());
  takeAnswer(call.response.status);
  if (call.response.status.status == FootstepPlannerStatus::SOLVED) return true;
  if (call.response.status.status != FootstepPlannerStatus::NO_MAP)
    ROS_WARN("goal (%.2f, %.2f, %.2f) not planned: %s", goal.x, goal.y, goal.yaw, planner_reason_.c_str());
  return false;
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
  forgetProgress();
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

}  // namespace route_follower
