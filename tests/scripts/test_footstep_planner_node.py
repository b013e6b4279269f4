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
from nav_msgs.msg import OccupancyGrid, Path
from ril_msgs.msg import ExecutedStep, FootstepPlan, FootstepPlannerStatus, WalkingStatus
from ril_msgs.srv import PlanFootsteps

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import city_judge  # noqa: E402
from topic_store import keep  # noqa: E402

WAIT = 120.0       # s, wall time for the walk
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
        rospy.Subscriber("/walking_status", WalkingStatus, keep(cls, "walking"))
        rospy.Subscriber("/executed_steps", ExecutedStep, keep(cls, "executed", append=True))
        rospy.Subscriber("/footstep_planner/status", FootstepPlannerStatus, keep(cls, "statuses", append=True))
        rospy.Subscriber("/ground_truth/pose", PoseStamped,
                         keep(cls, "truth", convert=lambda m: (m.pose.position.x, m.pose.position.y), append=True))
        cls.plan_msg = cls.body_path = None
        rospy.Subscriber("/footstep_planner/plan", FootstepPlan, keep(cls, "plan_msg"))
        rospy.Subscriber("/footstep_planner/body_path", Path, keep(cls, "body_path"))
        cls.grid_pub = rospy.Publisher("/obstacle_grid", OccupancyGrid, queue_size=1, latch=True)
        cls.goal_pub = rospy.Publisher("/goal", PoseStamped, queue_size=1, latch=True)
        cls.tf = tf2_ros.Buffer()
        cls.tf_listener = tf2_ros.TransformListener(cls.tf)
        rospy.wait_for_service("/footstep_planner/plan_footsteps", 60)
        cls.plan = rospy.ServiceProxy("/footstep_planner/plan_footsteps", PlanFootsteps)
        cls.o3 = city_judge.city().obstacles["O3"]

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
        """An obstacle grid in odom, 3 m x 2 m around the street, with what the cameras would
        have seen there: O3's box and the fronts of the buildings along the street (their
        footprints, axis-aligned in this city)."""
        x0, y0 = to_odom(3.7, 3.0)
        grid = OccupancyGrid()
        grid.header.frame_id = "odom"
        grid.header.stamp = rospy.Time.now()
        grid.info.resolution = RES
        grid.info.width, grid.info.height = int(3.0 / RES), int(2.0 / RES)
        grid.info.origin.position.x, grid.info.origin.position.y = x0, y0
        grid.info.origin.orientation.w = 1.0
        boxes = [self.o3.box] + [(b.lo[0], b.lo[1], b.hi[0], b.hi[1]) for b in city_judge.city().buildings]
        data = [0] * (grid.info.width * grid.info.height)
        for xmin, ymin, xmax, ymax in boxes:
            (ax, ay), (bx, by) = to_odom(xmin, ymin), to_odom(xmax, ymax)
            lo_x, hi_x, lo_y, hi_y = min(ax, bx), max(ax, bx), min(ay, by), max(ay, by)
            for iy in range(max(0, int((lo_y - y0) / RES) - 1), min(grid.info.height, int((hi_y - y0) / RES) + 2)):
                for ix in range(max(0, int((lo_x - x0) / RES) - 1), min(grid.info.width, int((hi_x - x0) / RES) + 2)):
                    cx, cy = x0 + (ix + 0.5) * RES, y0 + (iy + 0.5) * RES
                    # a cell holding any part of the box is occupied
                    if lo_x - RES / 2 <= cx <= hi_x + RES / 2 and lo_y - RES / 2 <= cy <= hi_y + RES / 2:
                        data[iy * grid.info.width + ix] = 100
        grid.data = data
        return grid

    def plan_when_ready(self, goal):
        """Plans and executes, again while the walking controller is not ready (the state
        estimator calibrates its first 6.5 s of sim time, the robot standing), as the route
        follower does."""
        deadline = time.time() + WAIT
        answer = self.plan(goal=goal, execute=True)
        while answer.status.status == FootstepPlannerStatus.NO_MAP and time.time() < deadline:
            time.sleep(0.5)
            answer = self.plan(goal=goal, execute=True)
        return answer

    def test_replans_around_an_obstacle_that_appears(self):
        to_odom, to_world, odom_yaw = self.world_to_odom()
        self.tf.lookup_transform("odom", "l_sole", rospy.Time(0), rospy.Duration(30))
        # Through O3 to the far side of it: with an empty map the plan goes straight through.
        gx, gy = to_odom(5.8, 4.0)
        goal = PoseStamped()
        goal.header.frame_id = "odom"
        goal.pose.position.x, goal.pose.position.y = gx, gy
        goal.pose.orientation.z, goal.pose.orientation.w = math.sin(odom_yaw / 2), math.cos(odom_yaw / 2)
        answer = self.plan_when_ready(goal)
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
            self.assertTrue(done, "the walk did not end: %s; %d steps executed; statuses: %s" % (
                self.walking, len(self.executed), [(st.trigger, st.status, st.replace_from, st.steps) for st in self.statuses]))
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

    def test_zy_a_goal_on_the_topic_is_walked_and_its_plan_and_body_path_published(self):
        """The goal as a geometry_msgs/PoseStamped topic (after the re-planning test the robot
        stands at (5.8, 4.0) facing east): 0.6 m on, into crossroads I(3,2)."""
        to_odom, to_world, odom_yaw = self.world_to_odom()
        with self.cond:
            statuses_before, executed_before = len(self.statuses), len(self.executed)
        gx, gy = to_odom(6.4, 4.0)
        goal = PoseStamped()
        goal.header.frame_id = "odom"
        goal.pose.position.x, goal.pose.position.y = gx, gy
        goal.pose.orientation.z, goal.pose.orientation.w = math.sin(odom_yaw / 2), math.cos(odom_yaw / 2)
        self.goal_pub.publish(goal)
        with self.cond:
            self.assertTrue(self.cond.wait_for(lambda: any(st.trigger == "goal" for st in self.statuses[statuses_before:]),
                                               60), "no plan for the goal topic")
            status = next(st for st in self.statuses[statuses_before:] if st.trigger == "goal")
            self.assertEqual(status.status, FootstepPlannerStatus.SOLVED, status.reason)
        time.sleep(2.0)
        with self.cond:
            done = self.cond.wait_for(lambda: self.walking is not None and self.walking.state == WalkingStatus.STANDING
                                      and len(self.executed) > executed_before, WAIT)
            self.assertTrue(done, "the walk to the topic's goal did not end: %s" % self.walking)
            plan, body_path, end = self.plan_msg, self.body_path, self.truth[-1]
        self.assertLess(math.hypot(end[0] - 6.4, end[1] - 4.0), 0.12, "ended at %s, goal (6.4, 4.0)" % (end,))
        # The latched plan ends with the feet standing at the goal; the body path leads to it.
        self.assertIsNotNone(plan)
        self.assertGreaterEqual(len(plan.steps), 2)
        mid = ((plan.steps[-1].x + plan.steps[-2].x) / 2, (plan.steps[-1].y + plan.steps[-2].y) / 2)
        self.assertLess(math.hypot(mid[0] - gx, mid[1] - gy), 0.05, "the plan ends at %s, goal %s" % (mid, (gx, gy)))
        self.assertIsNotNone(body_path)
        self.assertEqual(body_path.header.frame_id, "odom")
        last = body_path.poses[-1].pose.position
        self.assertLess(math.hypot(last.x - gx, last.y - gy), 0.05, "the body path ends at (%.2f, %.2f)" % (last.x, last.y))

    def test_zz_a_map_changing_at_40_hz_never_stops_the_node(self):
        """humanoid_navigation's users report its planner crashing on a map that changes while
        it plans: grids at 40 Hz (some malformed) while plans are asked for."""
        import random
        rng = random.Random(7)
        goal = PoseStamped()
        goal.header.frame_id = "odom"
        goal.pose.orientation.w = 1.0
        stop = threading.Event()
        sent = [0]

        def hammer():  # 40 Hz of wall time, however fast sim time runs
            while not stop.is_set() and not rospy.is_shutdown():
                g = OccupancyGrid()
                g.header.frame_id = "odom"
                g.header.stamp = rospy.Time.now()
                g.info.resolution = 0.02
                g.info.width, g.info.height = rng.randint(10, 150), rng.randint(10, 150)
                g.info.origin.position.x, g.info.origin.position.y = rng.uniform(-2, 0), rng.uniform(-2, 0)
                g.info.origin.orientation.w = 1.0
                n = g.info.width * g.info.height
                g.data = [100 if rng.random() < 0.02 else 0 for _ in range(n)]
                kind = sent[0] % 10
                if kind == 3:
                    g.data = g.data[:-5]               # data shorter than the size says
                elif kind == 6:
                    g.info.origin.orientation.z, g.info.origin.orientation.w = 0.38, 0.92  # rotated
                elif kind == 8:
                    g.info.resolution = 0.0
                self.grid_pub.publish(g)
                sent[0] += 1
                time.sleep(1.0 / 40)

        thread = threading.Thread(target=hammer)
        thread.start()
        answers = 0
        try:
            deadline = time.time() + 10.0
            while time.time() < deadline:
                goal.pose.position.x = rng.uniform(-0.5, 0.5)
                goal.pose.position.y = rng.uniform(-0.5, 0.5)
                answer = self.plan(goal=goal, execute=False)
                self.assertIn(answer.status.status, range(0, 7))
                answers += 1
        finally:
            stop.set()
            thread.join()
        self.assertGreater(sent[0], 200)
        self.assertGreater(answers, 5)
        rospy.wait_for_service("/footstep_planner/plan_footsteps", 5.0)  # still there


if __name__ == "__main__":
    rostest.rosrun("ril_system_tests", "footstep_planner_node", FootstepPlannerNodeTest)
