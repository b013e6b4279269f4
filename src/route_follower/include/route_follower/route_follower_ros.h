// The route follower node's ROS interface: the follow_route action, the route through the
// interpreter's ril/parse_route and handed on (~route, ~topological_map), anchors per frame, odometry and the walking
// controller's status in; goals to the footstep planner's service out; lock-step
// acknowledgements; around the ROS-free RouteFollower (package README: names, units, defaults).
#pragma once

#include <actionlib/server/simple_action_server.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Odometry.h>
#include <ril_msgs/Anchors.h>
#include <ril_msgs/FollowRouteAction.h>
#include <ril_msgs/FootstepPlannerStatus.h>
#include <ril_msgs/ParseRoute.h>
#include <ril_msgs/SymbolicRoute.h>
#include <ril_msgs/TopologicalMap.h>
#include <ril_msgs/WalkingStatus.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>

#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "route_follower/route_follower.h"
#include "route_follower/stamped_history.h"
#include "ril_common/ros/lock_step_consumer.h"

namespace route_follower {

class RouteFollowerRos {
 public:
  // Reads every parameter once; throws std::runtime_error for a start-up misconfiguration.
  RouteFollowerRos(ros::NodeHandle nh, ros::NodeHandle pnh);

 private:
  using Server = actionlib::SimpleActionServer<ril_msgs::FollowRouteAction>;

  void onGoal();
  void onPreempt();
  // The interpreter's answer for `text`, waiting up to `wait` (0: only if it is there now).
  bool interpret(const std::string& text, const ros::Duration& wait, ril_msgs::ParseRoute* call);
  void publishRoute(const ril_msgs::SymbolicRoute& route, const ril_msgs::TopologicalMap* map);
  void onAnchors(const ril_msgs::Anchors::ConstPtr& msg);
  void onOdometry(const nav_msgs::Odometry::ConstPtr& msg);
  void onWalkingStatus(const ril_msgs::WalkingStatus::ConstPtr& msg);
  // A message refused by its StampedHistory, logged throttled.
  void warnStale(const std::string& topic, const ros::Time& stamp, const ros::Time& newest);
  void onPlannerStatus(const ril_msgs::FootstepPlannerStatus::ConstPtr& msg);
  // A grid into its history (obstacle_grid, ground_markings), then the frame if it is complete.
  void onGrid(const nav_msgs::OccupancyGrid::ConstPtr& msg, StampedHistory<ril_common::OccupancyGrid>* history, const char* topic);
  void onFrameData();
  // Lock-step: the frames' stamps, and a frame whose anchors or grids do not come (their node
  // died, or its respawn missed the frame) acted on without them.
  void onCameraInfo(const sensor_msgs::CameraInfo::ConstPtr& msg);
  void onIdle();
  bool simulatorLost();  // ends the route if so
  bool overdue(const ros::Time& stamp) const;
  // `resume`: from the ~progress a follower of this route left (it died), if there is one.
  void start(const ril_msgs::SymbolicRoute& route, bool resume);
  void saveProgress();
  void resumeProgress();
  void forgetProgress();
  // A plan call's answer into planner_failed_ / planner_not_ready_; in a replay, the recorded one.
  void takeAnswer(const ril_msgs::FootstepPlannerStatus& status);
  void takeRecordedAnswer(const ros::Time& stamp);
  void step(const ros::Time& stamp, const std::vector<SeenLandmark>& landmarks,
            const std::vector<ril_msgs::Anchor>& anchors);
  bool sendGoal(const ril_common::Pose2& goal, const ros::Time& stamp);
  void end(bool success, const std::string& reason);
  void stopWalking();

  FollowerOptions options_;
  std::string frame_;
  double route_timeout_;  // s, wall: waiting for the interpreter's answer
  bool lock_step_;
  bool wait_for_map_;  // a frame's anchors are acted on with the same frame's grid
  bool replay_;        // a recorded run played back: no goals sent, nothing stopped
  double frame_data_timeout_;  // s, wall (lock-step): a frame's data not in after this long is not waited for

  ros::NodeHandle pnh_;
  Server server_;
  std::optional<RouteFollower> follower_;
  std::string saved_progress_;  // the last ~progress set
  ril_msgs::SymbolicRoute route_;
  ros::Time started_;

  // 30 s of each: a frame is acted on with the data of its own stamp, and in a replay the bag
  // plays on while anchoring lags behind it (by seconds on a loaded machine).
  StampedHistory<nav_msgs::Odometry> odom_{3000};           // at sim_node's 100 Hz
  double walked_ = 0;  // m
  StampedHistory<ril_msgs::WalkingStatus> walking_{3000};
  StampedHistory<ril_common::OccupancyGrid> grids_{300};                // the obstacle grid (odom), 10 Hz
  StampedHistory<ril_common::OccupancyGrid> markings_{300};             // the ground markings (odom)
  ril_msgs::Anchors::ConstPtr frame_anchors_;  // the frame not acted on yet
  ros::Time last_frame_, acknowledged_;        // the last frame sent (lock-step), the last acted on
  ros::WallTime last_frame_came_;
  ros::WallTime last_odom_came_;
  ril_common::PublisherWatch odom_watch_;  // the simulator
  ros::Time goal_sent_;  // when the last goal's plan went to the controller: a status before it knows nothing of it
  bool planner_failed_ = false, planner_not_ready_ = false;
  std::string planner_reason_;
  std::map<ros::Time, ril_msgs::FootstepPlannerStatus> recorded_answers_;  // a replay: by goal stamp
  std::optional<ros::Time> replayed_goal_;  // a replay: the goal "sent" at the last frame

  ros::ServiceClient parse_client_;
  ros::Publisher route_pub_, map_pub_;
  ril_common::FrameAcknowledger ack_;  // lock-step only
  ros::Subscriber anchors_sub_, odom_sub_, walking_sub_, planner_sub_, grid_sub_, markings_sub_, frame_sub_;
  ros::WallTimer idle_timer_;
  ros::ServiceClient plan_client_, stop_client_;
};

}  // namespace route_follower
