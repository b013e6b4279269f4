"""The follow_route action's client that sees a route through a respawn of route_follower_node:
a respawned server does not know the goal (actionlib marks it LOST), so it is sent again with
`resume`, and the new follower goes on from the progress the last one left (its ~progress)."""
import threading
import time

import actionlib
import rospy
from actionlib.simple_action_client import SimpleGoalState
from actionlib_msgs.msg import GoalStatus
from ril_msgs.msg import FollowRouteAction, FollowRouteGoal


class Outcome:
    """How a route ended: the action's result (None if none came), its final goal state, the
    times the goal was sent again to a respawned follower, and whether it ended in time."""

    def __init__(self, result, state, resumes, finished):
        self.result, self.state, self.resumes, self.finished = result, state, resumes, finished


class RouteClient:
    def __init__(self, action="follow_route", max_resumes=5, server_wait=30.0):
        """max_resumes: goals lost one after the other before giving up (a follower that dies at
        every start); server_wait: s of wall time for a respawned server."""
        self.client = actionlib.SimpleActionClient(action, FollowRouteAction)
        self.max_resumes = max_resumes
        self.server_wait = server_wait
        self._done = threading.Event()
        self._state = None

    def wait_for_server(self, timeout=None):
        """True once the server answers; timeout in s of ROS time (None: for ever)."""
        return self.client.wait_for_server(rospy.Duration(timeout) if timeout else rospy.Duration())

    def follow(self, goal, feedback_cb=None, timeout=0.0):
        """Sends `goal` (a FollowRouteGoal) and waits up to `timeout` s of wall time (0: for
        ever) for its result; a goal the server lost is sent again with resume. A goal still
        under way at the timeout is cancelled."""
        until = time.monotonic() + timeout if timeout > 0 else None
        resumes = 0
        self._send(goal, feedback_cb)
        while not rospy.is_shutdown():
            left = None if until is None else until - time.monotonic()
            if left is not None and left <= 0:
                self.client.cancel_goal()
                return Outcome(None, self.client.get_state(), resumes, False)
            if not self._done.wait(0.2 if left is None else min(0.2, left)):
                continue
            if self._state != GoalStatus.LOST or resumes >= self.max_resumes:
                return Outcome(self.client.get_result(), self._state, resumes, True)
            resumes += 1
            while self.client.simple_state != SimpleGoalState.DONE:  # set just after _on_done
                time.sleep(0.01)
            rospy.logwarn("the follow_route server lost the route (respawned?): sending it again to resume (%d of %d)",
                          resumes, self.max_resumes)
            if not self.client.wait_for_server(rospy.Duration(self.server_wait)):
                return Outcome(None, self._state, resumes, True)
            self._send(FollowRouteGoal(route_text=goal.route_text, route=goal.route, resume=True), feedback_cb)
        return Outcome(None, self.client.get_state(), resumes, False)

    def _send(self, goal, feedback_cb):
        self._done.clear()
        self.client.send_goal(goal, done_cb=self._on_done, feedback_cb=feedback_cb)

    def _on_done(self, state, _result):
        # In actionlib's callback thread: the goal is sent again from follow()'s, after
        # SimpleActionClient has marked this one done.
        self._state = state
        self._done.set()
