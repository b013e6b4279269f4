#!/usr/bin/python3
"""rostest: anchoring_node on sim_node's stereo pair, lock-stepped.

The robot stands on street y=1 of the miniature city, turned 0.4 rad to the right, KarStadt's
logo (facade centre at (1.0, 1.455, 0.495) in world, CITY.md) ahead on its right. The route
says "KarStadt on the RIGHT" (LM1). The node must acknowledge every frame (the simulator goes on),
anchor KarStadt where it is (tf frame, Anchors), ground LM1 in it, publish its percepts and
answer "is KarStadt visible on the RIGHT?".
"""
import math
import os
import sys
import threading
import time
import unittest

import rospy
import rostest
import tf2_ros
from ril_msgs.msg import (Anchor, Anchors, FrameAck, LandmarkRef, Percepts, SpatialRelation,
                          SymbolicAction, SymbolicRoute)
from ril_msgs.srv import QueryLandmark
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import Image
from std_srvs.srv import Empty

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from topic_store import keep  # noqa: E402

WAIT = 60.0  # s, wall time
KARSTADT = (1.0, 1.455, 0.495)  # facade centre, world frame


def karstadt_on_the_right():
    """The symbolic route of '$PASS(KarStadt, RIGHT)': 1-!VIEW(x,p1);;LOC(p1,RIGHT(LM1,rsys1))."""
    lm = LandmarkRef(id="LM1", name="KarStadt", feature_class="Symbol", definite=True,
                     appearance_model="karstadt")
    rel = SpatialRelation(relation="LOC", relation_class="location", region="RIGHT", subject="p1",
                          landmark_ids=["LM1"], reference_system="rsys1")
    action = SymbolicAction(segment=1, action="VIEW", variables=["x", "p1"], relations=[rel],
                            landmarks=[lm], direction="RIGHT", command="PASS")
    route = SymbolicRoute(language="ril", actions=[action], executable=True, segment_count=1)
    route.header.stamp = rospy.Time(1)
    return route


class AnchoringNodeTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("anchoring_node_test")
        cls.cond = threading.Condition()
        cls.anchors = None
        cls.percepts = None
        cls.acks = []
        cls.images = set()
        cls.clock = 0.0
        rospy.Subscriber("/anchoring/anchors", Anchors, keep(cls, "anchors"))
        rospy.Subscriber("/anchoring/percepts", Percepts, keep(cls, "percepts"))
        rospy.Subscriber("/anchoring/frame_ack", FrameAck, keep(cls, "acks", append=True))
        rospy.Subscriber("/stereo/left/image_raw", Image, cls.on_image)
        rospy.Subscriber("/clock", Clock, keep(cls, "clock", convert=lambda m: m.clock.to_sec()))
        cls.tf = tf2_ros.Buffer(rospy.Duration(60.0))
        cls.listener = tf2_ros.TransformListener(cls.tf)
        cls.route_pub = rospy.Publisher("/ril/symbolic_route", SymbolicRoute, queue_size=1, latch=True)
        rospy.wait_for_service("/anchoring/query_landmark", WAIT)
        rospy.wait_for_service("/sim/reset", WAIT)
        cls.query = rospy.ServiceProxy("/anchoring/query_landmark", QueryLandmark)
        cls.route_pub.publish(karstadt_on_the_right())
        time.sleep(1.0)  # wall time (sim time holds): let the subscriptions connect
        # The simulator held its first frame before the node subscribed (image_transport does
        # not keep it): start again from time 0 now that everyone listens.
        rospy.ServiceProxy("/sim/reset", Empty)()
        with cls.cond:
            ok = cls.cond.wait_for(lambda: cls.clock >= 3.0, WAIT)
        assert ok, "sim time did not reach 3 s: frames not acknowledged"

    @classmethod
    def on_image(cls, msg):
        with cls.cond:
            cls.images.add(msg.header.stamp.to_nsec())

    def karstadt(self):
        with self.cond:
            msg = self.anchors
        self.assertIsNotNone(msg, "no Anchors message")
        ks = [a for a in msg.anchors if a.name == "KarStadt"]
        self.assertEqual(len(ks), 1, [a.name for a in msg.anchors])
        return msg, ks[0]

    def test_1_every_frame_is_acknowledged_in_lock_step(self):
        with self.cond:
            acks = list(self.acks)
            images = set(self.images)
            clock = self.clock
        self.assertGreaterEqual(clock, 3.0)
        stamps = sorted({a.stamp.to_nsec() for a in acks if a.stamp.to_nsec() > 0})
        self.assertGreaterEqual(len(stamps), 25)
        self.assertTrue(all(a.consumer == "/anchoring" for a in acks), {a.consumer for a in acks})
        # Frames 0.1 s apart, none skipped, each one an image the simulator published.
        self.assertEqual({b - a for a, b in zip(stamps, stamps[1:])}, {100000000})
        self.assertTrue(set(stamps) <= images | {0})

    def test_2_karstadt_is_anchored_where_it_is_with_its_tf_frame(self):
        msg, k = self.karstadt()
        self.assertEqual(msg.header.frame_id, "odom")
        self.assertIn(k.state, (Anchor.FOUND, Anchor.TRACKED, Anchor.REACQUIRED))
        self.assertGreater(k.observations, 10)
        self.assertGreater(k.confidence, 0.8)
        self.assertEqual(k.symbol, "LM1", "the route's KarStadt grounded in the anchor")
        self.assertEqual(k.side, "RIGHT")
        world = self.tf.lookup_transform("world", k.frame_id, msg.header.stamp, rospy.Duration(WAIT))
        p = world.transform.translation
        err = math.dist((p.x, p.y, p.z), KARSTADT)
        rospy.loginfo("KarStadt anchored at (%.3f, %.3f, %.3f) in world, %.1f mm off", p.x, p.y, p.z, 1000 * err)
        self.assertLess(err, 0.05)
        # The anchor's own position (odom) is its tf frame's.
        odom = self.tf.lookup_transform("odom", k.frame_id, msg.header.stamp, rospy.Duration(WAIT))
        q = odom.transform.translation
        self.assertLess(math.dist((q.x, q.y, q.z), tuple(k.position)), 1e-6)
        self.assertEqual(len(k.signature), len(k.quality_names))
        self.assertGreater(k.signature[k.quality_names.index("sift_matches")], 12)

    def test_3_query_for_a_landmark_on_a_side(self):
        right = self.query(landmark="KarStadt", side="RIGHT")
        self.assertTrue(right.visible, right.message)
        self.assertEqual(right.anchor.name, "KarStadt")
        self.assertGreater(right.confidence, 0.5)
        left = self.query(landmark="KarStadt", side="LEFT")
        self.assertFalse(left.visible)
        self.assertIn("RIGHT", left.message)
        by_symbol = self.query(landmark="LM1", side="right")
        self.assertTrue(by_symbol.visible, by_symbol.message)
        self.assertFalse(self.query(landmark="Saturn", side="").visible)
        bad = self.query(landmark="KarStadt", side="UP")
        self.assertFalse(bad.visible)
        self.assertIn("UP", bad.message)

    def test_4_percepts_of_the_frame(self):
        with self.cond:
            msg = self.percepts
        self.assertIsNotNone(msg)
        self.assertEqual(msg.header.frame_id, "odom", "percepts at %.3f s not located in odom" % msg.header.stamp.to_sec())
        names = [p.name for p in msg.percepts if not p.weak]
        self.assertIn("KarStadt", names)
        k = [p for p in msg.percepts if p.name == "KarStadt" and not p.weak][0]
        self.assertTrue(k.localised)
        self.assertEqual(k.side, "RIGHT")
        self.assertEqual(k.quality_names[:3], ["hue_correlation", "sift_matches", "size_m"])
        self.assertGreater(k.knoxel[1], 12)
        self.assertLess(k.distance, 1.2)
        self.assertGreater(msg.processing_ms, 0.0)


if __name__ == "__main__":
    rostest.rosrun("ril_system_tests", "anchoring_node", AnchoringNodeTest)
