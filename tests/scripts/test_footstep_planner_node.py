#!/usr/bin/python3
"""rostest: footstep_planner_node plans, hands the plan to the walking controller, and re-plans
around an obstacle that appears on the plan; judged with the simulator's ground truth and the
world file (tests/scripts/city_judge.py)."""
import math
import os
import sys
import threading
import time
import unittest

import rospy
import rostest
import tf2_ros
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import OccupancyGrid
from ril_msgs.msg import ExecutedStep, FootstepPlannerStatus, WalkingStatus
from ril_msgs.srv import PlanFootsteps

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import city_judge  # noqa: E402

WAIT = 240.0       # s, wall time for the walk
RES = 0.02         # m, cells of the test's obstacle grid
SOLE_FRONT = 0.02  # m, the foot's middle ahead of the sole frame (step_limits.yaml)


def yaw_of(q):
    return math.atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z))


class FootstepPlannerNodeTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("footstep_planner_test")
        cls.cond = threading.Condition()
        cls.walking = None
        cls.executed = []
        cls.statuses = []
        cls.truth = []
        rospy.Subscriber("/walking_status", WalkingStatus, cls.on_walking)
        rospy.Subscriber("/executed_steps", ExecutedStep, cls.on_step)
        rospy.Subscriber("/footstep_planner/status", FootstepPlannerStatus, cls.on_status)
        rospy.Subscriber("/ground_truth/pose", PoseStamped, cls.on_truth)
        cls.grid_pub = rospy.Publisher("/obstacle_grid", OccupancyGrid, queue_size=1, latch=True)
        cls.tf = tf2_ros.Buffer()
        cls.tf_listener = tf2_ros.TransformListener(cls.tf)
        rospy.wait_for_service("/footstep_planner/plan_footsteps", 60)
        cls.plan = rospy.ServiceProxy("/footstep_planner/plan_footsteps", PlanFootsteps)
        cls.o3 = city_judge.city().obstacles["O3"]

    @classmethod
    def on_walking(cls, msg):
        with cls.cond:
            cls.walking = msg
            cls.cond.notify_all()

    @classmethod
    def on_step(cls, msg):
        with cls.cond:
            cls.executed.append(msg)
            cls.cond.notify_all()

    @classmethod
    def on_status(cls, msg):
        with cls.cond:
            cls.statuses.append(msg)
            cls.cond.notify_all()

    @classmethod
    def on_truth(cls, msg):
        with cls.cond:
            cls.truth.append((msg.pose.position.x, msg.pose.position.y))

    def world_to_odom(self):
        """(x, y, yaw) of the world origin in odom, and the inverse map of points."""
        t = self.tf.lookup_transform("odom", "world", rospy.Time(0), rospy.Duration(30)).transform
        yaw = yaw_of(t.rotation)
        c, s = math.cos(yaw), math.sin(yaw)
        to_odom = lambda x, y: (t.translation.x + c * x - s * y, t.translation.y + s * x + c * y)
        to_world = lambda x, y: (c * (x - t.translation.x) + s * (y - t.translation.y),
                                 -s * (x - t.translation.x) + c * (y - t.translation.y))
        return to_odom, to_world, yaw

    def grid_with_o3(self, to_odom):
        """An obstacle grid in odom, 3 m x 2 m around the street, with O3's box occupied."""
        x0, y0 = to_odom(3.7, 3.0)
        grid = OccupancyGrid()
        grid.header.frame_id = "odom"
        grid.header.stamp = rospy.Time.now()
        grid.info.resolution = RES
        grid.info.width, grid.info.height = int(3.0 / RES), int(2.0 / RES)
        grid.info.origin.position.x, grid.info.origin.position.y = x0, y0
        grid.info.origin.orientation.w = 1.0
        xmin, ymin, xmax, ymax = self.o3.box
        (ax, ay), (bx, by) = to_odom(xmin, ymin), to_odom(xmax, ymax)
        data = [0] * (grid.info.width * grid.info.height)
        for iy in range(grid.info.height):
            for ix in range(grid.info.width):
                cx, cy = x0 + (ix + 0.5) * RES, y0 + (iy + 0.5) * RES
                # a cell holding any part of the box is occupied
                if min(ax, bx) - RES / 2 <= cx <= max(ax, bx) + RES / 2 and min(ay, by) - RES / 2 <= cy <= max(ay, by) + RES / 2:
                    data[iy * grid.info.width + ix] = 100
        grid.data = data
        return grid

    def test_replans_around_an_obstacle_that_appears(self):
        to_odom, to_world, odom_yaw = self.world_to_odom()
        self.tf.lookup_transform("odom", "l_sole", rospy.Time(0), rospy.Duration(30))
        # Through O3 to the far side of it: with an empty map the plan goes straight through.
        gx, gy = to_odom(5.8, 4.0)
        goal = PoseStamped()
        goal.header.frame_id = "odom"
        goal.pose.position.x, goal.pose.position.y = gx, gy
        goal.pose.orientation.z, goal.pose.orientation.w = math.sin(odom_yaw / 2), math.cos(odom_yaw / 2)
        answer = self.plan(goal=goal, execute=True)
        self.assertEqual(answer.status.status, FootstepPlannerStatus.SOLVED, answer.status.reason)
        first = [(s.x, s.y) for s in answer.plan.steps]
        through = [p for p in first if abs(to_world(*p)[1] - 4.0) < 0.1 and abs(to_world(*p)[0] - 5.0) < 0.2]
        self.assertTrue(through, "the first plan (empty map) should lead through O3's place")
        # O3 appears once the robot has made a few steps.
        with self.cond:
            self.assertTrue(self.cond.wait_for(lambda: len(self.executed) >= 3, WAIT), "the robot did not walk")
            executed_before = len(self.executed)
        self.grid_pub.publish(self.grid_with_o3(to_odom))
        with self.cond:
            self.assertTrue(self.cond.wait_for(lambda: any(s.trigger == "map" for s in self.statuses), 60),
                            "no re-plan after O3 appeared")
            replan = next(s for s in self.statuses if s.trigger == "map")
        self.assertEqual(replan.status, FootstepPlannerStatus.SOLVED, replan.reason)
        self.assertGreaterEqual(replan.replace_from, executed_before, "re-planned from a step already made")
        # The walk ends standing at the goal.
        time.sleep(2.0)
        with self.cond:
            done = self.cond.wait_for(lambda: self.walking is not None and self.walking.state == WalkingStatus.STANDING
                                      and len(self.executed) > executed_before + 4, WAIT)
            self.assertTrue(done, "the walk did not end")
            self.assertNotEqual(self.walking.state, WalkingStatus.FALLEN, self.walking.fall_reason)
            steps = list(self.executed)
            path = list(self.truth)
        # Judged on the world: no sole on O3 (or any solid), the body path clear of O3, at the goal.
        soles = []
        for s in steps:
            x, y = to_world(s.x, s.y)
            yaw = s.yaw - odom_yaw
            soles.append(city_judge.sole_polygon(x + SOLE_FRONT * math.cos(yaw), y + SOLE_FRONT * math.sin(yaw), yaw))
        self.assertEqual(city_judge.collisions(soles), [], "a sole touched a solid")
        near_o3 = [c for c in city_judge.collisions(path[::10]) if c.owner == "obstacle_O3"]
        self.assertEqual(near_o3, [], "the body came within %.2f m of O3" % city_judge.ROBOT_RADIUS)
        end = path[-1]
        self.assertLess(math.hypot(end[0] - 5.8, end[1] - 4.0), 0.12, "ended at %s, goal (5.8, 4.0)" % (end,))


if __name__ == "__main__":
    rostest.rosrun("ril_system_tests", "footstep_planner_node", FootstepPlannerNodeTest)
