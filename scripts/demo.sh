#!/usr/bin/env bash
# The main job: set up, build, and run the route demo on the paper's Fig. 2 route.
# Usage: scripts/demo.sh [ROUTE_FILE] [OUTPUT_DIR]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
route="$(realpath "${1:-$root/worlds/routes/fig2_townhall_to_railway.ril}")"
out="$(realpath -m "${2:-$root/output/demo}")"
"$root/scripts/setup.sh"
mkdir -p "$out"
rm -f "$out"/symbolic_route.txt "$out"/topological_map.* "$out"/result.txt
set +u
source "$root/devel/setup.bash"
set -u
roslaunch "$root/launch/route_demo.launch" route:="$route" output_dir:="$out"
# roslaunch ends when the route client ends; its verdict is in what it wrote.
test -s "$out/symbolic_route.txt" && test -s "$out/topological_map.png"
grep -q "executable: true" "$out/result.txt" || { echo "demo: the route was refused" >&2; exit 1; }
echo "demo: symbolic route and topological map written to $out"
