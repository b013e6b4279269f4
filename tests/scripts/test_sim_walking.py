#!/usr/bin/python3
"""rostest: footstep plans walked through sim_node's ROS interface."""
import math
import os
import sys
import threading
import time
import unittest

import rospy
import rostest
from geometry_msgs.msg import PoseStamped
from ril_msgs.msg import ExecutedStep, Footstep, FootstepPlan, WalkingStatus
from ril_msgs.srv import ExecutePlan
from std_srvs.srv import Empty, Trigger

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from topic_store import keep  # noqa: E402

WAIT = 120.0  # s, wall time
STEP = 0.06   # m forward per step, inside step_limits.yaml's max_forward (0.08)
HALF_GAP = 0.05  # m, each sole's distance from the middle (standing_separation / 2)


def straight_plan(pairs, x0=0.0):
    """Left and right soles forward by STEP each step, from standing at x0 in odom."""
    steps, x = [], x0
    for k in range(2 * pairs):
        x += STEP
        foot = Footstep.LEFT if k % 2 == 0 else Footstep.RIGHT
        steps.append(Footstep(foot=foot, x=x, y=HALF_GAP if foot == Footstep.LEFT else -HALF_GAP,
                              yaw=0.0, duration=0.6))
    return FootstepPlan(steps=steps, replace_from=-1)


class SimWalkingTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("sim_walking_test")
        cls.cond = threading.Condition()
        cls.status = None
        cls.executed = []
        cls.truth = None
        rospy.Subscriber("/walking_status", WalkingStatus, keep(cls, "status"))
        rospy.Subscriber("/executed_steps", ExecutedStep, keep(cls, "executed", append=True))
        rospy.Subscriber("/ground_truth/pose", PoseStamped, keep(cls, "truth"))
        rospy.wait_for_service("/sim/execute_plan", WAIT)
        cls.execute = rospy.ServiceProxy("/sim/execute_plan", ExecutePlan)
        cls.stop = rospy.ServiceProxy("/sim/stop_walking", Trigger)
        cls.reset = rospy.ServiceProxy("/sim/reset", Empty)

    def wait_state(self, state, after=rospy.Time(0)):
        with self.cond:
            ok = self.cond.wait_for(lambda: self.status is not None and self.status.state == state
                                    and self.status.header.stamp > after, WAIT)
        self.assertTrue(ok, "walking state %d never came" % state)

    def fresh(self):
        """Resets the simulation and forgets what was said before it (in flight included)."""
        self.reset()
        time.sleep(0.5)  # wall time: the reset sends sim time back
        cls = type(self)  # the callbacks write the class's attributes
        with cls.cond:
            cls.executed = []
            cls.status = None

    def execute_when_ready(self, plan):
        """The plan to the controller, again while it answers not ready (its first 6.5 s of sim
        time the state estimator calibrates, the robot standing), as the footstep planner does."""
        deadline = time.time() + WAIT
        reply = self.execute(plan=plan)
        while not reply.ready and time.time() < deadline:
            time.sleep(0.2)
            reply = self.execute(plan=plan)
        self.assertTrue(reply.ready, "the controller never got ready: " + reply.message)
        return reply

    def test_walks_a_straight_plan_and_reports_every_step(self):
        self.fresh()
        plan = straight_plan(4)
        reply = self.execute_when_ready(plan)
        self.assertTrue(reply.accepted, reply.message)
        started = rospy.Time.now()
        self.wait_state(WalkingStatus.WALKING, started)
        self.wait_state(WalkingStatus.STANDING, started + rospy.Duration(1.0))
        with self.cond:
            steps = [e for e in self.executed if e.index < len(plan.steps)]
            truth = self.truth.pose.position
        self.assertEqual([e.index for e in steps], list(range(len(plan.steps))))
        for e in steps:
            error = math.hypot(e.x - e.commanded.x, e.y - e.commanded.y)
            self.assertLess(error, 0.03, "step %d landed %.3f m off" % (e.index, error))
            self.assertLess(abs(e.yaw - e.commanded.yaw), math.radians(5))
        self.assertAlmostEqual(truth.x, len(plan.steps) * STEP, delta=0.05)  # the base went along
        self.assertEqual(self.status.fall_reason, "")

    def test_refuses_an_infeasible_step_and_keeps_standing(self):
        self.fresh()
        plan = straight_plan(2)
        plan.steps[2].x += 0.3  # step 2 is far too long
        reply = self.execute_when_ready(plan)
        self.assertFalse(reply.accepted)
        self.assertEqual(reply.step, 2)
        self.assertEqual(reply.limit, "max_forward")
        self.assertIn("step 2", reply.message)
        time.sleep(2.0)
        with self.cond:
            self.assertEqual(self.status.state, WalkingStatus.STANDING)
            self.assertIn("max_forward", self.status.last_plan_result)
            self.assertEqual(self.executed, [])
        bad = straight_plan(1)
        bad.steps[0].foot = 7
        self.assertFalse(self.execute(plan=bad).accepted)

    def test_stop_request_ends_the_walk_standing(self):
        self.fresh()
        self.assertTrue(self.execute_when_ready(straight_plan(10)).accepted)
        started = rospy.Time.now()
        self.wait_state(WalkingStatus.WALKING, started)
        self.assertTrue(self.stop().success)
        self.wait_state(WalkingStatus.STANDING, started + rospy.Duration(0.5))
        with self.cond:
            done = len(self.executed)
        self.assertLess(done, 20)  # it did not walk the whole plan


if __name__ == "__main__":
    rostest.rosrun("ril_system_tests", "sim_walking", SimWalkingTest)
