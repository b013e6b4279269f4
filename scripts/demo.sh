#!/usr/bin/env bash
# The main job: set up, build, and run the route demo (launch/route_demo.launch: the whole
# stack, headless) on the built-in city and the paper's Fig. 2 route. The report (report.png,
# topological_map.png, summary.json) and the nodes' logs (logs/) go to OUTPUT_DIR. Prints the
# verdict, the route's diagnostics and every node that died with its last log line
# (scripts/demo_verdict.py); exits 0 only when the robot arrived.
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
# The nodes' logs go with the report, and the console's stderr too, every log line tagged
# with its node: a node that dies is named with its last words.
export ROS_LOG_DIR="$out/logs"
export ROSCONSOLE_FORMAT='[${severity}] [${time}] [${node}]: ${message}'
rm -rf "$ROS_LOG_DIR"
mkdir -p "$ROS_LOG_DIR"
# roslaunch ends when route_report has written the report, or at once when a required node
# dies; 30 min of wall time at most.
# Every node there before anything starts (roslaunch would go on without a missing one).
/usr/bin/python3 "$root/scripts/demo_preflight.py" "$root/launch/route_demo.launch" route:="$route" \
  output_dir:="$out" "$@" || exit 1
exec {console}> >(tee "$ROS_LOG_DIR/console-stderr.log" >&2)
tee_pid=$!
status=0
timeout --signal=INT 1800 roslaunch "$root/launch/route_demo.launch" route:="$route" output_dir:="$out" "$@" \
  2>&"$console" || status=$?
exec {console}>&-
wait "$tee_pid" || true  # tee has written the whole console
exec /usr/bin/python3 "$root/scripts/demo_verdict.py" "$out" "$ROS_LOG_DIR" "$status"
