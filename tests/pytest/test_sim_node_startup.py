"""sim_node's start-up errors reach the console: a world file that is not there ends it with
exit code 1 and a FATAL naming the file (the NodeHandles main holds keep rosconsole up while
it prints; held only by the simulator's ROS side, they went with it and the error was lost).

Needs the workspace built and sourced."""
import subprocess
import time

import pytest

from ros_phases import Ros, ros_available


@pytest.mark.skipif(not ros_available(), reason="the catkin workspace is not sourced")
def test_a_missing_world_file_is_named(tmp_path):
    ros = Ros(tmp_path)
    try:
        ros.start("master", ["rosmaster", "--core", "-p", str(ros.port)])
        time.sleep(2.0)
        run = subprocess.run(["rosrun", "ode_humanoid_sim", "sim_node", "_world_file:=/nonexistent/city.world"],
                             env=ros.env, capture_output=True, text=True, timeout=120)
    finally:
        ros.close()
    assert run.returncode == 1, run.stdout + run.stderr
    assert "/nonexistent/city.world: no such file" in run.stdout + run.stderr, run.stdout + run.stderr
