#!/usr/bin/python3
"""rostest (issue 19, bad input): garbage on every topic the project's nodes subscribe.

The whole stack of launch/route_demo.launch runs ~route_file for ~sample_time s of wall time,
the test keeping the last message of every topic, and then cancels it (the simulation then
holds for the follower). For every topic one of ~nodes subscribes (as the master has them,
/clock and /tf included), the sample kept (else one of another topic of the same type, else a
plausible stand-in) is made into each kind of garbage of
tests/scripts/garbage.py (NaN and inf, empty messages, truncated arrays, contradicting sizes,
unknown frames, time going back, bursts) is published on it by this extra publisher. After each
the test checks that every node still runs as the same process, and counts each node's
warnings and errors on /rosout_agg: a node logs a kind of garbage, throttled, never once per
message. Then each kind on the stereo pair's four topics at once, at one stamp, so that the
consumers' pairing takes it as a frame (a camera driver gone wrong on both sides). The outcome
of every topic and kind goes to ~report (JSON), for docs/benchmarks.md.

Private parameters: ~nodes (the nodes under test), ~late_nodes ({name: command} started after
the samples and tested too), ~route_file, ~sample_time (s, default 20), ~end_after_result (nodes that end by design
once a follow_route result came: route_report; not counted as dead then), ~report (the JSON written), ~max_logs
(warnings and errors one node may log for one kind on one topic; default 5), ~startup_timeout
(s of wall time for the nodes to come up)."""
import copy
import json
import os
import subprocess
import sys
import time
import unittest

import rosgraph
import roslib.message
import rospy
import rostest
from route_follower.ros_graph import node_pid
from actionlib import SimpleActionClient
from ril_msgs.msg import FollowRouteAction, FollowRouteActionResult, FollowRouteGoal
from actionlib_msgs.msg import GoalStatus
from rosgraph_msgs.msg import Log

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from garbage import KINDS, garbage, stand_in  # noqa: E402

WARN_OR_WORSE = Log.WARN | Log.ERROR | Log.FATAL
# The stereo pair as its consumers pair it (one stamp on all four), and the name its outcomes go by.
STEREO = ["/stereo/left/image_raw", "/stereo/right/image_raw", "/stereo/left/camera_info", "/stereo/right/camera_info"]
PAIR = "stereo pair (%s)" % ", ".join(STEREO)
SETTLE = 0.3  # s of wall time after a kind for its last messages to be taken


class TopicGarbageTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("topic_garbage_test")
        cls.nodes = rospy.get_param("~nodes")
        cls.max_logs = rospy.get_param("~max_logs", 5)
        cls.master = rosgraph.Master(rospy.get_name())
        cls.end_after_result = rospy.get_param("~end_after_result", [])
        cls.logs = []
        cls.results = 0  # follow_route results seen (a garbage goal refused, or garbage)
        # /rosout, not /rosout_agg: rostest starts no rosout node
        rospy.Subscriber("/rosout", Log, lambda m: cls.logs.append((time.monotonic(), m)), queue_size=1000)
        rospy.Subscriber("/follow_route/result", FollowRouteActionResult, cls.on_result, queue_size=10)
        until = time.monotonic() + rospy.get_param("~startup_timeout", 120.0)
        while time.monotonic() < until and any(node_pid(n) is None for n in cls.nodes):
            time.sleep(0.5)
        cls.samples = cls.take_samples()
        cls.start_late_nodes()
        cls.pids = {n: node_pid(n) for n in cls.nodes}
        cls.outcomes = cls.run_garbage()
        for p in cls.late:
            p.terminate()
        report = rospy.get_param("~report")
        os.makedirs(os.path.dirname(report), exist_ok=True)
        with open(report, "w") as f:
            json.dump(cls.outcomes, f, indent=1)

    @classmethod
    def on_result(cls, _msg):
        cls.results += 1

    @classmethod
    def subscriptions(cls):
        """{topic: (type, [subscribing nodes under test])}."""
        _, subscribers, _ = cls.master.getSystemState()
        types = dict(cls.master.getTopicTypes())
        out = {}
        for topic, nodes in subscribers:
            mine = sorted(n for n in nodes if n in cls.nodes)
            if mine and topic in types and topic != "/rosout":
                out[topic] = (types[topic], mine)
        return out

    @classmethod
    def take_samples(cls):
        """{topic: its last message} while the stack walks ~route_file; the route then cancelled."""
        samples = {}
        client = SimpleActionClient("/follow_route", FollowRouteAction)
        client.wait_for_server()
        types = dict(cls.master.getTopicTypes())
        subs = []
        for topic, type_name in sorted(types.items()):
            msg_class = roslib.message.get_message_class(type_name)
            if msg_class is not None and topic != "/rosout":
                subs.append(rospy.Subscriber(topic, msg_class, lambda m, t=topic: samples.__setitem__(t, m), queue_size=1))
        with open(rospy.get_param("~route_file")) as f:
            client.send_goal(FollowRouteGoal(route_text=f.read()))
        time.sleep(rospy.get_param("~sample_time", 20.0))
        client.cancel_goal()
        until = time.monotonic() + 30.0
        while client.get_state() not in (GoalStatus.PREEMPTED, GoalStatus.ABORTED, GoalStatus.SUCCEEDED) and \
                time.monotonic() < until:
            time.sleep(0.1)
        for sub in subs:
            sub.unregister()
        time.sleep(2.0)  # the robot stops
        return samples

    @classmethod
    def start_late_nodes(cls):
        """~late_nodes ({name: command}, names relative): started after the samples, under test from then on
        (a route_report: the cancelled route's result ended the launch's)."""
        cls.late = []
        for name, command in sorted(rospy.get_param("~late_nodes", {}).items()):
            cls.late.append(subprocess.Popen(command.split() + ["__name:=" + name]))
            cls.nodes.append("/" + name)
        until = time.monotonic() + 60.0
        while time.monotonic() < until and any(node_pid(n) is None for n in cls.nodes):
            time.sleep(0.5)
        time.sleep(2.0)  # their subscriptions connect

    @classmethod
    def sample_of(cls, topic, type_name, msg_class):
        """The topic's sample, else another topic's of the same type, else a stand-in."""
        if topic in cls.samples:
            return cls.samples[topic]
        for other in sorted(cls.samples):
            if cls.samples[other]._type == type_name:
                return cls.samples[other]
        return stand_in(msg_class)

    @classmethod
    def run_garbage(cls):
        outcomes = []
        for topic, (type_name, subscribers) in sorted(cls.subscriptions().items()):
            msg_class = roslib.message.get_message_class(type_name)
            if msg_class is None:
                outcomes.append({"topic": topic, "type": type_name, "error": "unknown message type"})
                continue
            sample = cls.sample_of(topic, type_name, msg_class)
            pub = rospy.Publisher(topic, msg_class, queue_size=200)
            until = time.monotonic() + 3.0
            while pub.get_num_connections() < len(subscribers) and time.monotonic() < until:
                time.sleep(0.05)
            for kind in KINDS:
                outcomes.append(cls.send(topic, type_name, subscribers, [pub], kind, [sample]))
            pub.unregister()
        return outcomes + cls.run_stereo_garbage()

    @classmethod
    def run_stereo_garbage(cls):
        """Each kind on the four stereo topics together, the samples at the left image's stamp:
        every message of a kind published on all four before the next."""
        subs = cls.subscriptions()
        if not all(t in subs for t in STEREO):
            return [{"topic": PAIR, "type": "", "error": "not every stereo topic has a subscriber under test"}]
        samples = []
        for topic in STEREO:
            msg_class = roslib.message.get_message_class(subs[topic][0])
            samples.append(copy.deepcopy(cls.sample_of(topic, subs[topic][0], msg_class)))
        for sample in samples[1:]:
            sample.header.stamp = samples[0].header.stamp
        pubs = [rospy.Publisher(t, type(m), queue_size=200) for t, m in zip(STEREO, samples)]
        subscribers = sorted({n for t in STEREO for n in subs[t][1]})
        until = time.monotonic() + 3.0
        while any(p.get_num_connections() < len(subs[t][1]) for p, t in zip(pubs, STEREO)) and time.monotonic() < until:
            time.sleep(0.05)
        outcomes = [cls.send(PAIR, "sensor_msgs/Image, sensor_msgs/CameraInfo", subscribers, pubs, kind, samples)
                    for kind in KINDS]
        for p in pubs:
            p.unregister()
        return outcomes

    @classmethod
    def send(cls, topic, type_name, subscribers, pubs, kind, samples):
        """Each kind's messages made from samples[i] on pubs[i], the i-th message on every
        publisher before the next."""
        started = time.monotonic()
        batches = [garbage(kind, sample) for sample in samples]
        for messages in zip(*batches):
            try:
                for pub, msg in zip(pubs, messages):
                    pub.publish(msg)
            except rospy.ROSSerializationException as e:
                return {"topic": topic, "type": type_name, "kind": kind, "error": "not sent: %s" % str(e)[:200]}
            time.sleep(0.001 if kind == "burst" else 0.02)
        time.sleep(SETTLE)
        ended = time.monotonic()
        died = []
        for node in cls.nodes:
            pid = node_pid(node)
            if cls.pids[node] is None or (pid is None and node in cls.end_after_result and cls.results > 0):
                cls.pids[node] = None  # ended by design: its topics are tested while it ran
                continue
            if pid != cls.pids[node]:
                died.append(node)
                deadline = time.monotonic() + 30.0  # its respawn, for the next kinds
                while pid is None and time.monotonic() < deadline:
                    time.sleep(0.5)
                    pid = node_pid(node)
                cls.pids[node] = pid
        logged = {}
        for at, log in list(cls.logs):
            if started <= at <= ended and log.level & WARN_OR_WORSE and log.name in cls.nodes:
                logged.setdefault(log.name, []).append(log.msg)
        return {"topic": topic, "type": type_name, "kind": kind, "subscribers": subscribers, "sent": len(batches[0]),
                "died": died, "logs": {n: {"count": len(m), "first": m[0][:200]} for n, m in logged.items()}}

    def test_every_node_stays_up(self):
        deaths = ["%s on %s (%s): %s" % (o["kind"], o["topic"], o["type"], ", ".join(o["died"]))
                  for o in self.outcomes if o.get("died")]
        self.assertEqual(deaths, [], "nodes died of garbage:\n" + "\n".join(deaths))

    def test_garbage_is_logged_throttled(self):
        floods = ["%s on %s: %s logged %d (%s)" % (o["kind"], o["topic"], n, l["count"], l["first"])
                  for o in self.outcomes for n, l in o.get("logs", {}).items() if l["count"] > self.max_logs]
        self.assertEqual(floods, [], "more than %d warnings for one kind:\n%s" % (self.max_logs, "\n".join(floods)))

    def test_every_topic_got_every_kind(self):
        self.assertTrue(self.outcomes, "no topic found")
        unsent = ["%s %s: %s" % (o["topic"], o.get("kind", ""), o["error"]) for o in self.outcomes if "error" in o]
        self.assertEqual(unsent, [])
        topics = {o["topic"] for o in self.outcomes}
        for topic in ("/clock", "/tf", "/odom", "/stereo/left/image_raw", "/stereo/right/camera_info",
                      "/obstacle_grid", "/anchoring/anchors", PAIR):
            self.assertIn(topic, topics)


if __name__ == "__main__":
    rostest.rosrun("ril_system_tests", "topic_garbage", TopicGarbageTest)
