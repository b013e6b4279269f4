"""anchoring_node and obstacle_map_node from a bag: a simulated walk's stereo topics, /clock and
tf recorded with `rosbag record` while sim_node walks the robot along street y=1 towards
KarStadt (lock-stepped with both nodes; footsteps from the walking controller), then played
back with `rosbag play --clock` into the two nodes alone: the same anchors (the same set,
positions within 1 cm) and the same obstacle grid (cell for cell) as the live run.

Needs the workspace built and sourced (ROS_PACKAGE_PATH with landmark_anchoring, sim_node).
Each phase has its own ROS master on a free port.
"""
import json
import pathlib
import subprocess
import time

import pytest

from ros_phases import Ros, ros_available

ROOT = pathlib.Path(__file__).resolve().parents[2]
DATA = ROOT / "tests" / "data" / "anchoring_rosbag"
DRIVER = ROOT / "tests" / "scripts" / "anchoring_rosbag_driver.py"
WORLD = ROOT / "worlds" / "miniature_city.world"
RECORDED = ["/stereo/left/image_raw", "/stereo/left/camera_info", "/stereo/right/image_raw",
            "/stereo/right/camera_info", "/clock", "/tf", "/tf_static"]
# Played back: everything but the recorded /clock (rosbag play --clock publishes the bag's
# own clock; two clocks would fight).
PLAYED = [t for t in RECORDED if t != "/clock"]


def anchors(path):
    return {a["id"]: a for a in json.loads(path.read_text())["anchors"]}


def grid(path):
    return json.loads(path.read_text())["grid"]


@pytest.mark.skipif(not ros_available(), reason="the catkin workspace is not sourced")
def test_played_back_bag_gives_the_live_anchors_and_obstacle_grid(tmp_path):
    bag = tmp_path / "walk.bag"
    live_json, replay_json = tmp_path / "live.json", tmp_path / "replay.json"
    live = Ros(tmp_path)
    try:
        live.start("live_launch", ["roslaunch", "-p", str(live.port), str(DATA / "live.launch"), "world:=%s" % WORLD])
        time.sleep(3.0)
        live.start("record", ["rosbag", "record", "-O", str(bag), "--tcpnodelay"] + RECORDED)
        live.run("live_driver", ["/usr/bin/python3", str(DRIVER), "live", str(live_json)], timeout=600)
    finally:
        live.close()
    assert bag.exists(), "rosbag record wrote no bag"
    info = subprocess.run(["rosbag", "info", "--yaml", str(bag)], capture_output=True, text=True, timeout=120).stdout
    assert "/stereo/left/image_raw" in info and "/clock" in info

    replay = Ros(tmp_path)
    try:
        replay.start("replay_launch", ["roslaunch", "-p", str(replay.port), str(DATA / "replay.launch")])
        time.sleep(3.0)
        replay.run("replay_driver", ["/usr/bin/python3", str(DRIVER), "replay", str(replay_json), str(bag)] + PLAYED,
                   timeout=900)
    finally:
        replay.close()

    a, b = anchors(live_json), anchors(replay_json)
    assert any(x["name"] == "KarStadt" for x in a.values()), "the walk anchored KarStadt: %s" % a
    assert {(i, x["name"]) for i, x in a.items()} == {(i, x["name"]) for i, x in b.items()}, (a, b)
    worst = 0.0
    for i, x in a.items():
        d = sum((p - q) ** 2 for p, q in zip(x["position"], b[i]["position"])) ** 0.5
        worst = max(worst, d)
        assert d < 0.01, "anchor %d (%s) %.4f m from the live run's" % (i, x["name"], d)
    print("%d anchors, the same live and from the bag; largest position difference %.6f m" % (len(a), worst))

    g, h = grid(live_json), grid(replay_json)
    assert g["stamp"] == h["stamp"], "the last frame inserted"
    assert (g["width"], g["height"], g["resolution"], g["origin"]) == (h["width"], h["height"], h["resolution"],
                                                                       h["origin"])
    occupied = sum(v == 100 for v in g["data"])
    assert occupied > 50, "the walk saw obstacles (the kerb stones, facades): %d cells" % occupied
    differ = sum(u != v for u, v in zip(g["data"], h["data"]))
    assert differ == 0, "%d of %d grid cells differ from the live run's (%d occupied)" % (differ, len(g["data"]),
                                                                                          occupied)
    print("obstacle grid %d x %d, %d occupied cells, the same live and from the bag" % (g["width"], g["height"],
                                                                                        occupied))
