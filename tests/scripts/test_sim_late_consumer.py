#!/usr/bin/python3
"""rostest: a lock-step consumer subscribing after the first frame still gets it and the
simulation goes on once it acknowledges."""
import threading
import time
import unittest

import rospy
import rostest
from ril_msgs.msg import FrameAck
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import CameraInfo, Image

WAIT = 30.0  # s, wall time


class LateConsumerTest(unittest.TestCase):
    def test_late_subscriber_gets_the_held_frame(self):
        rospy.init_node("late_consumer")
        cond = threading.Condition()
        seen = set()  # (topic, stamp ns)
        clock = []

        def on_stamped(msg, topic):
            with cond:
                seen.add((topic, msg.header.stamp.to_nsec()))
                cond.notify_all()

        def on_clock(msg):
            with cond:
                clock.append(msg.clock.to_nsec())
                cond.notify_all()

        rospy.Subscriber("/clock", Clock, on_clock)
        # Once the simulator is up, it holds at its first frame, sent to nobody.
        rospy.wait_for_service("/sim/reset", WAIT)
        time.sleep(2.0)
        with cond:
            self.assertTrue(all(t == 0 for t in clock), "time went on without an acknowledgement")
        topics = ["/stereo/%s/%s" % (side, kind) for side in ("left", "right")
                  for kind in ("image_raw", "camera_info")]
        for topic in topics:
            rospy.Subscriber(topic, Image if topic.endswith("image_raw") else CameraInfo,
                             on_stamped, topic)
        with cond:
            got = cond.wait_for(lambda: all((t, 0) in seen for t in topics), WAIT)
            self.assertTrue(got, "frame 0 not received on %s" % sorted(t for t in topics if (t, 0) not in seen))
        ack = rospy.Publisher("/late_consumer/frame_ack", FrameAck, queue_size=10, latch=True)
        ack.publish(FrameAck(stamp=rospy.Time(0, 0), consumer="late_consumer"))
        with cond:
            got = cond.wait_for(lambda: all((t, 100000000) in seen for t in topics), WAIT)
            self.assertTrue(got, "no frame at 0.1 s after acknowledging frame 0")


if __name__ == "__main__":
    rostest.rosrun("ril_system_tests", "sim_late_consumer", LateConsumerTest)
