#!/usr/bin/python3
"""rostest: one route of issue 7's acceptance runs, walked by the whole stack
(launch/route_demo.launch) and judged independently of it, from the simulator's ground truth
and the world file (tests/scripts/city_judge.py): the robot ends at the destination by
CITY.md's criterion, never falls, its trajectory and its soles touch no building or obstacle,
and the follower reports what the route's metadata says it must (a fallback, a wrong
instruction). A route to be refused must be refused before the robot moves. The run's report
(route_report: summary.json, report.png, topological_map.png in ~output_dir) must be written,
and say what the result says.

The test is the follow_route client (route_follower.follow_client, as ril_follow): it sends
the route file's text as the goal and gets the result itself (a refused route's result comes at
once); a goal a respawned follower lost is sent again to resume.

Private parameters: ~route_meta (tests/data/routes/NAME.yaml, from the repository root or
absolute), ~route_file (the route sent), ~unrecognisable (the metadata's `unrecognisable` run:
its expectations), ~timeout (s of wall time for the result), ~output_dir (route_demo's) and
~report_timeout (s of wall time for its report after the result), ~report_node (route_report's
name: the route is sent once it listens to the result, which a refused route gets at once),
~kill (faults: a list of "NODE@STEPS", e.g. ["/obstacle_map@30"]: that node's process is killed
with SIGKILL once the robot has executed that many steps; the test then checks that it came
back, respawned, and that the route still ends as its metadata says; "/sim@STEPS" kills the
simulator for good: the route must then end with "simulator lost", every other node still up,
and the report be written; a killed "/route_follower" must have resumed the route where it was),
~simulator (the node whose executed steps and walking states are the walk; default /sim)."""
import math
import os
import signal
import sys
import json
import threading
import time
import unittest

import rosgraph
import rospy
import rostest
from route_follower.follow_client import RouteClient
from route_follower.ros_graph import node_pid, wait_for_subscriber
from geometry_msgs.msg import PoseStamped
from ril_msgs.msg import ExecutedStep, FollowRouteGoal, WalkingStatus
from tf2_msgs.msg import TFMessage

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import city_judge  # noqa: E402
from topic_store import keep  # noqa: E402

def reported(report, result, expect):
    """Whether the follower's result makes the report the metadata names (and why not)."""
    text = "\n".join([result.reason] + list(result.log))
    if report == "fallback":
        return ("not recognised" in text and "fall" in text), "no fallback reported"
    if report == "wrong_instruction":
        said = [(d.line, d.message) for d in result.diagnostics]
        missing = [w for w in expect.get("wrong_instructions", [])
                   if not any(line == w["line"] and w["message"] in message for line, message in said)]
        return not missing, "diagnostics %s lack %s" % (said, missing)
    if report == "refused":
        return expect["refusal"]["message"] in result.reason, "not refused as %r" % expect["refusal"]["message"]
    raise ValueError("unknown report %r in the route's metadata" % report)


SIMULATOR = "/sim"
FOLLOWER = "/route_follower"


class Faults:
    """The ~kill list: each node killed with SIGKILL after its number of executed steps, and
    whether it came back (another process under its name)."""

    def __init__(self, spec):
        self.pending = []
        for item in spec:
            node, _, steps = str(item).partition("@")
            if not node.startswith("/") or not steps.isdigit():
                raise ValueError("~kill: %r is not NODE@STEPS (e.g. /obstacle_map@30)" % item)
            self.pending.append((int(steps), node))
        self.pending.sort()
        self.done = []  # (node, steps, killed pid, respawned pid or None)
        self.threads = []
        self.kills_simulator = any(node == SIMULATOR for _, node in self.pending)
        self.others = {}  # the simulator's kill: every other node, its pid then

    def on_steps(self, steps):
        while self.pending and self.pending[0][0] <= steps:
            at, node = self.pending.pop(0)
            t = threading.Thread(target=self.kill, args=(node, at), daemon=True)
            t.start()
            self.threads.append(t)

    def kill(self, node, steps):
        pid = node_pid(node)
        if pid is None:
            self.done.append((node, steps, None, None))
            return
        if node == SIMULATOR:
            names = rosgraph.Master(rospy.get_name()).getSystemState()
            # route_report ends by itself once it has written the report (test_report checks it)
            nodes = {n for kind in names for _, ns in kind for n in ns} - {
                SIMULATOR, rospy.get_name(), rospy.get_param("~report_node", "/route_report")}
            self.others = {n: node_pid(n) for n in sorted(nodes)}
        os.kill(pid, signal.SIGKILL)
        rospy.logwarn("route_run_test: killed %s (pid %d) after %d steps", node, pid, steps)
        if node == SIMULATOR:
            self.done.append((node, steps, pid, None))
            return
        until, back = time.monotonic() + 60.0, None
        while time.monotonic() < until and not rospy.is_shutdown():
            back = node_pid(node)
            if back is not None and back != pid:
                break
            back = None
            time.sleep(0.5)
        self.done.append((node, steps, pid, back))


def yaw_of(q):
    return math.atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z))


class RouteRunTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("route_run_test")
        cls.started = time.time()
        path = rospy.get_param("~route_meta")
        if not os.path.isabs(path):
            path = os.path.join(str(city_judge.ROOT), path)
        cls.meta = city_judge.load_route_meta(path)
        cls.expect = dict(cls.meta)
        if rospy.get_param("~unrecognisable", False):
            cls.expect.update(cls.meta["unrecognisable"])
        cls.timeout = rospy.get_param("~timeout", 900.0)
        cls.simulator = rospy.get_param("~simulator", "/sim")
        cls.cond = threading.Condition()
        cls.truth, cls.soles, cls.result, cls.fell = [], [], None, None
        cls.world_from_odom = []  # [(t, x, y, yaw)]: the simulator's world -> odom, its estimate's error
        cls.faults = Faults(rospy.get_param("~kill", []))
        cls.subs = [
            rospy.Subscriber("/ground_truth/pose", PoseStamped, keep(cls, "truth", append=True, convert=lambda m: (
                m.pose.position.x, m.pose.position.y, yaw_of(m.pose.orientation))), queue_size=200),
            rospy.Subscriber("/executed_steps", ExecutedStep, cls.on_step, queue_size=100),
            rospy.Subscriber("/walking_status", WalkingStatus, cls.on_walking, queue_size=50),
            rospy.Subscriber("/tf", TFMessage, cls.on_tf, queue_size=200),
        ]
        with open(rospy.get_param("~route_file")) as f:
            text = f.read()
        client = RouteClient("/follow_route")
        client.wait_for_server()  # (sim time stands still until the route starts: no timeout in it)
        wait_for_subscriber("/follow_route/result", rospy.get_param("~report_node", "/route_report"), 60.0)
        outcome = client.follow(FollowRouteGoal(route_text=text), timeout=cls.timeout)
        cls.result, cls.resumes = outcome.result, outcome.resumes
        with cls.cond:
            # A route refused at once: the latched pose may come after its result.
            cls.cond.wait_for(lambda: cls.truth or rospy.is_shutdown(), 10.0)
        # The report is written after the result; the test's end would stop its writer.
        cls.output_dir = rospy.get_param("~output_dir")
        until = time.monotonic() + rospy.get_param("~report_timeout", 120.0)
        while cls.result is not None and not cls.fresh("summary.json") and time.monotonic() < until:
            time.sleep(0.2)

    @classmethod
    def fresh(cls, name):
        """Whether the output folder holds `name`, written by this run."""
        path = os.path.join(cls.output_dir, name)
        return os.path.exists(path) and os.path.getmtime(path) >= cls.started

    @classmethod
    def from_simulator(cls, msg):
        """Whether the simulator sent it: a second publisher's (tests/garbage_mid_route.test) is not the walk."""
        return msg._connection_header.get("callerid") == cls.simulator

    @classmethod
    def on_step(cls, msg):
        if not cls.from_simulator(msg):
            return
        # Where the sole landed, measured in odom (the robot's estimate): into the world by
        # the simulator's world -> odom at its touch-down (test_route).
        with cls.cond:
            cls.soles.append((msg.touchdown.to_sec(), msg.x, msg.y, msg.yaw))
            cls.faults.on_steps(len(cls.soles))

    @classmethod
    def on_tf(cls, msg):
        if not cls.from_simulator(msg):
            return
        for t in msg.transforms:
            if t.header.frame_id.lstrip("/") == "world" and t.child_frame_id.lstrip("/") == "odom":
                tr = t.transform
                with cls.cond:
                    cls.world_from_odom.append((t.header.stamp.to_sec(), tr.translation.x, tr.translation.y,
                                                yaw_of(tr.rotation)))

    @classmethod
    def soles_in_world(cls, soles, world_from_odom):
        """Each sole (t, x, y, yaw in odom) composed with the world -> odom at or before its
        touch-down (the first there is, for one before it)."""
        out, i = [], 0
        for t, x, y, yaw in soles:
            while i + 1 < len(world_from_odom) and world_from_odom[i + 1][0] <= t:
                i += 1
            _, ox, oy, oyaw = world_from_odom[i]
            c, n = math.cos(oyaw), math.sin(oyaw)
            out.append({"x": ox + c * x - n * y, "y": oy + n * x + c * y, "yaw": oyaw + yaw})
        return out

    @classmethod
    def on_walking(cls, msg):
        if not cls.from_simulator(msg):
            return
        with cls.cond:
            cls.walking = msg
            if msg.state == WalkingStatus.FALLEN and cls.fell is None:
                cls.fell = msg.fall_reason or "fallen"

    def text(self):
        r = self.result
        return "\n".join([r.reason] + list(r.log) + ["line %d: %s" % (d.line, d.message) for d in r.diagnostics])

    def test_route(self):
        self.assertIsNotNone(self.result, "no follow_route result within %.0f s" % self.timeout)
        with self.cond:
            truth, soles, world_from_odom = list(self.truth), list(self.soles), list(self.world_from_odom)
        self.assertTrue(truth, "no ground truth came")
        self.assertTrue(world_from_odom or not soles, "no world -> odom on /tf from the simulator")
        soles = self.soles_in_world(soles, world_from_odom)
        s = self.meta["start"]
        self.assertLess(math.hypot(truth[0][0] - s["x"], truth[0][1] - s["y"]), 0.05,
                        "the run did not start at the metadata's start %s: %s" % (s, truth[0]))
        self.assertIsNone(self.fell, "the robot fell: %s" % self.fell)
        if self.faults.kills_simulator:
            self.assertFalse(self.result.success, self.text())
            self.assertTrue(self.result.reason.startswith("simulator lost"), self.text())
        elif self.expect["expect"] == "refuse":
            self.assertFalse(self.result.success, self.text())
            moved = math.hypot(truth[-1][0] - truth[0][0], truth[-1][1] - truth[0][1])
            self.assertLess(moved, 0.02, "the robot moved %.3f m before the route was refused" % moved)
        else:
            self.assertTrue(self.result.success, self.text())
            x, y, yaw = truth[-1]
            reached, why = city_judge.destination_check(self.meta, x, y, yaw, standing=True)
            self.assertTrue(reached, "ends at (%.2f, %.2f, %.0f deg): %s\n%s" % (
                x, y, math.degrees(yaw), "; ".join(why), self.text()))
        touched = city_judge.collisions([(x, y) for x, y, _ in truth]) + city_judge.collisions(soles)
        self.assertEqual(touched, [], "touched: %s" % touched)

    def test_faults(self):
        for t in self.faults.threads:
            t.join(70.0)
        self.assertEqual(self.faults.pending, [], "the robot stopped before these kills: %s" % self.faults.pending)
        for node, steps, pid, back in self.faults.done:
            self.assertIsNotNone(pid, "%s was not running after %d steps" % (node, steps))
            if node != SIMULATOR:
                self.assertIsNotNone(back, "%s (pid %d, killed after %d steps) did not come back" % (node, pid, steps))
            if node == FOLLOWER:
                self.assertGreaterEqual(self.resumes, 1, "the route was not sent again after the follower died")
                self.assertIsNotNone(self.result)
                self.assertTrue(any(line.startswith("resumed at segment") for line in self.result.log), self.text())
        if self.faults.kills_simulator:
            self.assertTrue(self.faults.others, "no other node was running")
            now = {n: node_pid(n) for n in self.faults.others}
            self.assertEqual(now, self.faults.others, "nodes died or restarted with the simulator")

    def test_report(self):
        self.assertIsNotNone(self.result)
        for name in ("summary.json", "report.png", "topological_map.png"):
            self.assertTrue(self.fresh(name), "%s not written into %s" % (name, self.output_dir))
        with open(os.path.join(self.output_dir, "summary.json")) as f:
            summary = json.load(f)
        self.assertEqual(summary["success"], self.result.success, summary.get("reason"))
        self.assertEqual(summary["reason"], self.result.reason)
        for report in [] if self.faults.kills_simulator else self.expect.get("reports", []):
            ok, why = reported(report, self.result, self.expect)
            self.assertTrue(ok, "%s: %s\n%s" % (report, why, self.text()))


if __name__ == "__main__":
    rostest.rosrun("ril_system_tests", "route_run", RouteRunTest)
