#!/usr/bin/env bash
# Benchmark of the route demo (docs/benchmarks.md, "Route following"): the Fig. 2 route through
# the whole stack, with a small bag of the frames and the consumers' acknowledgements beside
# it, then src/footstep_planner/bench/route_bench.py: wall time, real-time factor and where
# each frame's wall time goes. Usage: scripts/route_bench.sh [OUTPUT_DIR] (default build/bench/route)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="$(realpath -m "${1:-$root/build/bench/route}")"
[ -n "${BENCH_SKIP_BUILD:-}" ] || "$root/scripts/setup.sh"
set +u
source "$root/devel/setup.bash"
set -u
export ROS_MASTER_URI="http://localhost:${BENCH_ROS_PORT:-11421}"
mkdir -p "$out"
rm -f "$out"/summary.json "$out"/acks.bag
echo "route_bench: $(nproc) cores, load average $(cut -d' ' -f1-3 /proc/loadavg), commit $(git -C "$root" rev-parse --short HEAD)"
roslaunch -p "${ROS_MASTER_URI##*:}" "$root/launch/route_demo.launch" output_dir:="$out" > "$out/launch.log" 2>&1 &
launch=$!
until rostopic list > /dev/null 2>&1; do sleep 0.2; done
setsid rosbag record -O "$out/acks.bag" /stereo/left/camera_info /anchoring/frame_ack /obstacle_map/frame_ack \
  /footstep_planner/frame_ack /route_follower/frame_ack > /dev/null 2>&1 &
record=$!
wait "$launch" || true
kill -INT -- "-$record" 2> /dev/null || true  # its own process group: the recorder under the wrapper too
wait "$record" || true
/usr/bin/python3 "$root/src/footstep_planner/bench/route_bench.py" "$out/acks.bag" "$out/summary.json"
