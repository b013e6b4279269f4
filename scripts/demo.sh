#!/usr/bin/env bash
# The main job: set up, build, and run the route demo (launch/route_demo.launch: the whole
# stack, headless) on the built-in city and the paper's Fig. 2 route. The report (report.png,
# topological_map.png, summary.json) goes to OUTPUT_DIR. Exits 0 when the robot arrived.
# Usage: scripts/demo.sh [ROUTE_FILE] [OUTPUT_DIR] [roslaunch args, e.g. record:=true seed:=2]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
route="$(realpath "${1:-$root/worlds/routes/fig2_townhall_to_railway.ril}")"
out="$(realpath -m "${2:-$root/output/demo}")"
shift $(( $# < 2 ? $# : 2 ))
"$root/scripts/setup.sh"
mkdir -p "$out"
rm -f "$out"/summary.json "$out"/report.png "$out"/topological_map.png "$out"/result.json
set +u
source "$root/devel/setup.bash"
set -u
# roslaunch ends when route_report has written the report; 30 min of wall time at most.
timeout --signal=INT 1800 roslaunch "$root/launch/route_demo.launch" route:="$route" output_dir:="$out" "$@" || true
test -s "$out/summary.json" || { echo "demo: no report in $out" >&2; exit 1; }
/usr/bin/python3 - "$out/summary.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
print("demo: %s (%s); %.1f s sim, %.1f s wall; report in %s" % (
    "arrived" if s.get("success") else "did not arrive", s.get("reason", ""), s.get("sim_time") or 0,
    s.get("wall_time") or 0, sys.argv[1].rsplit("/", 1)[0]))
sys.exit(0 if s.get("success") else 1)
PY
