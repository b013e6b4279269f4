#!/usr/bin/python3
"""Driver of tests/pytest/test_route_replay.py, phase two: with tests/launch/route_replay.launch
running, gives route_follower_node the recorded run's goal, waits until the interpreter has
answered (anchoring and the follower have the route, as live before the first frame), plays
the bag with rosbag play --clock and writes the follower's result and the live one to OUT.json.

    route_replay_driver.py BAG OUT.json RATE TOPIC...
"""
import json
import subprocess
import sys
import threading
import time

import actionlib
import rosbag
import rospy
from ril_msgs.msg import FollowRouteAction, FollowRouteGoal, SymbolicRoute

WAIT = 60.0  # s of wall time for the nodes and the interpreter


def live_run(bag_path):
    """The recorded run's goal and result."""
    goal = result = None
    with rosbag.Bag(bag_path) as bag:
        for topic, msg, _ in bag.read_messages(topics=["/follow_route/goal", "/follow_route/result"]):
            if topic == "/follow_route/goal" and goal is None:
                goal = msg.goal
            elif topic == "/follow_route/result":
                result = msg.result
    if goal is None or result is None:
        raise SystemExit("route_replay_driver: %s holds no follow_route goal and result" % bag_path)
    return goal, result


def main():
    bag_path, out, rate, topics = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4:]
    live_goal, live_result = live_run(bag_path)
    rospy.init_node("route_replay_driver")
    routes = threading.Event()
    rospy.Subscriber("/route_follower/route", SymbolicRoute, lambda m: routes.set())
    client = actionlib.SimpleActionClient("/follow_route", FollowRouteAction)
    # actionlib waits in ROS time, which stands at 0 until the bag's clock plays: in a thread,
    # joined in wall time.
    waiter = threading.Thread(target=client.wait_for_server, daemon=True)
    waiter.start()
    waiter.join(WAIT)
    if waiter.is_alive():
        raise SystemExit("route_replay_driver: no /follow_route server")
    feedback = [None, time.monotonic()]  # the follower's last feedback (where it stood if no result comes), when

    def on_feedback(f):
        feedback[:] = [f, time.monotonic()]

    client.send_goal(FollowRouteGoal(route_text=live_goal.route_text, route=live_goal.route), feedback_cb=on_feedback)
    if not routes.wait(WAIT):
        raise SystemExit("route_replay_driver: the interpreter did not answer")
    time.sleep(1.0)  # anchoring and the follower take the route, as live before the first frame
    # -d: anchoring and the follower connect to the bag's publishers before its first message
    # (after rosbag's own 0.2 s the first frames' tf could be lost, and anchoring, waiting
    # ~tf_timeout for each, fell behind the bag for good).
    play = subprocess.run(["rosbag", "play", "--clock", "-q", "-d", "2", "-r", rate, bag_path, "--topics"] + topics)
    if play.returncode != 0:
        raise SystemExit("route_replay_driver: rosbag play failed")
    # The bag ends with the live result; anchoring may still work through the frames it holds
    # (behind the bag on a loaded machine): waited for while the follower's feedback comes, a
    # frame at a time. (Wall time: sim time stands still once the bag's clock has ended.)
    bag_ended = time.monotonic()
    until = bag_ended + 300.0
    while client.get_result() is None and time.monotonic() < min(until, feedback[1] + 20.0):
        time.sleep(0.2)
    result = client.get_result()
    last = feedback[0]
    json.dump({"live": {"success": live_result.success, "reason": live_result.reason, "log": list(live_result.log)},
               "replay": None if result is None else
               {"success": result.success, "reason": result.reason, "log": list(result.log)},
               "waited_after_bag": time.monotonic() - bag_ended,  # s, wall
               "last_feedback": None if last is None else
               {"segment": last.segment, "state": last.state, "action": last.action, "views": list(last.views)}},
              open(out, "w"), indent=1)


if __name__ == "__main__":
    main()
