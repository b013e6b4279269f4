#include "footstep_planner/footstep_planner_ros.h"

#include <ril_msgs/ExecutePlan.h>
#include <ros/package.h>
#include <tf2/utils.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <stdexcept>

#include "footstep_planner/planning_map.h"
#include "ril_common/ros/msg_conversion.h"
#include "ril_common/ros/params.h"

namespace footstep_planner {

using Status = ril_msgs::FootstepPlannerStatus;
using ril_common::gridFromMsg;
using ril_common::pathToMsg;
using ril_common::planToMsg;
using ril_common::poseFromMsg;
using ril_common::nonNegativeParam;
using ril_common::positiveParam;

uint8_t statusCode(PlanStatus status) {
  switch (status) {
    case PlanStatus::kSolved: return Status::SOLVED;
    case PlanStatus::kApproximate: return Status::APPROXIMATE;
    case PlanStatus::kInfeasibleStart: return Status::INFEASIBLE_START;
    case PlanStatus::kInfeasibleGoal: return Status::INFEASIBLE_GOAL;
    case PlanStatus::kTimeout: return Status::TIMEOUT;
  }
  return Status::TIMEOUT;
}

namespace {

FootstepPlannerOptions readOptions(ros::NodeHandle& pnh) {
  const std::string share = ros::package::getPath("footstep_planner");
  FootstepPlannerOptions options =
      loadFootstepPlannerOptions(pnh.param<std::string>("footsteps", share + "/config/footsteps_humanoid.yaml"));
  // A bound by expansions instead of time gives the same plan on any machine (lock-step).
  options.max_expansions = nonNegativeParam(pnh, "max_expansions", static_cast<int>(options.max_expansions));
  const double budget = nonNegativeParam(pnh, "time_budget", options.allocated_time);  // 0: no wall-clock limit
  if (budget == 0 && options.max_expansions == 0)
    throw std::runtime_error("~time_budget 0 (no wall-clock limit) needs ~max_expansions > 0 to bound the search");
  // No wall-clock limit: the stand-ins' nested plans and the expansion retry have none either.
  options.allocated_time = budget > 0 ? budget : std::numeric_limits<double>::infinity();
  return options;
}

}  // namespace

FootstepPlannerRos::FootstepPlannerRos(ros::NodeHandle nh, ros::NodeHandle pnh)
    : frame_(pnh.param<std::string>("frame_id", "odom")),
      goal_tolerance_xy_(nonNegativeParam(pnh, "goal_tolerance_xy", 0.05)),
      goal_tolerance_yaw_(nonNegativeParam(pnh, "goal_tolerance_yaw", 0.1)),
      failure_dir_(pnh.param<std::string>("failure_dir", "")),
      execute_approximate_(pnh.param("execute_approximate", false)),
      lock_step_(pnh.param("lock_step", false)),
      wait_for_map_(pnh.param("wait_for_map", false)),
      planner_(readOptions(pnh)),
      feet_(planner_.options()),
      canvas_(nonNegativeParam(pnh, "map_margin", 1.5), positiveParam(pnh, "map_resolution", 0.02),
              nonNegativeParam(pnh, "foot_clearance", 0.08)),
      tf_listener_(tf_buffer_) {
  // By default two steps (the walking controller's ZMP preview looks ahead over them: changing
  // them under way upsets its balance), more if a plan's time budget may take longer
  // (not in lock-step, where the simulation waits for the plan); without a time budget, the
  // steps a plan may take cannot be known: they must be given.
  const auto& o = planner_.options();
  int lead = 2;
  if (!lock_step_ && std::isfinite(o.allocated_time))
    lead = std::max(2, 1 + int(std::ceil(o.allocated_time / o.step_duration)));
  else if (!lock_step_ && !pnh.hasParam("replan_lead"))
    throw std::runtime_error("~time_budget 0 (no wall-clock limit) outside lock-step needs ~replan_lead: the steps "
                             "the robot may walk on while a plan is made");
  replan_lead_ = nonNegativeParam(pnh, "replan_lead", lead);
  plan_pub_ = pnh.advertise<ril_msgs::FootstepPlan>("plan", 1, true);
  path_pub_ = pnh.advertise<nav_msgs::Path>("body_path", 1, true);
  status_pub_ = pnh.advertise<Status>("status", 10, true);
  execute_client_ = nh.serviceClient<ril_msgs::ExecutePlan>("execute_plan");
  goal_sub_ = nh.subscribe("goal", 10, &FootstepPlannerRos::onGoal, this);
  // The grid's queue of one: a map that changes faster than it can be used is taken at its
  // newest. Their own callback queue, served from the node's, so that a plan asked for at a
  // frame can wait for that frame's grid (~wait_for_map) and walking state (lock-step): every
  // lock-stepped run plans on the same grids from the same stances, however loaded the machine.
  ros::NodeHandle frame_nh(nh);
  frame_nh.setCallbackQueue(&frame_queue_);
  grid_sub_ = frame_nh.subscribe("obstacle_grid", 1, &FootstepPlannerRos::onGrid, this);
  status_sub_ = frame_nh.subscribe("walking_status", 10, &FootstepPlannerRos::onWalkingStatus, this);
  executed_sub_ = frame_nh.subscribe("executed_steps", 100, &FootstepPlannerRos::onExecutedStep, this);
  frame_timer_ = nh.createWallTimer(ros::WallDuration(0.001), [this](const ros::WallTimerEvent&) { frame_queue_.callAvailable(); });
  plan_srv_ = pnh.advertiseService("plan_footsteps", &FootstepPlannerRos::onPlanService, this);
  if (lock_step_) {
    ack_ = ril_common::FrameAcknowledger(nh, pnh, "footstep_planner/frame_ack");
    frame_sub_ = nh.subscribe("stereo/left/camera_info", 10, &FootstepPlannerRos::onFrame, this);
  }
}

std::optional<ril_common::Pose2> FootstepPlannerRos::goalInFrame(const geometry_msgs::PoseStamped& goal, std::string* why) {
  if (!ril_common::isValidPose(goal.pose)) {
    *why = "its pose is not finite, or its orientation no quaternion";
    return std::nullopt;
  }
  if (goal.header.frame_id.empty() || goal.header.frame_id == frame_) return poseFromMsg(goal.pose);
  try {
    geometry_msgs::PoseStamped out;
    tf_buffer_.transform(goal, out, frame_, ros::Duration(0.0));
    return poseFromMsg(out.pose);
  } catch (const tf2::TransformException& e) {
    *why = "goal in frame '" + goal.header.frame_id + "': " + e.what();
    return std::nullopt;
  }
}

void FootstepPlannerRos::onGoal(const geometry_msgs::PoseStamped::ConstPtr& msg) {
  std::string why;
  const std::optional<ril_common::Pose2> goal = goalInFrame(*msg, &why);
  if (!goal) {
    ROS_WARN_THROTTLE(5.0, "goal ignored: %s", why.c_str());
    return;
  }
  if (goal_ && execution_.walking() && std::hypot(goal->x - goal_->x, goal->y - goal_->y) <= goal_tolerance_xy_ &&
      std::abs(ril_common::wrapAngle(goal->yaw - goal_->yaw)) <= goal_tolerance_yaw_)
    return;  // the goal it walks to already
  goal_ = goal;
  goal_msg_ = *msg;
  replans_ = 0;
  status_pub_.publish(statusMsg(plan("goal", true), "goal"));
}

bool FootstepPlannerRos::onPlanService(ril_msgs::PlanFootsteps::Request& req, ril_msgs::PlanFootsteps::Response& res) {
  std::string why;
  const std::optional<ril_common::Pose2> goal = goalInFrame(req.goal, &why);
  Outcome out;
  if (goal) {
    waitForFrame(req.goal.header.stamp);
    goal_ = goal;
    goal_msg_ = req.goal;
    replans_ = 0;
    out = plan("service", req.execute);
  } else {
    out.reason = why;
  }
  res.status = statusMsg(out, "service");
  status_pub_.publish(res.status);
  res.plan = planToMsg(out.result.steps, out.replace_from, ros::Time::now(), frame_);
  res.body_path = pathToMsg(out.result.body_path, ros::Time::now(), frame_);
  return true;
}

bool FootstepPlannerRos::frameComplete(const ros::Time& stamp) const {
  if (wait_for_map_ && !(grid_stamp_ && *grid_stamp_ >= stamp)) return false;
  return !lock_step_ || (status_stamp_ && *status_stamp_ >= stamp && executed_received_ >= status_executed_);
}

void FootstepPlannerRos::waitForFrame(const ros::Time& stamp) {
  const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(2.0);
  while (!frameComplete(stamp) && ros::WallTime::now() < until && ros::ok())
    frame_queue_.callAvailable(ros::WallDuration(0.01));
  if (!frameComplete(stamp))
    ROS_WARN("goal of %.3f s: its frame's %s not in within 2 s of wall time; planned on the last", stamp.toSec(),
             wait_for_map_ && !(grid_stamp_ && *grid_stamp_ >= stamp) ? "obstacle grid" : "walking state");
}

bool FootstepPlannerRos::ensureStance(std::string* why) {
  if (execution_.hasStance()) return true;
  try {
    geometry_msgs::Pose feet[2];
    const char* frames[2] = {"l_sole", "r_sole"};
    for (int f = 0; f < 2; ++f) {
      // Before the controller's first status (which says where it has the soles): tf, in
      // lock-step at the frame the simulation holds at, else the latest; waiting a little in
      // wall time (sim time may stand still): after start-up the soles' frames may not be in yet.
      const ros::Time at = lock_step_ ? last_frame_ : ros::Time(0);
      ril_common::waitForTransform(tf_buffer_, frame_, frames[f], at, 0.5);
      const auto t = tf_buffer_.lookupTransform(frame_, frames[f], at).transform;
      feet[f].position.x = t.translation.x;
      feet[f].position.y = t.translation.y;
      feet[f].orientation = t.rotation;
    }
    execution_.setStanding(poseFromMsg(feet[0]), poseFromMsg(feet[1]));
    return true;
  } catch (const tf2::TransformException& e) {
    *why = std::string("no stance: ") + e.what();
    return false;
  }
}

const ril_common::DistanceMap* FootstepPlannerRos::distanceMap(const Stance& stance) {
  return &canvas_.get(grid_ ? &*grid_ : nullptr, stance, *goal_, feet_);
}

FootstepPlannerRos::Outcome FootstepPlannerRos::plan(const std::string& trigger, bool execute) {
  Outcome out;
  std::string why;
  if (!goal_) {
    out.reason = "no goal";
    return out;
  }
  if (!ensureStance(&why)) {
    out.reason = why;
    return out;
  }
  // Walking, the plan takes over `replan_lead_` steps after the next one not started: the
  // robot walks on while the plan is made (not in lock-step). If a step started meanwhile
  // all the same, the plan is refused and made again from one step later.
  for (int lead = replan_lead_; lead < replan_lead_ + PlanExecution::kPlanAttempts; ++lead) {
    const Stance stance = execution_.replanStance(lead);
    stance_used_ = stance;
    PlanRequest request;
    request.left = stance.left;
    request.right = stance.right;
    request.goal = *goal_;
    request.first_foot = stance.first_foot;
    out.result = planner_.plan(*distanceMap(stance), request);
    out.code = statusCode(out.result.status);
    out.reason = out.result.reason;
    out.replace_from = stance.replace_from;
    if (!execute || !executable(out.result.status, execute_approximate_)) break;
    ril_msgs::ExecutePlan call;
    call.request.plan = planToMsg(out.result.steps, stance.replace_from, ros::Time::now(), frame_);
    if (!execute_client_.call(call)) {
      out.code = Status::REFUSED;
      out.reason = "service " + execute_client_.getService() + " is not available";
      break;
    }
    if (call.response.accepted) {
      execution_.planAccepted(out.result.steps, stance.replace_from, ros::Time::now().toSec());
      if (stance.replace_from < 0) status_executed_ = executed_received_ = 0;  // the controller counts anew
      plan_pub_.publish(planToMsg(execution_.steps(), -1, ros::Time::now(), frame_));
      break;
    }
    if (!call.response.ready) {  // not started, or its state estimator calibrating: as if no stance yet
      out.code = Status::NO_MAP;
      out.reason = "the walking controller is not ready: " + call.response.message;
      break;
    }
    out.code = Status::REFUSED;
    out.reason = "the walking controller refused the plan: " + call.response.message;
    if (!execution_.retryRefused(call.response.step)) break;
  }
  path_pub_.publish(pathToMsg(out.result.body_path, ros::Time::now(), frame_));
  if (!out.result.ok() && !failure_dir_.empty() && !canvas_.last().empty()) {
    // The map and the request of a failed plan, to replay it with plan_footsteps.
    const std::string stem = failure_dir_ + "/failed_plan_" + std::to_string(++failures_saved_);
    try {
      std::filesystem::create_directories(failure_dir_);  // the report makes it only at the end
      saveMapServerMap(canvas_.last().grid(), stem + ".yaml");
      ROS_WARN("saved %s.yaml: plan_footsteps --map %s.yaml --start %.3f,%.3f,%.3f --goal %.3f,%.3f,%.3f", stem.c_str(),
               stem.c_str(), (stance_used_.left.x + stance_used_.right.x) / 2, (stance_used_.left.y + stance_used_.right.y) / 2,
               stance_used_.left.yaw, goal_->x, goal_->y, goal_->yaw);
    } catch (const std::exception& e) {
      ROS_WARN("cannot save the failed plan's map: %s", e.what());
    }
  }
  const Stance& from = stance_used_;
  ROS_INFO("%s: %s%s%s (%zu steps, %.1f ms; from left (%.3f, %.3f), right (%.3f, %.3f) to (%.3f, %.3f, %.2f))",
           trigger.c_str(), toString(out.result.status), out.reason.empty() ? "" : ": ", out.reason.c_str(),
           out.result.steps.size(), out.result.time_total * 1e3, from.left.x, from.left.y, from.right.x, from.right.y,
           goal_->x, goal_->y, goal_->yaw);
  return out;
}

void FootstepPlannerRos::checkPlanAgainstMap() {
  if (!goal_ || !execution_.walking()) return;
  const Stance stance = execution_.replanStance();
  const ril_common::DistanceMap* map = distanceMap(stance);
  const int blocked = execution_.firstBlockedStep(
      execution_.nextStep(), [&](const ril_common::Footstep& s) { return feet_.free(*map, s.target, s.foot); });
  if (blocked < 0) return;
  ROS_INFO("step %d of the plan is blocked in the new map: re-planning", blocked);
  ++replans_;
  status_pub_.publish(statusMsg(plan("map", true), "map"));
}

void FootstepPlannerRos::onGrid(const nav_msgs::OccupancyGrid::ConstPtr& msg) {
  if (!msg->header.frame_id.empty() && msg->header.frame_id != frame_) {
    ROS_WARN_THROTTLE(5.0, "obstacle_grid in frame '%s' ignored: expected '%s'", msg->header.frame_id.c_str(),
                      frame_.c_str());
    return;
  }
  try {
    grid_ = gridFromMsg(*msg);
  } catch (const std::invalid_argument& e) {
    ROS_WARN_THROTTLE(5.0, "obstacle_grid ignored: %s", e.what());
    return;
  }
  grid_stamp_ = msg->header.stamp;
  canvas_.invalidate();
  map_unchecked_ = true;
  onFrameData();
}

void FootstepPlannerRos::onWalkingStatus(const ril_msgs::WalkingStatus::ConstPtr& msg) {
  if (!ril_common::isValidPose(msg->left_sole) || !ril_common::isValidPose(msg->right_sole)) {
    ROS_WARN_THROTTLE(5.0, "walking_status ignored: a sole's pose is not finite");
    return;
  }
  const bool walking = msg->state == ril_msgs::WalkingStatus::WALKING || msg->state == ril_msgs::WalkingStatus::STOPPING;
  const ril_common::Pose2 soles[2] = {poseFromMsg(msg->left_sole), poseFromMsg(msg->right_sole)};
  execution_.status(msg->next_step, walking, msg->header.stamp.toSec(), soles);
  status_stamp_ = msg->header.stamp;
  status_executed_ = msg->executed_steps;
  onFrameData();
}

void FootstepPlannerRos::onExecutedStep(const ril_msgs::ExecutedStep::ConstPtr& msg) {
  if (!std::isfinite(msg->x) || !std::isfinite(msg->y) || !std::isfinite(msg->yaw)) {
    ROS_WARN_THROTTLE(5.0, "executed_steps: step %d ignored: its pose is not finite", msg->index);
    return;
  }
  execution_.stepExecuted(msg->index, msg->commanded.foot == ril_msgs::Footstep::LEFT ? ril_common::Foot::kLeft : ril_common::Foot::kRight,
                          {msg->x, msg->y, msg->yaw});
  ++executed_received_;
  onFrameData();
}

void FootstepPlannerRos::onFrame(const sensor_msgs::CameraInfo::ConstPtr& msg) {
  if (msg->header.stamp < last_frame_) {
    // Time went back (the simulator was reset): forget the walk.
    execution_ = PlanExecution();
    goal_.reset();
    grid_.reset();
    grid_stamp_.reset();
    status_stamp_.reset();
    status_executed_ = executed_received_ = 0;
    canvas_.invalidate();
  }
  frame_pending_ = last_frame_ = msg->header.stamp;
  has_frame_pending_ = true;
  onFrameData();
}

void FootstepPlannerRos::onFrameData() {
  if (lock_step_ && !(has_frame_pending_ && frameComplete(frame_pending_))) return;
  if (map_unchecked_) {
    map_unchecked_ = false;
    checkPlanAgainstMap();
  }
  if (!lock_step_) return;
  ack_.acknowledge(frame_pending_);
  has_frame_pending_ = false;
}

ril_msgs::FootstepPlannerStatus FootstepPlannerRos::statusMsg(const Outcome& outcome, const std::string& trigger) const {
  Status msg;
  msg.header.stamp = ros::Time::now();
  msg.header.frame_id = frame_;
  msg.goal = goal_msg_;
  msg.status = outcome.code;
  msg.reason = outcome.reason;
  msg.limit = toString(outcome.result.limit);
  msg.trigger = trigger;
  msg.replace_from = outcome.replace_from;
  msg.steps = int(outcome.result.steps.size());
  msg.cost = outcome.result.cost;
  msg.epsilon = outcome.result.epsilon;
  msg.time_to_first = outcome.result.time_to_first;
  msg.time_total = outcome.result.time_total;
  msg.expansions = outcome.result.expansions;
  msg.solutions = outcome.result.solutions;
  msg.replans = replans_;
  return msg;
}

}  // namespace footstep_planner
