#!/usr/bin/python3
"""Driver of tests/pytest/test_anchoring_rosbag.py: one ROS node per phase.

    anchoring_rosbag_driver.py live OUT.json
        waits for sim_node, anchoring_node, obstacle_map_node and the bag recorder, starts the
        simulation and walks the robot 0.84 m along street y=1 towards KarStadt's facade (it
        starts turned 0.35 rad to the right, KarStadt ahead on its right), pauses the
        simulation and writes the anchors and the obstacle grid of the last frame to OUT.json;
    anchoring_rosbag_driver.py replay OUT.json BAG TOPIC...
        waits for both nodes, plays BAG (those topics) with rosbag play --clock and writes the
        same to OUT.json.
"""
import json
import subprocess
import sys
import threading
import time
import xmlrpc.client

import rosgraph
import rospy
from ril_msgs.msg import Anchors, Footstep, FootstepPlan, WalkingStatus
from ril_msgs.srv import ExecutePlan, QueryLandmark
from nav_msgs.msg import OccupancyGrid
from rosgraph_msgs.msg import Clock
from std_srvs.srv import SetBool

WAIT = 120.0  # s, wall time
STEP, HALF_GAP, PAIRS = 0.06, 0.05, 7


class Latest:
    def __init__(self, topic, kind):
        self.cond = threading.Condition()
        self.msg = None
        self.count = 0
        rospy.Subscriber(topic, kind, self.on)

    def on(self, msg):
        with self.cond:
            self.msg = msg
            self.count += 1
            self.cond.notify_all()

    def wait(self, pred, timeout=WAIT):
        with self.cond:
            return self.cond.wait_for(lambda: self.msg is not None and pred(self.msg), timeout)


def say(text):
    """Where the phase stands (with the wall time): a phase that does not end shows where."""
    print("%.1f %s" % (time.time(), text), flush=True)


def dump(msg, grid, path):
    out = {"stamp": msg.header.stamp.to_sec(), "grid": {
        "stamp": grid.header.stamp.to_sec(), "width": grid.info.width, "height": grid.info.height,
        "resolution": grid.info.resolution, "origin": [grid.info.origin.position.x, grid.info.origin.position.y],
        "data": list(grid.data)}, "anchors": [
        {"id": a.id, "name": a.name, "symbol": a.symbol, "state": a.state, "position": list(a.position),
         "observations": a.observations, "times_lost": a.times_lost, "times_reacquired": a.times_reacquired,
         "confidence": a.confidence} for a in msg.anchors]}
    with open(path, "w") as f:
        json.dump(out, f, indent=1)


def wait_for_subscriber(subscriber, publishers):
    """Until node `subscriber` is connected to each publisher's topics (registered is not
    enough: what is published before the connection is up never reaches it)."""
    master = rosgraph.Master("/anchoring_rosbag_driver")
    deadline = time.time() + WAIT
    while time.time() < deadline:
        ok = True
        for node, topics in publishers.items():
            bus = xmlrpc.client.ServerProxy(master.lookupNode(node)).getBusInfo("/anchoring_rosbag_driver")[2]
            connected = {c[4] for c in bus if c[2] == "o" and str(c[1]).startswith(subscriber) and c[5]}
            ok &= set(topics) <= connected
        if ok:
            return
        time.sleep(0.2)
    raise RuntimeError("%s did not connect to %s" % (subscriber, publishers))


def live(out):
    rospy.init_node("anchoring_rosbag_live")
    anchors = Latest("/anchoring/anchors", Anchors)
    grid = Latest("/obstacle_grid", OccupancyGrid)
    status = Latest("/walking_status", WalkingStatus)
    say("waiting for the nodes")
    for s in ("/anchoring/query_landmark", "/obstacle_map/save_octomap", "/sim/pause", "/sim/execute_plan"):
        rospy.wait_for_service(s, WAIT)
    say("waiting for the recorder and the nodes' subscriptions")
    stereo = ["/stereo/left/image_raw", "/stereo/right/image_raw", "/stereo/left/camera_info", "/stereo/right/camera_info"]
    wait_for_subscriber("/record", {"/sim": stereo + ["/tf", "/clock"], "/robot_state_publisher": ["/tf", "/tf_static"]})
    for node in ("/anchoring", "/obstacle_map"):  # the first frame too
        wait_for_subscriber(node, {"/sim": stereo})
    clock = Latest("/clock", Clock)
    say("starting the simulation")
    rospy.ServiceProxy("/sim/pause", SetBool)(False)
    if not clock.wait(lambda m: m.clock.to_sec() >= 0.5):  # the walking controller running
        raise RuntimeError("the simulation does not run (frames not acknowledged?)")
    steps, x = [], 0.0
    for k in range(2 * PAIRS):
        x += STEP
        foot = Footstep.LEFT if k % 2 == 0 else Footstep.RIGHT
        steps.append(Footstep(foot=foot, x=x, y=HALF_GAP if foot == Footstep.LEFT else -HALF_GAP, yaw=0.0, duration=0.6))
    say("sim time %.2f s: sending the plan" % clock.msg.clock.to_sec())
    execute = rospy.ServiceProxy("/sim/execute_plan", ExecutePlan)
    reply = execute(plan=FootstepPlan(steps=steps, replace_from=-1))
    deadline = time.time() + WAIT
    while not reply.ready and time.time() < deadline:  # the state estimator calibrates, the robot standing
        time.sleep(0.2)
        reply = execute(plan=FootstepPlan(steps=steps, replace_from=-1))
    say("sim time %.2f s: the plan %s" % (clock.msg.clock.to_sec(), "taken" if reply.accepted else "refused"))
    if not reply.accepted:
        raise RuntimeError("plan refused: " + reply.message)
    if not status.wait(lambda m: m.state == WalkingStatus.WALKING):
        raise RuntimeError("the robot did not start walking")
    say("walking")
    if not status.wait(lambda m: m.state == WalkingStatus.STANDING and m.executed_steps >= len(steps)):
        raise RuntimeError("the walk did not end")
    end = status.msg.header.stamp
    say("the walk ended at %.2f s" % end.to_sec())
    if not anchors.wait(lambda m: m.header.stamp >= end + rospy.Duration(1.0)):
        raise RuntimeError("no anchors a second after the walk")
    rospy.ServiceProxy("/sim/pause", SetBool)(True)
    time.sleep(2.0)  # wall: the last frames processed
    if grid.msg is None:  # the grid of the last frame inserted (standing, the viewpoint gate skips frames)
        raise RuntimeError("no obstacle grid")
    dump(anchors.msg, grid.msg, out)
    print("live: %d anchors, last frame %.2f s, %d Anchors messages" % (len(anchors.msg.anchors),
          anchors.msg.header.stamp.to_sec(), anchors.count))


def replay(out, bag, topics):
    rospy.init_node("anchoring_rosbag_replay")
    anchors = Latest("/anchoring/anchors", Anchors)
    grid = Latest("/obstacle_grid", OccupancyGrid)
    rospy.wait_for_service("/anchoring/query_landmark", WAIT)
    rospy.wait_for_service("/obstacle_map/save_octomap", WAIT)
    time.sleep(1.0)  # wall: let the node's subscriptions connect to rosbag's publishers as they come
    # -d: rosbag waits after advertising each topic, so that the node is connected before playing.
    subprocess.run(["rosbag", "play", "--clock", "-q", "-d", "2", "-r", "0.5", bag, "--topics"] + topics, check=True,
                   timeout=600)
    time.sleep(3.0)  # wall: the last frames processed
    if anchors.msg is None or grid.msg is None:
        raise RuntimeError("no Anchors or no obstacle grid during the playback")
    dump(anchors.msg, grid.msg, out)
    print("replay: %d anchors, last frame %.2f s, %d Anchors messages" % (len(anchors.msg.anchors),
          anchors.msg.header.stamp.to_sec(), anchors.count))


if __name__ == "__main__":
    if sys.argv[1] == "live":
        live(sys.argv[2])
    else:
        replay(sys.argv[2], sys.argv[3], sys.argv[4:])
