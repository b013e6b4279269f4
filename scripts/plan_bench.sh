#!/usr/bin/env bash
# Builds the footstep planner's tools and runs its benchmark (docs/benchmarks.md, "Footstep
# planner"): plan_footsteps on the fixed queries of src/footstep_planner/bench/queries.yaml over
# the generated maps, one process per query, pinned to one core. Prints the table and the
# targets; maps, JSON and PNGs go to build/bench/footsteps/.
set -euo pipefail

usage() {
  cat <<'USAGE'
Usage: bash scripts/plan_bench.sh [PLAN_BENCH_OPTION...]

Options are passed to src/footstep_planner/bench/plan_bench.py, e.g. --budget 7
--footsteps src/footstep_planner/config/footsteps_asimo.yaml --queries FILE.

Environment: BENCH_CPU        core each query is pinned to (default 0: taskset -c 0)
             BENCH_SKIP_BUILD set to 1 to skip catkin_make
USAGE
}
if [[ "${1:-}" == "-h" || "${1:-}" == "--help" ]]; then
  usage
  exit 0
fi

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cpu="${BENCH_CPU:-0}"
cd "$root"
out="$root/build/bench/footsteps"

if [[ "${BENCH_SKIP_BUILD:-0}" != 1 ]]; then
  mkdir -p "$root/build"
  echo "== building plan_footsteps, make_test_maps (log build/catkin_make_plan_bench.log)"
  if ! catkin_make -DPYTHON_EXECUTABLE=/usr/bin/python3 -DCMAKE_BUILD_TYPE=Release \
      plan_footsteps make_test_maps >"$root/build/catkin_make_plan_bench.log" 2>&1; then
    tail -n 40 "$root/build/catkin_make_plan_bench.log" >&2
    echo "plan_bench.sh: the build failed" >&2
    exit 1
  fi
fi
mkdir -p "$out"

echo "== machine"
echo "date:      $(date -u '+%Y-%m-%d %H:%M:%S UTC')"
echo "nproc:     $(nproc)"
echo "cpu:       $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ *//')"
echo "commit:    $(git rev-parse --short HEAD)$(git diff --quiet HEAD -- src/footstep_planner || echo ' (+ uncommitted footstep_planner changes)')"
echo "load avg:  $(cut -d' ' -f1-3 /proc/loadavg)"

echo
echo "== footstep planner: plan_bench.py --prefix 'taskset -c $cpu' $*"
/usr/bin/python3 "$root/src/footstep_planner/bench/plan_bench.py" --devel "$root/devel/lib/footstep_planner" \
  --out "$out" --prefix "taskset -c $cpu" "$@" | tee "$out/plan_bench.log"
