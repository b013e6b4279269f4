"""The README's first command, scripts/demo.sh, when the run cannot succeed: a refused route
ends the demo with its diagnostics and a report; a node that dies, or a Python module that
is missing, is named with its last words. Each run is the command as a user types it (it
sets up and builds first: a no-op after the test command's own build), under a ROS master of
its own on a free port.
"""
import json
import os
import pathlib
import subprocess

import pytest

from ros_phases import free_port, ros_available

ROOT = pathlib.Path(__file__).resolve().parents[2]
DEMO = ROOT / "scripts" / "demo.sh"
REFUSED = ROOT / "tests" / "data" / "routes" / "faulty" / "two_wrong_instructions.ril"
FIG2 = ROOT / "worlds" / "routes" / "fig2_townhall_to_railway.ril"
# A guard against a hang, not a timing target: the refused route ends long before it.
HANG = 600


def demo(route, out, *args, env=None):
    env = dict(env or os.environ, ROS_MASTER_URI="http://127.0.0.1:%d" % free_port())
    return subprocess.run(["bash", str(DEMO), str(route), str(out), *args], env=env, capture_output=True,
                          text=True, timeout=HANG, check=False)


pytestmark = pytest.mark.skipif(not ros_available(), reason="the catkin workspace is not sourced")


def test_a_refused_route_ends_the_demo_with_its_diagnostics_and_report(tmp_path):
    run = demo(REFUSED, tmp_path, "start_x:=4.0", "start_y:=5.0", "start_yaw:=-1.570796")
    assert run.returncode == 1, run.stdout[-2000:] + run.stderr[-2000:]
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert not summary["success"] and "refused" in summary["reason"]
    assert {d["line"] for d in summary["diagnostics"]} == {6, 7}  # the file's two wrong lines
    assert "demo: did not arrive (route refused" in run.stdout
    assert "demo: route line 6: unknown command 'JUMP'" in run.stdout
    assert (tmp_path / "report.png").stat().st_size > 0 and (tmp_path / "topological_map.png").stat().st_size > 0
    assert not [l for l in run.stderr.splitlines() if l.startswith("demo: node")]  # none died


def test_a_node_that_dies_is_named_with_its_last_log_line(tmp_path):
    # The footstep planner cannot read its footstep set: a start-up misconfiguration, FATAL.
    missing = tmp_path / "no_such_footsteps.yaml"
    run = demo(FIG2, tmp_path / "out", "footsteps:=%s" % missing)
    assert run.returncode == 1
    said = [l for l in run.stderr.splitlines() if l.startswith("demo: node footstep_planner died")]
    assert said, run.stderr[-3000:]
    assert "exit code 1" in said[0] and str(missing) in said[0] and "cannot read" in said[0]


def test_a_missing_python_module_is_named(tmp_path):
    # nav_msgs as a machine without python3-nav-msgs has it: not there (a module of that name
    # first on the path that raises what Python raises then).
    shadow = tmp_path / "shadow" / "nav_msgs"
    shadow.mkdir(parents=True)
    (shadow / "__init__.py").write_text('raise ModuleNotFoundError("No module named \'nav_msgs\'")\n')
    env = dict(os.environ, PYTHONPATH="%s:%s" % (shadow.parent, os.environ.get("PYTHONPATH", "")))
    run = demo(FIG2, tmp_path / "out", env=env)
    assert run.returncode == 1
    said = [l for l in run.stderr.splitlines() if l.startswith("demo: node route_report died")]
    assert said, run.stderr[-3000:]
    assert "ModuleNotFoundError: No module named 'nav_msgs'" in said[0]


def test_a_node_that_cannot_be_found_stops_the_demo_before_it_starts(tmp_path):
    # What the demo's preflight tells of a launch file whose node is not installed.
    launch = tmp_path / "missing.launch"
    launch.write_text('<launch><arg name="route"/><node pkg="robot_state_publisher" type="robot_state_publisher"'
                      ' name="rsp"/><node pkg="no_such_package" type="node" name="planner"/></launch>')
    run = subprocess.run(["/usr/bin/python3", str(ROOT / "scripts" / "demo_preflight.py"), str(launch), "route:=x"],
                         capture_output=True, text=True, timeout=120, check=False)
    assert run.returncode == 1
    assert run.stderr.strip() == ("demo: cannot start node planner: no ROS package 'no_such_package' "
                                  "(built, or installed from scripts/debian-packages.txt?)")
