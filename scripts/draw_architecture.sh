#!/usr/bin/env bash
# Draws the route demo's ROS graph (docs/architecture.md): graphviz's dot on
# docs/architecture/route_demo.dot into route_demo.png and route_demo.svg beside it.
# Needs graphviz (scripts/debian-packages.txt). Run from anywhere; no build needed.
set -euo pipefail

if [[ "${1:-}" == "-h" || "${1:-}" == "--help" ]]; then
  echo "Usage: bash scripts/draw_architecture.sh   (writes docs/architecture/route_demo.{png,svg})"
  exit 0
fi
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
dir="$root/docs/architecture"
command -v dot >/dev/null || { echo "draw_architecture.sh: graphviz's dot is not installed" >&2; exit 2; }
dot -Tpng "$dir/route_demo.dot" -o "$dir/route_demo.png"
dot -Tsvg "$dir/route_demo.dot" -o "$dir/route_demo.svg"
echo "wrote $dir/route_demo.png and $dir/route_demo.svg"
