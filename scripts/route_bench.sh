#!/usr/bin/env bash
# Benchmark of the route demo (docs/benchmarks.md, "Route following"): the Fig. 2 route through
# the whole stack, with the wall times of the frames and the consumers' acknowledgements logged beside
# it, then src/footstep_planner/bench/route_bench.py: wall time, real-time factor and where
# each frame's wall time goes. Usage: scripts/route_bench.sh [OUTPUT_DIR [ROUTE_DEMO_ARG:=VALUE ...]]
# (default build/bench/route), e.g. scripts/route_bench.sh OUT lock_step:=false rtf:=1.5
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="$(realpath -m "${1:-$root/build/bench/route}")"
shift || true
[ -n "${BENCH_SKIP_BUILD:-}" ] || "$root/scripts/setup.sh"
set +u
source "$root/devel/setup.bash"
set -u
export ROS_MASTER_URI="http://localhost:${BENCH_ROS_PORT:-11421}"
mkdir -p "$out"
rm -f "$out"/summary.json "$out"/frames.json
echo "route_bench: $(nproc) cores, load average $(cut -d' ' -f1-3 /proc/loadavg), commit $(git -C "$root" rev-parse --short HEAD), route_demo arguments: ${*:-none}"
bench="$root/src/footstep_planner/bench/route_bench.py"
roslaunch -p "${ROS_MASTER_URI##*:}" "$root/launch/route_demo.launch" output_dir:="$out" "$@" > "$out/launch.log" 2>&1 &
launch=$!
until rostopic list > /dev/null 2>&1; do sleep 0.2; done
/usr/bin/python3 "$bench" record "$out/frames.json" &
record=$!
wait "$launch" || true
kill -INT "$record" 2> /dev/null || true  # it writes its log on shutdown
wait "$record" || true
/usr/bin/python3 "$bench" report "$out/frames.json" "$out/summary.json"
