#!/usr/bin/env bash
# Builds the workspace and runs the benchmarks of docs/benchmarks.md: the ROS-free
# interpreter (ril_bench, pinned to one core), the round trip of ril_interpreter_node
# (roundtrip_bench.launch), the simulator (sim_bench, default options) and the route
# follower's grounding on generated routes (grounding_bench). Prints the figures; full logs go
# to build/bench/.
set -euo pipefail

usage() {
  cat <<'EOF'
Usage: bash scripts/bench.sh [RIL_BENCH_OPTION...]

Options are passed to ril_bench, e.g. --routes 20000 --instructions-per-route 20 --seed 1.

Environment: BENCH_CPU        core ril_bench is pinned to (default 0: taskset -c 0)
             BENCH_COUNT      measured round trips (default 1000)
             BENCH_WARMUP     round trips before measuring (default 50)
             BENCH_ROS_PORT   port of the ROS master roslaunch starts or uses (default 11411,
                              so that a roscore on 11311 is not disturbed)
             BENCH_SKIP_BUILD set to 1 to skip catkin_make
EOF
}
if [[ "${1:-}" == "-h" || "${1:-}" == "--help" ]]; then
  usage
  exit 0
fi

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cpu="${BENCH_CPU:-0}"
count="${BENCH_COUNT:-1000}"
warmup="${BENCH_WARMUP:-50}"
port="${BENCH_ROS_PORT:-11411}"
cd "$root"
logs="$root/build/bench"

if [[ "${BENCH_SKIP_BUILD:-0}" != 1 ]]; then
  mkdir -p "$root/build"
  echo "== building (catkin_make, log build/catkin_make_bench.log)"
  if ! catkin_make -DPYTHON_EXECUTABLE=/usr/bin/python3 >"$root/build/catkin_make_bench.log" 2>&1; then
    tail -n 40 "$root/build/catkin_make_bench.log" >&2
    echo "bench.sh: the build failed" >&2
    exit 1
  fi
fi
mkdir -p "$logs"
set +u
source devel/setup.bash
set -u

echo "== machine"
echo "date:      $(date -u '+%Y-%m-%d %H:%M:%S UTC')"
echo "nproc:     $(nproc)"
echo "cpu:       $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ *//')"
echo "commit:    $(git rev-parse --short HEAD)$(git diff --quiet HEAD -- src/ril_interpreter/src src/ril_interpreter/include || echo ' (+ uncommitted core changes)')"
echo "load avg:  $(cut -d' ' -f1-3 /proc/loadavg)"

echo
echo "== interpreter core: taskset -c $cpu devel/lib/ril_interpreter/ril_bench $*"
status=0
taskset -c "$cpu" "$root/devel/lib/ril_interpreter/ril_bench" "$@" | tee "$logs/ril_bench.log" ||
  status=$?

echo
echo "== node round trip: roslaunch -p $port ril_interpreter roundtrip_bench.launch count:=$count warmup:=$warmup"
export ROS_MASTER_URI="http://127.0.0.1:$port"
roslaunch -p "$port" ril_interpreter roundtrip_bench.launch count:="$count" warmup:="$warmup" \
  >"$logs/roundtrip.log" 2>&1 || status=$?
sed -n '/^roundtrip_bench:/,/timeouts/p' "$logs/roundtrip.log"
if ! grep -q 'timeouts 0 of' "$logs/roundtrip.log"; then
  echo "bench.sh: the round trip did not complete without timeouts (log: build/bench/roundtrip.log)" >&2
  status=1
fi

echo
echo "== simulator: devel/lib/ode_humanoid_sim/sim_bench (sim_node itself: scripts/sim_node_bench.sh)"
"$root/devel/lib/ode_humanoid_sim/sim_bench" | tee "$logs/sim_bench.log" || status=$?

echo
echo "== route grounding: devel/lib/route_grounding/grounding_bench --routes 1000 --seed 1 (every failure: build/bench/grounding_bench.log)"
"$root/devel/lib/route_grounding/grounding_bench" --routes 1000 --seed 1 >"$logs/grounding_bench.log" || status=$?
sed -n '/^arrival per form (routes/,$p' "$logs/grounding_bench.log"
exit "$status"
