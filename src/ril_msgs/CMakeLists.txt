cmake_minimum_required(VERSION 3.10)
project(ril_msgs)

find_package(catkin REQUIRED COMPONENTS message_generation std_msgs geometry_msgs nav_msgs actionlib_msgs)

add_message_files(FILES
  Anchor.msg
  Anchors.msg
  Diagnostic.msg
  ExecutedStep.msg
  Footstep.msg
  FootstepPlan.msg
  FootstepPlannerStatus.msg
  FrameAck.msg
  LandmarkRef.msg
  Octomap.msg
  Percept.msg
  Percepts.msg
  SketchDiagnostic.msg
  SpatialRelation.msg
  SymbolicAction.msg
  SymbolicRoute.msg
  TopologicalEdge.msg
  TopologicalMap.msg
  TopologicalNode.msg
  WalkingStatus.msg
)
add_service_files(FILES ConvertSketch.srv ExecutePlan.srv ParseRoute.srv PlaceRobot.srv PlanFootsteps.srv QueryLandmark.srv SaveOctomap.srv
  StepSimulation.srv)
add_action_files(FILES FollowRoute.action)
generate_messages(DEPENDENCIES std_msgs geometry_msgs nav_msgs actionlib_msgs)

catkin_package(CATKIN_DEPENDS message_runtime std_msgs geometry_msgs nav_msgs actionlib_msgs)
