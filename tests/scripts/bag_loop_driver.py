#!/usr/bin/python3
"""Driver of tests/pytest/test_route_replay.py's looped playback: with tests/launch/bag_loop.launch
running, plays the recorded run's bag with rosbag play --clock --loop at RATE for PASSES passes
and writes to OUT.json the anchors anchoring answered (per frame stamp, per pass: a stamp not
after the one before starts a pass), how many obstacle grids came per pass, and the anchors the
live run recorded.

    bag_loop_driver.py BAG OUT.json RATE PASSES TOPIC...
"""
import json
import struct
import subprocess
import sys
import threading
import time

import rosbag
import rosgraph
import rospy
from ril_msgs.msg import Anchors

WAIT = 60.0  # s of wall time for the nodes to subscribe
DELAY = 2.0  # s of wall time between the bag's topics advertised and its first message


def wait_for_subscribers(topic, nodes, seconds):
    """Whether every one of `nodes` has registered a subscription to `topic` within `seconds`."""
    master = rosgraph.Master(rospy.get_name())
    until = time.monotonic() + seconds
    while time.monotonic() < until and not rospy.is_shutdown():
        _, subscribers, _ = master.getSystemState()
        if all(any(t == topic and n in ns for t, ns in subscribers) for n in nodes):
            return True
        time.sleep(0.2)
    return False


def anchors_of(msg):
    return [{"id": a.id, "name": a.name, "symbol": a.symbol, "position": list(a.position)} for a in msg.anchors]


def main():
    bag_path, out, rate, passes, topics = sys.argv[1], sys.argv[2], float(sys.argv[3]), float(sys.argv[4]), sys.argv[5:]
    with rosbag.Bag(bag_path) as bag:
        duration = bag.get_end_time() - bag.get_start_time()
        live = {str(m.header.stamp.to_nsec()): anchors_of(m) for _, m, _ in bag.read_messages(topics=["/anchoring/anchors"])}
    rospy.init_node("bag_loop_driver")
    lock = threading.Lock()
    anchor_passes, grid_passes = [{}], [0]
    last = [None, None]  # the latest anchors' and grid's stamps

    def on_anchors(msg):
        with lock:
            stamp = msg.header.stamp
            if last[0] is not None and stamp <= last[0]:
                anchor_passes.append({})
            last[0] = stamp
            anchor_passes[-1][str(stamp.to_nsec())] = anchors_of(msg)

    def on_grid(msg):
        stamp = struct.unpack_from("<II", msg._buff, 4)  # AnyMsg: the header's stamp, the grid not decoded
        with lock:
            if last[1] is not None and stamp <= last[1]:
                grid_passes.append(0)
            last[1] = stamp
            grid_passes[-1] += 1

    rospy.Subscriber("/anchoring/anchors", Anchors, on_anchors, queue_size=1000)
    rospy.Subscriber("/obstacle_grid", rospy.AnyMsg, on_grid, queue_size=1000)
    if not wait_for_subscribers("/stereo/left/image_raw", ["/anchoring", "/obstacle_map"], WAIT):
        raise SystemExit("bag_loop_driver: anchoring and the obstacle map do not subscribe to /stereo/left/image_raw")
    # -d: the nodes connect to the bag's publishers before its first message.
    play = subprocess.Popen(["rosbag", "play", "--clock", "-q", "--loop", "-d", str(DELAY), "-r", str(rate), bag_path,
                             "--topics"] + topics)
    time.sleep(DELAY + passes * duration / rate)
    play.terminate()
    play.wait()
    time.sleep(5.0)  # what the nodes still hold
    with lock:
        json.dump({"live": live, "passes": anchor_passes, "grids": grid_passes, "bag_duration": duration}, open(out, "w"))


if __name__ == "__main__":
    main()
