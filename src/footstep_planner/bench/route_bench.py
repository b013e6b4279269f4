#!/usr/bin/python3
"""Where a lock-stepped route run's wall time goes (docs/benchmarks.md, "Route following"):
from a bag of the frames' camera_info and every consumer's FrameAck (recorded by
scripts/route_bench.sh), the wall time from each frame to each consumer's acknowledgement and
the whole frame cycle (frame to frame: the acknowledgements, then the simulator's 0.1 s of
physics and the next pair's rendering). Receive times are rosbag's, on the same machine.

    route_bench.py BAG [SUMMARY_JSON]
"""
import json
import statistics
import sys

import rosbag


def main():
    bag_path = sys.argv[1]
    frames, acks = {}, {}
    with rosbag.Bag(bag_path) as bag:
        for topic, msg, t in bag.read_messages():
            if topic.endswith("camera_info"):
                frames.setdefault(msg.header.stamp.to_nsec(), t.to_sec())
            elif topic.endswith("frame_ack"):
                acks.setdefault(msg.consumer, {}).setdefault(msg.stamp.to_nsec(), t.to_sec())
    stamps = sorted(frames)
    cycles = [frames[b] - frames[a] for a, b in zip(stamps, stamps[1:])]
    print("frames: %d; frame cycle (wall s per 0.1 s of sim): median %.3f, mean %.3f, p90 %.3f" % (
        len(stamps), statistics.median(cycles), statistics.mean(cycles),
        sorted(cycles)[int(0.9 * len(cycles))]))
    last_acks = []
    for consumer in sorted(acks):
        lat = [acks[consumer][s] - frames[s] for s in stamps if s in acks[consumer]]
        print("  %-22s acknowledged %d frames; frame -> ack: median %6.1f ms, mean %6.1f ms, p90 %6.1f ms" % (
            consumer, len(lat), 1e3 * statistics.median(lat), 1e3 * statistics.mean(lat),
            1e3 * sorted(lat)[int(0.9 * len(lat))]))
    for s in stamps:
        got = [acks[c][s] for c in acks if s in acks[c]]
        if len(got) == len(acks):
            last_acks.append(max(got) - frames[s])
    if last_acks:
        print("  last acknowledgement: median %.1f ms of the cycle's %.1f ms; the rest is the simulator's "
              "physics and rendering" % (1e3 * statistics.median(last_acks), 1e3 * statistics.median(cycles)))
    if len(sys.argv) > 2:
        s = json.load(open(sys.argv[2]))
        print("run: %s; %.1f s sim in %.1f s wall: real-time factor %.2f; %s steps, %.1f m walked" % (
            "arrived" if s.get("success") else "did not arrive (%s)" % s.get("reason"), s["sim_time"],
            s["wall_time"], s["sim_time"] / s["wall_time"], s.get("steps_executed"), s.get("distance_walked") or 0))


if __name__ == "__main__":
    main()
