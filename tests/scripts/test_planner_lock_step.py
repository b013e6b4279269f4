#!/usr/bin/python3
"""rostest: lock-stepped, footstep_planner_node acknowledges a frame only once everything of that
frame is in (its obstacle grid, the walking status of its stamp and every executed step that
status counts), so that a loaded machine, on which one topic's message comes late, gives the
same run as a quiet one."""
import threading
import time
import unittest

import rospy
import rostest
from nav_msgs.msg import OccupancyGrid
from ril_msgs.msg import ExecutedStep, FrameAck, WalkingStatus
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import CameraInfo

QUIET = 1.0  # s of wall time in which no acknowledgement may come


class PlannerLockStepTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("planner_lock_step_test")
        cls.cond = threading.Condition()
        cls.acks = []
        cls.clock_pub = rospy.Publisher("/clock", Clock, queue_size=1, latch=True)
        cls.info_pub = rospy.Publisher("/stereo/left/camera_info", CameraInfo, queue_size=10)
        cls.grid_pub = rospy.Publisher("/obstacle_grid", OccupancyGrid, queue_size=1)
        cls.status_pub = rospy.Publisher("/walking_status", WalkingStatus, queue_size=10)
        cls.executed_pub = rospy.Publisher("/executed_steps", ExecutedStep, queue_size=10)
        cls.ack_sub = rospy.Subscriber("/footstep_planner/frame_ack", FrameAck, cls.on_ack)
        # Wall time: sim time stands still until the test publishes /clock.
        deadline = time.monotonic() + 60
        for name, connected in [(p.name, p.get_num_connections) for p in
                                (cls.info_pub, cls.grid_pub, cls.status_pub, cls.executed_pub)] + \
                [(cls.ack_sub.name, cls.ack_sub.get_num_connections)]:
            while connected() == 0:
                assert time.monotonic() < deadline, "the planner is not connected to " + name
                time.sleep(0.05)

    @classmethod
    def on_ack(cls, msg):
        with cls.cond:
            cls.acks.append(msg.stamp)
            cls.cond.notify_all()

    def publish_clock(self, t):
        self.clock_pub.publish(Clock(clock=t))

    def frame(self, t):
        info = CameraInfo()
        info.header.stamp = t
        self.info_pub.publish(info)

    def grid(self, t):
        g = OccupancyGrid()
        g.header.stamp = t
        g.header.frame_id = "odom"
        g.info.resolution = 0.05
        g.info.width = g.info.height = 20
        g.info.origin.orientation.w = 1.0
        g.data = [0] * 400
        self.grid_pub.publish(g)

    def status(self, t, executed):
        s = WalkingStatus()
        s.header.stamp = t
        s.state = WalkingStatus.STANDING
        s.current_step = -1
        s.executed_steps = executed
        self.status_pub.publish(s)

    def executed_step(self, index):
        e = ExecutedStep()
        e.index = index
        self.executed_pub.publish(e)

    def acknowledged(self, t, wait):
        with self.cond:
            self.cond.wait_for(lambda: t in self.acks, timeout=wait)
            return t in self.acks

    def test_a_frame_is_acknowledged_only_once_its_grid_status_and_steps_are_in(self):
        t1 = rospy.Time(10, 0)
        self.publish_clock(t1)
        self.frame(t1)
        self.grid(t1)
        self.status(rospy.Time(9, 990000000), 0)  # the state period's, before the frame
        self.assertFalse(self.acknowledged(t1, QUIET), "acknowledged without the walking status of the frame's stamp")
        self.status(t1, 2)
        self.executed_step(0)
        self.assertFalse(self.acknowledged(t1, QUIET), "acknowledged with one executed step of the two the status counts")
        self.executed_step(1)
        self.assertTrue(self.acknowledged(t1, 10.0), "not acknowledged with everything of the frame in")

        t2 = rospy.Time(10, 100000000)
        self.publish_clock(t2)
        self.frame(t2)
        self.status(t2, 2)
        self.assertFalse(self.acknowledged(t2, QUIET), "acknowledged without the frame's obstacle grid")
        self.grid(t2)
        self.assertTrue(self.acknowledged(t2, 10.0), "not acknowledged once the grid came")


if __name__ == "__main__":
    rostest.rosrun("ril_system_tests", "footstep_planner_lock_step", PlannerLockStepTest)
