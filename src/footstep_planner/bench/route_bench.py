#!/usr/bin/python3
"""Where a lock-stepped route run's wall time goes (docs/benchmarks.md, "Route following").

    route_bench.py record OUT.json     # a node: logs the wall time each frame and each
                                       # consumer's FrameAck arrives, until shut down
    route_bench.py report OUT.json [SUMMARY_JSON]

scripts/route_bench.sh runs both around launch/route_demo.launch. Per frame: the wall time
from the frame (its camera_info) to each consumer's acknowledgement, and the frame cycle
(frame to frame: the acknowledgements, then the simulator's 0.1 s of physics and the next
pair's rendering). Wall times are this node's receive times (rosbag would log sim time).
"""
import json
import statistics
import sys
import threading
import time


def record(out):
    import rospy
    from ril_msgs.msg import FrameAck
    from sensor_msgs.msg import CameraInfo
    lock = threading.Lock()
    frames, acks = {}, {}

    def on_frame(msg):
        with lock:
            frames.setdefault(msg.header.stamp.to_nsec(), time.monotonic())

    def on_ack(msg):
        with lock:
            acks.setdefault(msg.consumer, {}).setdefault(msg.stamp.to_nsec(), time.monotonic())

    rospy.init_node("route_bench_record")
    rospy.Subscriber("/stereo/left/camera_info", CameraInfo, on_frame, queue_size=100, tcp_nodelay=True)
    for topic in ("/anchoring/frame_ack", "/obstacle_map/frame_ack", "/footstep_planner/frame_ack",
                  "/route_follower/frame_ack"):
        rospy.Subscriber(topic, FrameAck, on_ack, queue_size=100, tcp_nodelay=True)
    rospy.spin()
    with lock, open(out, "w") as f:
        json.dump({"frames": frames, "acks": acks}, f)


def median_ms(values):
    return 1e3 * statistics.median(values) if values else float("nan")


def report(path, summary=None):
    doc = json.load(open(path))
    frames = {int(k): v for k, v in doc["frames"].items()}
    acks = {c: {int(k): v for k, v in a.items()} for c, a in doc["acks"].items()}
    stamps = sorted(frames)
    cycles = [frames[b] - frames[a] for a, b in zip(stamps, stamps[1:])]
    print("frames: %d; frame cycle (wall per 0.1 s of sim): median %.1f ms, mean %.1f ms, p90 %.1f ms" % (
        len(stamps), median_ms(cycles), 1e3 * statistics.mean(cycles), 1e3 * sorted(cycles)[int(0.9 * len(cycles))]))
    for consumer in sorted(acks):
        lat = [acks[consumer][s] - frames[s] for s in stamps if s in acks[consumer]]
        print("  %-20s frame -> acknowledgement: median %6.1f ms, mean %6.1f ms, p90 %6.1f ms (%d frames)" % (
            consumer, median_ms(lat), 1e3 * statistics.mean(lat), 1e3 * sorted(lat)[int(0.9 * len(lat))], len(lat)))
    last = [max(acks[c][s] for c in acks) - frames[s] for s in stamps if all(s in acks[c] for c in acks)]
    print("  the last acknowledgement: median %.1f ms of the cycle's %.1f ms; the rest: the simulator's 0.1 s "
          "of physics and the next pair's rendering" % (median_ms(last), median_ms(cycles)))
    if summary:
        s = json.load(open(summary))
        print("run: %s; %.1f s sim in %.1f s wall: real-time factor %.2f; %s steps, %.1f m walked" % (
            "arrived" if s.get("success") else "did not arrive (%s)" % s.get("reason"), s["sim_time"],
            s["wall_time"], s["sim_time"] / s["wall_time"], s.get("steps_executed"), s.get("distance_walked") or 0))


if __name__ == "__main__":
    if len(sys.argv) >= 3 and sys.argv[1] == "record":
        record(sys.argv[2])
    elif len(sys.argv) >= 3 and sys.argv[1] == "report":
        report(sys.argv[2], sys.argv[3] if len(sys.argv) > 3 else None)
    else:
        sys.exit(__doc__)
