#!/usr/bin/env bash
# Installs the Debian packages of scripts/debian-packages.txt that are missing, then builds
# the catkin workspace (Release). Safe to run again: it only installs what is missing.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

mapfile -t wanted < <(grep -vE '^\s*(#|$)' "$root/scripts/debian-packages.txt")
missing=()
for pkg in "${wanted[@]}"; do
  dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" || missing+=("$pkg")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  mkdir -p "$root/build"
  log="$root/build/apt-install.log"
  { "${sudo_cmd[@]}" apt-get update &&
    DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y --no-install-recommends "${missing[@]}"; } \
    >"$log" 2>&1 || { tail -30 "$log" >&2; echo "setup: apt-get failed (its whole output: $log)" >&2; exit 1; }
  echo "setup: $(grep -c '^Setting up ' "$log") packages installed in $SECONDS s (apt-get's output: $log)"
fi

cd "$root"
# Debian's rospy (and ament, which pluginlib pulls in) live in /usr/bin/python3's
# dist-packages, not in other interpreters.
built=$SECONDS
catkin_make -DPYTHON_EXECUTABLE=/usr/bin/python3 -DPython3_EXECUTABLE=/usr/bin/python3 \
  -DCMAKE_BUILD_TYPE=Release -DCATKIN_ENABLE_TESTING=ON
echo "setup: built in $((SECONDS - built)) s"
