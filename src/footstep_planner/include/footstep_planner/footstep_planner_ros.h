// The footstep planner node's ROS interface: goals (topic and service), the obstacle grid,
// the walking controller's status and executed steps, the plan handed to the controller
// (its execute_plan service), re-planning, and lock-step acknowledgements; around the
// ROS-free FootstepPlanner and PlanExecution (package README: names, units, defaults).
#pragma once

#include <geometry_msgs/Pose2D.h>
#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Path.h>
#include <ril_msgs/ExecutedStep.h>
#include <ril_msgs/FootstepPlan.h>
#include <ril_msgs/FootstepPlannerStatus.h>
#include <ril_msgs/PlanFootsteps.h>
#include <ril_msgs/WalkingStatus.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <memory>
#include <optional>
#include <string>

#include "footstep_planner/collision.h"
#include "footstep_planner/footstep_search.h"
#include "footstep_planner/plan_execution.h"
#include "footstep_planner/planning_map.h"
#include "ril_common/ros/lock_step_consumer.h"

namespace footstep_planner {

// The status message's code of a planning outcome.
uint8_t statusCode(PlanStatus status);

class FootstepPlannerRos {
 public:
  // Reads every parameter once; throws std::runtime_error (or InputError naming the file) for
  // a start-up misconfiguration, which the node reports as FATAL.
  FootstepPlannerRos(ros::NodeHandle nh, ros::NodeHandle pnh);

 private:
  struct Outcome {
    PlanResult result;
    uint8_t code = ril_msgs::FootstepPlannerStatus::NO_MAP;
    std::string reason;
    int replace_from = -1;
  };

  void onGoal(const geometry_msgs::PoseStamped::ConstPtr& msg);
  bool onPlanService(ril_msgs::PlanFootsteps::Request& req, ril_msgs::PlanFootsteps::Response& res);
  void onGrid(const nav_msgs::OccupancyGrid::ConstPtr& msg);
  void onWalkingStatus(const ril_msgs::WalkingStatus::ConstPtr& msg);
  void onExecutedStep(const ril_msgs::ExecutedStep::ConstPtr& msg);
  void onFrame(const sensor_msgs::CameraInfo::ConstPtr& msg);

  // The goal in the planning frame, or nothing (with the reason) if tf cannot say.
  std::optional<ril_common::Pose2> goalInFrame(const geometry_msgs::PoseStamped& goal, std::string* why);
  // Plans to goal_ from where the feet are (or will be), hands the plan to the controller if
  // `execute`, publishes path, plan and status.
  Outcome plan(const std::string& trigger, bool execute);
  // The plan still avoids the obstacles of the current map; if not, re-plans.
  void checkPlanAgainstMap();
  // Everything of the frame `stamp` is in: with ~wait_for_map its obstacle grid; in lock-step
  // the walking status of that stamp and every executed step it counts.
  bool frameComplete(const ros::Time& stamp) const;
  // Serves frame_queue_ until frameComplete(stamp), at most 2 s of wall time (warns if not).
  void waitForFrame(const ros::Time& stamp);
  // A new grid, status or frame: the map check and the acknowledgement, once the frame is complete.
  void onFrameData();
  bool ensureStance(std::string* why);
  // The planning canvas of grid_ around a plan from `stance` to goal_ (the feet of `stance` kept
  // free of the clearance: planningCanvas), made again when any of these change.
  const ril_common::DistanceMap* distanceMap(const Stance& stance);
  ril_msgs::FootstepPlannerStatus statusMsg(const Outcome& outcome, const std::string& trigger) const;

  // Parameters.
  std::string frame_;
  double goal_tolerance_xy_, goal_tolerance_yaw_;  // m, rad: a goal this close is the same goal
  std::string failure_dir_;                        // where a failed plan's map goes ("": nowhere)
  int failures_saved_ = 0;
  Stance stance_used_;                             // of the last plan
  bool execute_approximate_;
  bool lock_step_, wait_for_map_;
  int replan_lead_;  // steps between the next one not started and where a re-plan takes over

  FootstepPlanner planner_;
  FootChecker feet_;
  PlanExecution execution_;
  std::optional<ril_common::Pose2> goal_;
  geometry_msgs::PoseStamped goal_msg_;
  int replans_ = 0;

  std::optional<ros::Time> grid_stamp_;  // of the latest grid taken
  std::optional<ril_common::OccupancyGrid> grid_;
  bool map_unchecked_ = false;            // the plan not yet checked against grid_
  std::optional<ros::Time> status_stamp_;  // of the latest walking status
  uint32_t status_executed_ = 0;          // executed steps of the plan, as that status counts them
  uint32_t executed_received_ = 0;        // executed steps of the plan received
  CanvasCache canvas_;  // ~map_margin, ~map_resolution, ~foot_clearance (m)
  ros::Time frame_pending_;      // lock-step: the newest frame not acknowledged yet
  ros::Time last_frame_;         // the newest frame seen (time going back: a reset)
  bool has_frame_pending_ = false;

  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  ros::Subscriber goal_sub_, grid_sub_, status_sub_, executed_sub_, frame_sub_;
  // obstacle_grid, walking_status, executed_steps: a plan can wait for its frame's data
  ros::CallbackQueue frame_queue_;
  ros::WallTimer frame_timer_;  // serves frame_queue_ from the node's queue
  ros::Publisher plan_pub_, path_pub_, status_pub_;
  ril_common::FrameAcknowledger ack_;
  ros::ServiceServer plan_srv_;
  ros::ServiceClient execute_client_;
};

}  // namespace footstep_planner
