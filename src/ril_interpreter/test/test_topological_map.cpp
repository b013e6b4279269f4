// The topological route map of the Fig. 2 route, checked against the route's own structure.
#include "ril_interpreter/topological_map.h"

#include "test_util.h"

namespace ril_interpreter {
namespace {

const std::string kGolden = RIL_GOLDEN_DIR;

struct Fig2Map : ::testing::Test {
  void SetUp() override {
    route = interpret(readFile(kGolden + "/fig2_townhall_to_railway.ril"));
    map = buildTopologicalMap(route, shippedInterpreter().lexicon());
  }
  const TopoNode& node(const std::string& id) const {
    for (const TopoNode& n : map.nodes)
      if (n.id == id) return n;
    ADD_FAILURE() << "no node " << id;
    return map.nodes.front();
  }
  std::vector<const TopoEdge*> edgesFrom(const std::string& id, EdgeKind kind) const {
    std::vector<const TopoEdge*> out;
    for (const TopoEdge& e : map.edges)
      if (map.nodes[e.source].id == id && e.kind == kind) out.push_back(&e);
    return out;
  }
  SymbolicRoute route;
  TopologicalMap map;
};

TEST_F(Fig2Map, PlacesFollowTheRouteAndLandmarksHangOffThem) {
  // 11 positions (p1..p11) plus the goal of !GO d1 (the first crossroads): 12 places;
  // 12 landmark symbols LM1..LM12.
  int places = 0, landmarks = 0;
  for (const TopoNode& n : map.nodes) (n.kind == NodeKind::kLandmark ? landmarks : places)++;
  EXPECT_EQ(places, 12);
  EXPECT_EQ(landmarks, 12);
  int route_edges = 0, relation_edges = 0;
  for (const TopoEdge& e : map.edges) (e.kind == EdgeKind::kRoute ? route_edges : relation_edges)++;
  EXPECT_EQ(route_edges, places - 1);  // a chain from the start to the goal
  EXPECT_EQ(relation_edges, 12);       // one per landmark mention
}

TEST_F(Fig2Map, StartAndGoalCarryTheirLandmarks) {
  EXPECT_EQ(map.nodes.front().kind, NodeKind::kStart);
  const auto start = edgesFrom("P1", EdgeKind::kRelation);
  ASSERT_EQ(start.size(), 1u);
  EXPECT_EQ(map.nodes[start[0]->target].label, "LM1\nTownHall\n(Shape)");
  EXPECT_EQ(start[0]->direction, "LEFT");
  const TopoNode& goal = node("P12");
  EXPECT_EQ(goal.kind, NodeKind::kGoal);
  EXPECT_EQ(goal.segment, 6u);
  const auto at_goal = edgesFrom("P12", EdgeKind::kRelation);
  ASSERT_EQ(at_goal.size(), 1u);
  EXPECT_EQ(map.nodes[at_goal[0]->target].label, "LM12\nRailwayStation\n(Shape)");
}

TEST_F(Fig2Map, TurnsMakeDecisionPointsAndLeaveThemTurned) {
  // The two right turns happen at the first crossroads (P2) and at p10's crossroads (P11).
  EXPECT_EQ(node("P2").kind, NodeKind::kDecision);
  EXPECT_EQ(node("P11").kind, NodeKind::kDecision);
  int decisions = 0;
  for (const TopoNode& n : map.nodes) decisions += n.kind == NodeKind::kDecision;
  EXPECT_EQ(decisions, 2);
  const auto out_of_p2 = edgesFrom("P2", EdgeKind::kRoute);
  ASSERT_EQ(out_of_p2.size(), 1u);
  EXPECT_EQ(out_of_p2[0]->direction, "RIGHT,FORWARD");
  ASSERT_EQ(out_of_p2[0]->actions.size(), 2u);
  EXPECT_EQ(route.actions[out_of_p2[0]->actions[0]].action, Action::kChOrient);
  EXPECT_EQ(route.actions[out_of_p2[0]->actions[1]].action, Action::kGo);
}

TEST_F(Fig2Map, EveryActionIsOnTheMapOnce) {
  // Each GO/CH_ORIENT lies on exactly one route edge; each position action is a place
  // (or, for the start, the start place itself).
  std::vector<int> on_edges(route.actions.size(), 0);
  for (const TopoEdge& e : map.edges)
    for (uint32_t k : e.actions) on_edges[k]++;
  for (size_t k = 0; k < route.actions.size(); ++k) {
    const bool motion = route.actions[k].action == Action::kGo ||
                        route.actions[k].action == Action::kChOrient;
    EXPECT_EQ(on_edges[k], motion ? 1 : 0) << k;
  }
}

TEST(TopologicalMap, DefiniteLandmarkNamedTwiceIsOneNode) {
  const SymbolicRoute route = interpret("$START(LEFT, Lidl)\n$GO(FORWARD)\n$BE(BEHIND, Lidl)\n$STOP(AT, CrossRoads)");
  const TopologicalMap map = buildTopologicalMap(route, shippedInterpreter().lexicon());
  int lidl_nodes = 0, lidl_edges = 0;
  for (size_t i = 0; i < map.nodes.size(); ++i) {
    if (map.nodes[i].label.find("Lidl") == std::string::npos) continue;
    ++lidl_nodes;
    for (const TopoEdge& e : map.edges) lidl_edges += e.target == i;
  }
  EXPECT_EQ(lidl_nodes, 1);
  EXPECT_EQ(lidl_edges, 2);
}

TEST(TopologicalMap, RouteEndingInMotionEndsInAGoal) {
  const SymbolicRoute route = interpret("$START(AT, TownHall)\n$GO(FORWARD)\n$TURN(LEFT)\n$GO(FORWARD)");
  const TopologicalMap map = buildTopologicalMap(route, shippedInterpreter().lexicon());
  ASSERT_FALSE(map.edges.empty());
  const TopoEdge& last = map.edges.back();
  EXPECT_EQ(map.nodes[last.target].kind, NodeKind::kGoal);
  EXPECT_EQ(last.actions.size(), 3u);
  EXPECT_EQ(last.direction, "FORWARD,LEFT,FORWARD");
}

TEST(TopologicalMap, RefusedOrEmptyRouteGivesAnEmptyMap) {
  const TopologicalMap map = buildTopologicalMap(interpret(""), shippedInterpreter().lexicon());
  EXPECT_TRUE(map.nodes.empty());
  EXPECT_TRUE(map.edges.empty());
}

}  // namespace
}  // namespace ril_interpreter
