#!/usr/bin/env bash
# Real-time factor of sim_node itself (issue 3, optional part of the simulator benchmark of
# docs/benchmarks.md): runs launch/sim.launch (sim_node + robot_state_publisher) as fast as it
# can (real_time_factor 0) in the miniature city, the robot standing at (0, 0.5) heading
# north, and compares the progress of /clock with wall time. Unlike sim_bench (c) this
# includes the node's ROS work: /clock every step, joint states / odometry / tf / ground truth
# / contacts at 100 Hz of sim time, ros::spinOnce() every step, publishing the stereo pair
# (nobody subscribes to the images, so they are not serialised or sent), and
# robot_state_publisher sharing the machine. The robot does not move its head here.
set -euo pipefail

usage() {
  cat <<'EOF'
Usage: bash scripts/sim_node_bench.sh

Environment: SIM_NODE_BENCH_SIZES    image sizes (default "320x240 640x480")
             SIM_NODE_BENCH_WINDOW   wall seconds per measurement (default 15)
             SIM_NODE_BENCH_REPS     measurements per size (default 3)
             SIM_NODE_BENCH_WARMUP   wall seconds between the first /clock and the first
                                     measurement (default 3)
             BENCH_ROS_PORT          port of the ROS master this script starts (default 11412,
                                     so that a roscore on 11311 and bench.sh's 11411 are left
                                     alone); the port must be free
Needs a built workspace (devel/setup.bash). Logs: build/bench/sim_node_bench_*.log.
EOF
}
if [[ "${1:-}" == "-h" || "${1:-}" == "--help" ]]; then
  usage
  exit 0
fi

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
sizes="${SIM_NODE_BENCH_SIZES:-320x240 640x480}"
window="${SIM_NODE_BENCH_WINDOW:-15}"
reps="${SIM_NODE_BENCH_REPS:-3}"
warmup="${SIM_NODE_BENCH_WARMUP:-3}"
port="${BENCH_ROS_PORT:-11412}"
cd "$root"
logs="$root/build/bench"
mkdir -p "$logs"
set +u
source devel/setup.bash
set -u
export ROS_MASTER_URI="http://127.0.0.1:$port"
export ROS_HOSTNAME=127.0.0.1

core_pid=""
cleanup() {
  # roscore, started in the background of a script, ignores SIGINT: SIGTERM, then SIGKILL.
  if [[ -n "$core_pid" ]]; then
    kill -TERM "$core_pid" 2>/dev/null || return 0
    for _ in $(seq 100); do
      kill -0 "$core_pid" 2>/dev/null || break
      sleep 0.2
    done
    kill -KILL "$core_pid" 2>/dev/null || true
    wait "$core_pid" 2>/dev/null || true
  fi
}
trap cleanup EXIT

# What sim_node runs on (the walking controller is not part of it).
sim_sources="src/ode_humanoid_sim/src/sim src/ode_humanoid_sim/src/world src/ode_humanoid_sim/src/render
  src/ode_humanoid_sim/src/ros src/ode_humanoid_sim/src/nodes"

echo "== machine"
echo "date:      $(date -u '+%Y-%m-%d %H:%M:%S UTC')"
echo "nproc:     $(nproc)"
echo "cpu:       $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ *//')"
# shellcheck disable=SC2086
echo "commit:    $(git rev-parse --short HEAD)$(git diff --quiet HEAD -- $sim_sources || echo ' (+ uncommitted simulator changes)')"
echo "load avg:  $(cut -d' ' -f1-3 /proc/loadavg)"

roscore -p "$port" >"$logs/sim_node_bench_roscore.log" 2>&1 &
core_pid=$!
for _ in $(seq 100); do
  rosparam list >/dev/null 2>&1 && break
  sleep 0.2
done
rosparam list >/dev/null 2>&1 || { echo "sim_node_bench.sh: no ROS master on port $port" >&2; exit 1; }

# One Python process measures every size and starts each roslaunch itself: it joins the ROS
# graph before sim.launch sets /use_sim_time, so it keeps wall time and subscribes to /clock
# only for its samples (rospy on sim time would take every /clock message, thousands a second).
status=0
# shellcheck disable=SC2086
/usr/bin/python3 - "$root" "$logs" "$window" "$reps" "$warmup" $sizes <<'PYTHON' || status=$?
import signal, statistics, subprocess, sys, time
import rospy
from rosgraph_msgs.msg import Clock

root, logs = sys.argv[1], sys.argv[2]
window, reps, warmup = float(sys.argv[3]), int(sys.argv[4]), float(sys.argv[5])
sizes = sys.argv[6:]
rospy.init_node("sim_node_bench", anonymous=True, disable_signals=True)


def sample():
    """The first /clock message from now on, and the monotonic time it arrived."""
    msg = rospy.wait_for_message("/clock", Clock, timeout=120)
    return time.monotonic(), msg.clock.to_sec()


failed = False
for size in sizes:
    width, height = size.split("x")
    args = ["roslaunch", "ode_humanoid_sim", "sim.launch", "real_time_factor:=0",
            "world:=%s/worlds/miniature_city.world" % root, "start_x:=0.0", "start_y:=0.5",
            "start_yaw:=1.5708", "image_width:=" + width, "image_height:=" + height]
    print("\n== sim_node %s: %s" % (size, " ".join(args).replace(root + "/", "")), flush=True)
    with open("%s/sim_node_bench_%s.log" % (logs, size), "w") as log:
        # With SIGINT at its default: a script's background job would pass it on ignored.
        launch = subprocess.Popen(args, stdout=log, stderr=subprocess.STDOUT,
                                  preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
        try:
            sample()  # the node is up and stepping
            time.sleep(warmup)
            rtf = []
            for _ in range(reps):
                w0, c0 = sample()
                time.sleep(window)
                w1, c1 = sample()
                rtf.append((c1 - c0) / (w1 - w0))
                print("  %.2f s sim in %.2f s wall: real-time factor %.2f"
                      % (c1 - c0, w1 - w0, rtf[-1]), flush=True)
            print("  real-time factor median %.2f (min %.2f, max %.2f) over %d windows of %.0f s"
                  % (statistics.median(rtf), min(rtf), max(rtf), len(rtf), window), flush=True)
        except Exception as e:  # rospy.ROSException: no /clock in time
            print("sim_node_bench.sh: %s: %s (log: build/bench/sim_node_bench_%s.log)"
                  % (size, e, size), file=sys.stderr)
            failed = True
        finally:
            for sig in (signal.SIGINT, signal.SIGTERM, signal.SIGKILL):  # roslaunch stops its nodes
                launch.send_signal(sig)
                try:
                    launch.wait(timeout=20)
                    break
                except subprocess.TimeoutExpired:
                    pass
sys.exit(1 if failed else 0)
PYTHON
echo "load avg:  $(cut -d' ' -f1-3 /proc/loadavg) (at the end)"
exit "$status"
