#!/usr/bin/python3
"""Where a route run's wall time goes (docs/benchmarks.md, "Route following").

    route_bench.py record OUT.json     # a node: logs the wall time each frame, each consumer's
                                       # FrameAck and each frame's anchors and obstacle grid
                                       # arrive, until shut down
    route_bench.py report OUT.json [SUMMARY_JSON]

scripts/route_bench.sh runs both around launch/route_demo.launch. Per frame: the wall time
from the frame (its camera_info) to each consumer's acknowledgement, and the frame cycle
(frame to frame: the acknowledgements, then the simulator's 0.1 s of physics and the next
pair's rendering). Per output (anchoring's anchors, the obstacle grid; both carry their frame's
stamp): the frames it answered and those it dropped (free-running: the node takes the newest
frame), and the latency from the frame to its answer. Wall times are this node's receive
times (rosbag would log sim time).
And each node's processor time (user + system, from /proc) per 0.1 s of sim time, which the
load of other processes changes little: sampled every 5 s of wall time.
"""
import json
import os
import statistics
import struct
import sys
import threading
import time


def record(out):
    import rospy
    from ril_msgs.msg import FrameAck
    from sensor_msgs.msg import CameraInfo
    lock = threading.Lock()
    frames, acks, outputs = {}, {}, {}

    def on_frame(msg):
        with lock:
            frames.setdefault(msg.header.stamp.to_nsec(), time.monotonic())

    def on_ack(msg):
        with lock:
            acks.setdefault(msg.consumer, {}).setdefault(msg.stamp.to_nsec(), time.monotonic())

    def on_output(topic, msg):
        # AnyMsg: a grid is not decoded, only its header's stamp (after the uint32 seq).
        secs, nsecs = struct.unpack_from("<II", msg._buff, 4)
        with lock:
            outputs.setdefault(topic, {}).setdefault(secs * 10**9 + nsecs, time.monotonic())

    cpu = []  # [sim time s, {node: processor s}]

    def sample_cpu():
        import rosgraph
        from route_follower.ros_graph import node_pid
        nodes = {n for kind in rosgraph.Master(rospy.get_name()).getSystemState() for _, ns in kind for n in ns}
        seconds = {}
        for node in sorted(nodes):
            pid = node_pid(node)
            try:
                fields = open("/proc/%d/stat" % pid).read().rsplit(")", 1)[1].split()
                seconds[node] = (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")
            except (TypeError, OSError, ValueError, IndexError):
                continue
        with lock:
            cpu.append([rospy.get_time(), seconds])

    def sample_cpu_every_5_s():
        while not rospy.is_shutdown():
            try:
                sample_cpu()
            except OSError:  # the master has gone: the run is over
                return
            time.sleep(5.0)

    rospy.init_node("route_bench_record")
    threading.Thread(target=sample_cpu_every_5_s, daemon=True).start()
    rospy.Subscriber("/stereo/left/camera_info", CameraInfo, on_frame, queue_size=100, tcp_nodelay=True)
    for topic in ("/anchoring/frame_ack", "/obstacle_map/frame_ack", "/footstep_planner/frame_ack",
                  "/route_follower/frame_ack"):
        rospy.Subscriber(topic, FrameAck, on_ack, queue_size=100, tcp_nodelay=True)
    for topic in ("/anchoring/anchors", "/obstacle_grid"):
        rospy.Subscriber(topic, rospy.AnyMsg, lambda m, t=topic: on_output(t, m), queue_size=100, tcp_nodelay=True)
    rospy.spin()
    with lock, open(out, "w") as f:
        json.dump({"frames": frames, "acks": acks, "outputs": outputs, "cpu": cpu}, f)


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
    if last:
        print("  the last acknowledgement: median %.1f ms of the cycle's %.1f ms; the rest: the simulator's 0.1 s "
              "of physics and the next pair's rendering" % (median_ms(last), median_ms(cycles)))
    for topic, answered in sorted(doc.get("outputs", {}).items()):
        answered = {int(k): v for k, v in answered.items()}
        # The frames from the first answered to the last: before and after, the node was not up
        # or the run was over.
        span = [t for t in stamps if answered and min(answered) <= t <= max(answered)]
        lat = [answered[t] - frames[t] for t in span if t in answered]
        if not lat:
            continue
        print("  %-20s %d of %d frames answered, %d dropped; frame -> answer: median %6.1f ms, p90 %6.1f ms" % (
            topic, len(lat), len(span), len(span) - len(lat), median_ms(lat), 1e3 * sorted(lat)[int(0.9 * len(lat))]))
    cpu = [c for c in doc.get("cpu", []) if c[0] > 0]
    if len(cpu) >= 2 and cpu[-1][0] > cpu[0][0]:
        (t0, first), (t1, last) = cpu[0], cpu[-1]
        per_frame = {n: 100.0 * (last[n] - first[n]) / (t1 - t0) for n in last if n in first}
        print("processor time per 0.1 s of sim time (%.0f s of sim): %.0f ms in all" % (t1 - t0, sum(per_frame.values())))
        for node, ms in sorted(per_frame.items(), key=lambda kv: -kv[1]):
            print("  %-28s %6.1f ms" % (node, ms))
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
