cmake_minimum_required(VERSION 3.10)
project(ril_msgs)

find_package(catkin REQUIRED COMPONENTS message_generation std_msgs)

add_message_files(FILES
  Diagnostic.msg
  ExecutedStep.msg
  Footstep.msg
  FootstepPlan.msg
  FrameAck.msg
  LandmarkRef.msg
  SketchDiagnostic.msg
  SpatialRelation.msg
  SymbolicAction.msg
  SymbolicRoute.msg
  TopologicalEdge.msg
  TopologicalMap.msg
  TopologicalNode.msg
  WalkingStatus.msg
)
add_service_files(FILES ConvertSketch.srv ExecutePlan.srv ParseRoute.srv PlaceRobot.srv StepSimulation.srv)
generate_messages(DEPENDENCIES std_msgs)

catkin_package(CATKIN_DEPENDS message_runtime std_msgs)
