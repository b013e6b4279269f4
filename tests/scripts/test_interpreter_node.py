#!/usr/bin/python3
"""rostest: ril_interpreter_node driven over real ROS topics and its service."""
import os
import random
import subprocess
import threading
import unittest

import rospy
import rostest
from ril_msgs.msg import Diagnostic, SymbolicRoute, TopologicalMap, TopologicalNode
from ril_msgs.srv import ParseRoute
from std_msgs.msg import String

WAIT = 20.0  # s, wall time allowed for one answer


class RouteListener:
    """Collects /ril/symbolic_route and /ril/topological_map messages."""

    def __init__(self):
        self.cond = threading.Condition()
        self.routes = []
        self.maps = []
        rospy.Subscriber("/ril/symbolic_route", SymbolicRoute, self._add, self.routes)
        rospy.Subscriber("/ril/topological_map", TopologicalMap, self._add, self.maps)

    def _add(self, msg, into):
        with self.cond:
            into.append(msg)
            self.cond.notify_all()

    def route_for(self, text):
        with self.cond:
            self.cond.wait_for(lambda: any(r.text == text for r in self.routes), WAIT)
            return next((r for r in self.routes if r.text == text), None)

    def map_at(self, stamp):
        with self.cond:
            self.cond.wait_for(lambda: any(m.header.stamp == stamp for m in self.maps), WAIT)
            return next((m for m in self.maps if m.header.stamp == stamp), None)


class InterpreterNodeTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("interpreter_node_test")
        golden = rospy.get_param("~golden_dir")
        with open(os.path.join(golden, "fig2_townhall_to_railway.ril")) as f:
            cls.ril = f.read()
        with open(os.path.join(golden, "fig2_townhall_to_railway.en")) as f:
            cls.english = f.read()
        with open(os.path.join(golden, "fig4_townhall_to_railway.sym")) as f:
            cls.fig4 = f.read()
        cls.listener = RouteListener()
        cls.publisher = rospy.Publisher("/ril/route", String, queue_size=10, latch=True)
        rospy.wait_for_service("/ril/parse_route", WAIT)
        cls.parse = rospy.ServiceProxy("/ril/parse_route", ParseRoute)

    def publish(self, text):
        self.publisher.publish(String(data=text))
        return self.listener.route_for(text)

    def assert_alive(self):
        reply = self.parse(text="$TURN(LEFT)", language="")
        self.assertEqual(reply.route.script, "1-!CH_ORIENT(x,d1);;TO(d1,LEFT(rsys1));;-----\n")

    def test_fig2_route_from_rostopic_pub(self):
        # Exactly what a user types: rostopic pub of the route text.
        text = "$START(LEFT, TownHall)\n$GO(FORWARD, CrossRoads)\n$TURN(RIGHT)"
        yaml_text = text.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n")
        subprocess.run(["rostopic", "pub", "-1", "/ril/route", "std_msgs/String",
                        'data: "%s"' % yaml_text], check=True, timeout=60)
        route = self.listener.route_for(text)
        self.assertIsNotNone(route, "no SymbolicRoute for the rostopic pub'ed route")
        self.assertEqual([a.script for a in route.actions], [
            "1-!BE_AT(x,p1);;LOC(p1,LEFT(LM1,rsys1));;LM1( TownHall,Shape)",
            "2-!GO(x,d1);;TO(d1,FORWARD(LM2,rsys2));;LM2( CrossRoads,Color)",
            "2-!CH_ORIENT(x,d2);;TO(d2,RIGHT(rsys3));;-----"])

    def test_golden_route_gives_fig4_and_its_map(self):
        route = self.publish(self.ril)
        self.assertIsNotNone(route)
        self.assertTrue(route.executable)
        self.assertEqual(route.script, self.fig4)
        self.assertEqual(route.segment_count, 6)
        self.assertEqual(route.language, "ril")
        view = route.actions[4]
        self.assertEqual((view.segment, view.action, view.direction), (3, "VIEW", "RIGHT"))
        self.assertEqual(view.variables, ["x", "p2"])
        self.assertEqual((view.source_instruction, view.line, view.column),
                         ("$PASS(KarStadt, RIGHT)", 5, 1))
        self.assertEqual(view.relations[0].relation, "LOC")
        self.assertEqual(view.relations[0].landmark_ids, ["LM3"])
        self.assertEqual((view.landmarks[0].name, view.landmarks[0].feature_class,
                          view.landmarks[0].definite), ("KarStadt", "Symbol", True))
        topo = self.listener.map_at(route.header.stamp)
        self.assertIsNotNone(topo, "no TopologicalMap with the route's stamp")
        kinds = [n.kind for n in topo.nodes]
        self.assertEqual(kinds.count(TopologicalNode.LANDMARK), 12)
        self.assertEqual(kinds.count(TopologicalNode.START), 1)
        self.assertEqual(kinds.count(TopologicalNode.GOAL), 1)
        self.assertEqual(kinds.count(TopologicalNode.DECISION), 2)
        ids = {n.id for n in topo.nodes}
        self.assertTrue(all(e.source in ids and e.target in ids for e in topo.edges))

    def test_service_reads_english_like_ril(self):
        reply = self.parse(text=self.english, language="")
        self.assertEqual(reply.route.language, "en")
        self.assertEqual(reply.route.script, self.fig4)
        forced = self.parse(text=self.english, language="en")
        self.assertEqual(forced.route.script, self.fig4)
        self.assertGreater(len(reply.map.nodes), 0)

    def test_service_names_a_bad_field(self):
        reply = self.parse(text=self.ril, language="klingon")
        self.assertFalse(reply.route.executable)
        self.assertIn("'language'", reply.route.diagnostics[0].message)
        self.assertEqual(reply.route.diagnostics[0].severity, Diagnostic.ERROR)
        self.assert_alive()

    def test_wrong_routes_get_diagnostics(self):
        route = self.publish("$START(LEFT, TownHall)\n$TURN()\n$FLY(away)\n$STOP(LEFT, Lidl)")
        self.assertIsNotNone(route)
        self.assertFalse(route.executable)
        refusal = [d for d in route.diagnostics if "route refused" in d.message]
        self.assertEqual(len(refusal), 1)
        self.assertEqual(refusal[0].line, 3)

    def test_garbage_never_kills_the_node(self):
        rng = random.Random(7)
        for n in range(20):
            text = "".join(chr(rng.choice([rng.randrange(1, 128), rng.randrange(128, 0x3000)]))
                           for _ in range(rng.randrange(1, 3000))) + " #%d" % n
            route = self.publish(text)
            self.assertIsNotNone(route, "no answer to garbage %d" % n)
        self.assert_alive()

    def test_one_mebibyte_route_is_refused_and_node_lives(self):
        text = "$GO(FORWARD)\n" * (1024 * 1024 // 13 + 1)
        self.assertGreater(len(text), 1024 * 1024)
        reply = self.parse(text=text, language="")
        self.assertFalse(reply.route.executable)
        self.assertEqual(reply.route.diagnostics[0].expected, "at most 65536 bytes")
        self.assertEqual(len(reply.route.actions), 0)
        published = self.publish(text + "#topic")
        self.assertIsNotNone(published)
        self.assertFalse(published.executable)
        self.assert_alive()


if __name__ == "__main__":
    rostest.rosrun("ril_system_tests", "interpreter_node", InterpreterNodeTest)
