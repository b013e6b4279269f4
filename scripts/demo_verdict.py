#!/usr/bin/python3
"""The route demo's last words: what the run gave, and which node died and why.

Usage: demo_verdict.py OUTPUT_DIR LOG_DIR ROSLAUNCH_EXIT_CODE

Reads OUTPUT_DIR/summary.json (route_report's) and the run's logs in LOG_DIR (the ROS_LOG_DIR
the launch ran with: roslaunch's own log names every process that died, and each node's
stdout/stderr or rospy log holds its last line). Prints one line for the run (arrived or not,
why, the sim and wall time, the route's diagnostics) and one per node that died with its exit
code and its last log line. Exits 0 only when the robot arrived and no node died.
"""
import json
import pathlib
import re
import sys

# roslaunch's two ways of saying it: "[sim-2] process has died [pid 12, exit code -11, ...",
# and for a required node "REQUIRED process [sim-2] has died!\nprocess has died [pid 12, ...".
DIED = re.compile(r"(?:\[([^\]\s]+)\] process|REQUIRED process \[([^\]\s]+)\] has died!\s*process) "
                  r"has died \[pid \d+, exit code (-?\d+)")
CONSOLE = "console-stderr.log"  # demo.sh's copy of the console's stderr, in the log folder
# The client whose exit code is the route's verdict (1: the route failed or was refused).
VERDICT_CLIENT = "ril_follow"


def died_processes(log_dir):
    """[(process name, exit code)] from roslaunch's logs of the run."""
    died = []
    for log in sorted(log_dir.glob("*/roslaunch-*.log")) + sorted(log_dir.glob("roslaunch-*.log")):
        for match in DIED.finditer(log.read_text(encoding="utf-8", errors="replace")):
            process = match.group(1) or match.group(2)
            if process not in (d[0] for d in died):
                died.append((process, int(match.group(3))))
    return died


ANSI = re.compile(r"\x1b\[[0-9;]*[A-Za-z]|\x1b\][^\x07]*\x07")
EXCEPTION = re.compile(r"^[A-Za-z_][\w.]*(Error|Exception|Interrupt)\b")


def console_words(log_dir, process):
    """What the console's stderr says of a process that died: the exception printed just
    before roslaunch noticed its death (a Python node's traceback bears no name), else the
    last line tagged with its node (ROSCONSOLE_FORMAT's [${node}])."""
    path = log_dir / CONSOLE
    if not path.is_file():
        return None
    lines = [ANSI.sub("", l).strip() for l in path.read_text(encoding="utf-8", errors="replace").splitlines()]
    notice = next((i for i, l in enumerate(lines) if f"[{process}]" in l and "has died" in l), len(lines))
    before = [l for l in lines[:notice] if l and not l.startswith("=")]
    if before and EXCEPTION.match(before[-1]):
        return before[-1]
    tag = "[/%s]" % node_name(process)
    return next((l for l in reversed(before) if tag in l), None)


def last_words(log_dir, process):
    """The last words of a process that died: from the console, else the last non-empty line
    of its own logs (stdout, then its rospy log); and the log file to read."""
    name = process.replace("/", "-")  # a namespaced node's files: ril-interpreter-4-stdout.log
    files = [p for suffix in ("-stdout.log", ".log")
             for p in sorted(log_dir.glob(f"*/{name}{suffix}")) + sorted(log_dir.glob(f"{name}{suffix}"))]
    words = console_words(log_dir, process)
    for path in files:
        lines = [l.strip() for l in path.read_text(encoding="utf-8", errors="replace").splitlines() if l.strip()]
        if lines:
            return words or lines[-1], path
    return words, log_dir / CONSOLE if words else None


def node_name(process):
    """roslaunch's process name 'route_report-12' -> 'route_report'."""
    return re.sub(r"-\d+$", "", process)


def main():
    out, log_dir, launch_status = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2]), int(sys.argv[3])
    ok = True
    summary_path = out / "summary.json"
    if summary_path.is_file():
        s = json.loads(summary_path.read_text(encoding="utf-8"))
        ok = bool(s.get("success"))
        print("demo: %s (%s); %.1f s sim, %.1f s wall; report in %s" % (
            "arrived" if ok else "did not arrive", s.get("reason", ""), s.get("sim_time") or 0,
            s.get("wall_time") or 0, out))
        for d in s.get("diagnostics", []):
            print("demo: route line %s: %s" % (d.get("line"), d.get("message")))
    else:
        ok = False
        print("demo: no report in %s" % out, file=sys.stderr)
    for process, code in died_processes(log_dir):
        if node_name(process) == VERDICT_CLIENT and code == 1 and summary_path.is_file():
            continue  # the route did not succeed: said above
        ok = False
        line, path = last_words(log_dir, process)
        print("demo: node %s died (exit code %d)%s" % (node_name(process), code, ": " + line if line else ""),
              file=sys.stderr)
        if path:
            print("demo:   its log: %s" % path, file=sys.stderr)
    if launch_status not in (0, 130) and not summary_path.is_file():
        print("demo: roslaunch exited with %d (see its messages above)" % launch_status, file=sys.stderr)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
