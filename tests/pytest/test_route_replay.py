"""The route follower's decisions from a bag: a short route walked by the whole stack
(launch/route_demo.launch, record:=true), then the bag played back (rosbag play --clock) into
anchoring and the route follower alone (tests/launch/route_replay.launch, the follower's
~replay): the same segment decisions, in the same order (each procedure started and done,
every expectation seen, the arrival), at the same places within 5 cm (headings within 2 degrees), and the same outcome.
And the same bag at twice its rate and looped into anchoring and the obstacle map
(tests/launch/bag_loop.launch): no crash, the live anchors on the first pass.

Needs the workspace built and sourced. Each phase has its own ROS master on a free port.
"""
import json
import pathlib
import re

import pytest

from ros_phases import Ros, ros_available

ROOT = pathlib.Path(__file__).resolve().parents[2]
DRIVER = ROOT / "tests" / "scripts" / "route_replay_driver.py"
LOOP_DRIVER = ROOT / "tests" / "scripts" / "bag_loop_driver.py"
# townhall_to_saturn (tests/data/routes): a counted turn, 4 m.
ROUTE = ROOT / "tests" / "data" / "routes" / "townhall_to_saturn.ril"
START = ["start_x:=0.0", "start_y:=1.0", "start_yaw:=1.570796"]
# What the follower reads in the replay; anchors come from anchoring anew, the route from the
# interpreter, /clock from rosbag play.
PLAYED = ["/tf", "/tf_static", "/odom", "/walking_status", "/stereo/left/image_raw", "/stereo/left/camera_info",
          "/stereo/right/image_raw", "/stereo/right/camera_info", "/obstacle_grid", "/ground_markings",
          "/footstep_planner/status"]
# What anchoring and the obstacle map read in the looped playback (bag_loop.launch).
LOOPED = ["/tf", "/tf_static", "/stereo/left/image_raw", "/stereo/left/camera_info", "/stereo/right/image_raw",
          "/stereo/right/camera_info", "/route_follower/route", "/route_follower/topological_map"]
PASSES = 1.6  # the whole bag, then most of it again
POSITION = 0.01  # m: the same frames at the same poses give the same anchors, up to rounding
NUMBER = re.compile(r"-?\d+\.\d+")
# How a walk's frames centred the robot (kerbs, crossroads, fronts, nothing): evidence, not a
# decision. A played-back frame may come a frame earlier or later at a segment's ends (the
# replay is not lock-stepped), and on a loaded machine a frame may be lost in between (e.g.
# anchoring without the camera's pose on tf in time; CI once counted 305 of a live 308 frames
# on a crossroads, the decisions the same), so a count agrees within FRAMES plus FRAME_SHARE of
# the live count.
EVIDENCE = re.compile(r" \(frames centred on [^)]*\)")
FRAMES = 2
FRAME_SHARE = 0.03
# The street's heading after a turn, in whole degrees: the kerbs turn it a little at every
# frame, so a frame more or less gives a value either side of a half degree.
HEADING = re.compile(r"heading (-?\d+) deg")
DEGREES = 2


def decisions(log):
    """The follower's log without its plan (the same by construction), its numbers, its frame
    counts and its headings apart."""
    out = []
    for line in log:
        if line.startswith("plan: "):
            continue
        evidence = EVIDENCE.search(line)
        counts = [int(x) for x in re.findall(r"\d+", evidence.group(0))] if evidence else []
        line = EVIDENCE.sub("", line)
        headings = [int(x) for x in HEADING.findall(line)]
        line = HEADING.sub("heading # deg", line)
        out.append((NUMBER.sub("#", line), [float(x) for x in NUMBER.findall(line)], counts, headings))
    return out


@pytest.fixture(scope="module")
def recorded(tmp_path_factory, request):
    """The live run's directory, with its bag (run.bag); the bag removed after the tests, kept
    when one failed (some 300 MB of stereo images)."""
    tmp_path = tmp_path_factory.mktemp("live")
    live = Ros(tmp_path)
    try:
        live.run("live_launch", ["roslaunch", "-p", str(live.port), str(ROOT / "launch" / "route_demo.launch"),
                                 "route:=%s" % ROUTE, "output_dir:=%s" % tmp_path, "record:=true"] + START,
                 timeout=1200)
    finally:
        live.close()
    bag = tmp_path / "run.bag"
    assert bag.exists(), "the route demo recorded no bag: %s" % sorted(p.name for p in tmp_path.iterdir())
    failed = request.session.testsfailed
    yield bag
    if request.session.testsfailed == failed:
        bag.unlink()


@pytest.mark.skipif(not ros_available(), reason="the catkin workspace is not sourced")
def test_a_played_back_run_gives_the_live_segment_decisions(recorded, tmp_path):
    bag = recorded
    replay = Ros(tmp_path)
    out = tmp_path / "replay.json"
    try:
        replay.start("replay_launch", ["roslaunch", "-p", str(replay.port), str(ROOT / "tests" / "launch" /
                                                                              "route_replay.launch")])
        replay.run("replay_driver", ["/usr/bin/python3", str(DRIVER), str(bag), str(out), "0.5"] + PLAYED,
                   timeout=1200)
    finally:
        replay.close()

    runs = json.loads(out.read_text())
    live_run, replayed = runs["live"], runs["replay"]
    assert live_run["success"], "the live run did not arrive: %s" % live_run["reason"]
    assert replayed is not None, "the replayed follower gave no result (%.0f s after the bag); its last feedback: %s\n%s" % (
        runs["waited_after_bag"], runs["last_feedback"], replay.logs(tmp_path / "replay_driver.log"))
    a, b = decisions(live_run["log"]), decisions(replayed["log"])
    assert [d[0] for d in a] == [d[0] for d in b], "\n".join(["live:"] + live_run["log"] + ["replay:"] + replayed["log"])
    for (text, x, m, h), (_, y, n, k) in zip(a, b):
        assert len(x) == len(y) and all(abs(p - q) <= 0.05 for p, q in zip(x, y)), (text, x, y)
        assert len(m) == len(n) and all(abs(p - q) <= FRAMES + FRAME_SHARE * p for p, q in zip(m, n)), (text, m, n)
        assert len(h) == len(k) and all(abs(p - q) <= DEGREES for p, q in zip(h, k)), (text, h, k)
    assert (replayed["success"], replayed["reason"]) == (live_run["success"], live_run["reason"])


@pytest.mark.skipif(not ros_available(), reason="the catkin workspace is not sourced")
def test_a_bag_played_twice_as_fast_and_looped_gives_the_live_anchors_on_its_first_pass(recorded, tmp_path):
    """Anchoring and the obstacle map take the bag at twice its rate, then time going back to
    its start and the frames again: both stay up and answer on the second pass too, and the
    first pass gives the live anchors at every frame (reproducible: each frame's exact poses)."""
    ros = Ros(tmp_path)
    out = tmp_path / "loop.json"
    try:
        launch = ros.start("loop_launch", ["roslaunch", "-p", str(ros.port), str(ROOT / "tests" / "launch" / "bag_loop.launch")])
        ros.run("loop_driver", ["/usr/bin/python3", str(LOOP_DRIVER), str(recorded), str(out), "2", str(PASSES)] + LOOPED,
                timeout=1200)
        alive = launch.poll() is None  # anchoring and the obstacle map are required: a death ends the launch
        logs = ros.logs(tmp_path / "loop_launch.log")
    finally:
        ros.close()
    assert alive, "a node died during the looped playback:\n" + logs
    doc = json.loads(out.read_text())
    first, live = doc["passes"][0], doc["live"]
    assert len(doc["passes"]) >= 2 and doc["passes"][1], "no anchors after the bag looped:\n" + logs
    assert len(doc["grids"]) >= 2 and doc["grids"][1] > 0, "no obstacle grid after the bag looped:\n" + logs
    missing = sorted(set(live) - set(first))
    assert not missing, "%d of the %d live frames without anchors on the first pass (e.g. %s)" % (
        len(missing), len(live), missing[:3])
    for stamp, anchors in live.items():
        got = first[stamp]
        assert [(a["id"], a["name"], a["symbol"]) for a in got] == [(a["id"], a["name"], a["symbol"]) for a in anchors], stamp
        for a, b in zip(anchors, got):
            assert max(abs(p - q) for p, q in zip(a["position"], b["position"])) <= POSITION, (stamp, a, b)
