"""plan_footsteps, the footstep planner's command line, on the generated maps (no roscore).

The plans are checked here on their own terms, not with the planner's code: every foot
rectangle (foot size and origin shift read from the footstep set's YAML) is sampled against
the map's PGM as map_server would read it, the feet alternate, every step lies within the
set's step bounds, the two feet never overlap, and the last stance stands at the goal."""
import json
import math
import pathlib
import subprocess

import cv2
import numpy as np
import pytest
import yaml

ROOT = pathlib.Path(__file__).resolve().parents[2]
DEVEL = ROOT / "devel" / "lib" / "footstep_planner"
QUERIES = {q["name"]: q for q in yaml.safe_load(
    (ROOT / "src" / "footstep_planner" / "bench" / "queries.yaml").read_text())["queries"]}


def plan_footsteps(*args):
    return subprocess.run([str(DEVEL / "plan_footsteps"), *map(str, args)], capture_output=True,
                          text=True, timeout=120)


def printed(stdout):
    """The 'key: value' lines plan_footsteps prints."""
    return {k.strip(): v.strip() for k, v in (line.split(":", 1) for line in stdout.splitlines() if ":" in line)}


@pytest.fixture(scope="module")
def maps(tmp_path_factory):
    out = tmp_path_factory.mktemp("maps")
    subprocess.run([str(DEVEL / "make_test_maps"), str(out)], check=True, capture_output=True)
    return out


def setting(doc, key):
    """A humanoid_navigation key, nested ('foot: {size: {x: }}') or flat ('foot/size/x')."""
    if key in doc:
        return doc[key]
    head, _, rest = key.partition("/")
    return setting(doc[head], rest)


def occupied_cells(map_yaml):
    """Occupied cells of a map_server map (trinary, negate 0), row 0 = lowest y, and its frame."""
    meta = yaml.safe_load(map_yaml.read_text())
    assert meta["negate"] == 0 and meta["origin"][2] == 0
    img = cv2.imread(str(map_yaml.parent / meta["image"]), cv2.IMREAD_GRAYSCALE)
    occupied = (255 - img.astype(float)) / 255 > meta["occupied_thresh"]
    return occupied[::-1], meta["resolution"], meta["origin"]


def compose(p, dx, dy, dyaw=0.0):
    c, s = math.cos(p[2]), math.sin(p[2])
    return [p[0] + c * dx - s * dy, p[1] + s * dx + c * dy, p[2] + dyaw]


def relative(a, b):
    c, s = math.cos(a[2]), math.sin(a[2])
    dx, dy = b[0] - a[0], b[1] - a[1]
    return [c * dx + s * dy, -s * dx + c * dy, math.remainder(b[2] - a[2], math.tau)]


def foot_rect(foot, pose, size, shift, scale=1.0):
    """The sole rectangle as an OpenCV RotatedRect (lengths times scale)."""
    centre = compose(pose, shift[0], shift[1] if foot == "left" else -shift[1])
    return ((scale * centre[0], scale * centre[1]), (scale * size[0], scale * size[1]), math.degrees(pose[2]))


def check_plan(result, map_yaml, footsteps_yaml, goal):
    doc = yaml.safe_load(pathlib.Path(footsteps_yaml).read_text())
    size = (setting(doc, "foot/size/x"), setting(doc, "foot/size/y"))
    shift = (setting(doc, "foot/origin_shift/x"), setting(doc, "foot/origin_shift/y"))
    max_step = [setting(doc, "foot/max/step/" + k) for k in "x y theta".split()]
    min_step = [setting(doc, "foot/max/inverse/step/" + k) for k in "x y theta".split()]
    # The published sets hold steps outside their own bounds box (ASIMO's (0.15, 0.11, -0.4)
    # against an inverse y of 0.12): a step of the set itself is valid too, as in
    # humanoid_navigation; its pose is snapped to the state grid (cell_size, angle bins).
    members = list(zip(*(setting(doc, "footsteps/" + k) for k in "x y theta".split())))
    cell = setting(doc, "accuracy/cell_size")
    angle_bin = math.tau / setting(doc, "accuracy/num_angle_bins")
    occupied, res, origin = occupied_cells(map_yaml)

    feet = {"left": result["start_left"], "right": result["start_right"]}
    previous = None
    assert result["steps"], "a solved plan has steps"
    for k, step in enumerate(result["steps"]):
        foot, pose = step["foot"], step["pose"]
        assert foot != previous, "step %d: the feet alternate" % k
        previous = foot
        stance = feet["right" if foot == "left" else "left"]
        d = relative(stance, pose)
        if foot == "right":  # the set is given for the left foot; the right one is its mirror
            d = [d[0], -d[1], -d[2]]
        in_set = any(abs(d[0] - m[0]) <= 1.5 * cell and abs(d[1] - m[1]) <= 1.5 * cell and
                     abs(math.remainder(d[2] - m[2], math.tau)) <= angle_bin for m in members)
        for v, lo, hi, what in zip(d, min_step, max_step, "x y theta".split()):
            assert in_set or lo - 1e-6 <= v <= hi + 1e-6, \
                "step %d (%s): %s %.3f outside [%g, %g] and not a step of the set" % (k, foot, what, v, lo, hi)
        feet[foot] = pose
        # no occupied cell under the foot: samples every half cell, 1 mm inside the edges (a
        # foot may touch a cell's side without overlapping it)
        (cx, cy), (sx, sy), deg = foot_rect(foot, pose, size, shift)
        c, s = math.cos(math.radians(deg)), math.sin(math.radians(deg))
        for u in np.linspace(-sx / 2 + 1e-3, sx / 2 - 1e-3, int(sx / res * 2) + 1):
            for v in np.linspace(-sy / 2 + 1e-3, sy / 2 - 1e-3, int(sy / res * 2) + 1):
                ix = math.floor((cx + c * u - s * v - origin[0]) / res)
                iy = math.floor((cy + s * u + c * v - origin[1]) / res)
                assert 0 <= iy < occupied.shape[0] and 0 <= ix < occupied.shape[1], "step %d off the map" % k
                assert not occupied[iy, ix], "step %d (%s) overlaps occupied cell (%d, %d)" % (k, foot, ix, iy)
        kind, _ = cv2.rotatedRectangleIntersection(foot_rect("left", feet["left"], size, shift, 100),
                                                   foot_rect("right", feet["right"], size, shift, 100))
        assert kind == cv2.INTERSECT_NONE, "step %d: the feet overlap" % k
    mid = [(feet["left"][i] + feet["right"][i]) / 2 for i in (0, 1)]
    assert math.dist(mid, goal[:2]) < 0.1
    yaw = math.atan2(math.sin(feet["left"][2]) + math.sin(feet["right"][2]),
                     math.cos(feet["left"][2]) + math.cos(feet["right"][2]))
    assert abs(math.remainder(yaw - goal[2], math.tau)) < 0.35


@pytest.mark.parametrize("name", ["corridor_leg", "gap_across", "city_o1"])
def test_solves_and_the_plan_keeps_off_obstacles(maps, tmp_path, name):
    q = QUERIES[name]
    map_yaml = maps / (q["map"] + ".yaml")
    png, out = tmp_path / "plan.png", tmp_path / "plan.json"
    run = plan_footsteps("--map", map_yaml, "--start", ",".join(map(str, q["start"])),
                         "--goal", ",".join(map(str, q["goal"])), "--budget", 1, "--png", png, "--json", out)
    assert run.returncode == 0, run.stdout + run.stderr
    shown = printed(run.stdout)
    result = json.loads(out.read_text())
    assert shown["status"] == result["status"] == "solved"
    assert int(shown["steps"]) == len(result["steps"])
    assert float(shown["time_to_first"].split()[0]) <= float(shown["time_total"].split()[0])
    assert int(shown["expansions"]) > 0 and result["epsilon"] >= 1.0
    check_plan(result, map_yaml, result["footsteps_file"], q["goal"])
    image = cv2.imread(str(png))
    assert image is not None and image.shape[0] >= 400 and image.shape[1] >= 400
    # the feet are drawn: left red and right blue pixels (BGR) appear on the white/black map
    assert ((image[:, :, 2] > 180) & (image[:, :, 0] < 80)).any()
    assert ((image[:, :, 0] > 180) & (image[:, :, 2] < 80)).any()


def test_the_benchmarks_refined_plans_cost_less_than_the_1cm_lattices_optimum(maps, tmp_path):
    """The benchmark's options over the ASIMO set (queries.yaml: a 3 cm / 32-bin lattice and
    search/refine): converged, valid, the cost the steps add up to, below the search's own plan
    and below the optimum of the 1 cm / 64-bin lattice measured apart (queries.yaml)."""
    import sys
    sys.path.insert(0, str(ROOT / "src" / "footstep_planner" / "bench"))
    import plan_bench
    bench = yaml.safe_load((ROOT / "src" / "footstep_planner" / "bench" / "queries.yaml").read_text())
    footsteps = plan_bench.with_options(plan_bench.DEFAULT_SET, bench["options"], tmp_path / "footsteps.yaml")
    step_cost = setting(yaml.safe_load(footsteps.read_text()), "step_cost")
    for name in ("corridor_leg", "city_o1", "city_o3"):
        q = QUERIES[name]
        map_yaml, out = maps / (q["map"] + ".yaml"), tmp_path / (name + ".json")
        run = plan_footsteps("--map", map_yaml, "--start", ",".join(map(str, q["start"])),
                             "--goal", ",".join(map(str, q["goal"])), "--footsteps", footsteps, "--json", out)
        assert run.returncode == 0, run.stdout + run.stderr
        result = json.loads(out.read_text())
        assert result["epsilon"] == 1.0, name
        check_plan(result, map_yaml, footsteps, q["goal"])
        feet, cost = {"left": result["start_left"], "right": result["start_right"]}, 0.0
        for step in result["steps"]:
            cost += math.dist(feet["right" if step["foot"] == "left" else "left"][:2], step["pose"][:2]) + step_cost
            feet[step["foot"]] = step["pose"]
        assert cost == pytest.approx(result["cost"], abs=1e-6), name
        assert result["cost"] < result["lattice_cost"], name
        assert result["cost"] <= q["optimum_1cm"], name


def test_a_plan_stopped_by_a_limit_names_it_and_the_epsilon(maps, tmp_path):
    """Issue 19: a search that hit search/max_states answered "solved" with an empty reason."""
    import sys
    sys.path.insert(0, str(ROOT / "src" / "footstep_planner" / "bench"))
    import plan_bench
    q = QUERIES["clutter_diagonal"]
    for max_states, status in ((60000, "solved"), (1000, "solved")):
        footsteps = plan_bench.with_options(plan_bench.DEFAULT_SET, {"search": {"max_states": max_states}},
                                            tmp_path / "footsteps.yaml")
        out = tmp_path / "plan.json"
        run = plan_footsteps("--map", maps / (q["map"] + ".yaml"), "--start", ",".join(map(str, q["start"])),
                             "--goal", ",".join(map(str, q["goal"])), "--footsteps", footsteps, "--json", out)
        assert run.returncode == (0 if status == "solved" else 1), run.stdout + run.stderr
        shown, result = printed(run.stdout), json.loads(out.read_text())
        assert shown["status"] == result["status"] == status
        assert shown["limit"].startswith("max_states") and result["limit"] == "max_states"
        assert result["epsilon"] > 1.0
        assert "search/max_states" in shown["reason"] and "epsilon %.2f" % result["epsilon"] in result["reason"]


@pytest.mark.parametrize("start,goal,expected", [
    ("0.5,0.5,1.5708", "2.0,1.5,0", "goal"),  # the goal inside the corridor's central wall
    ("2.0,1.5,0", "0.5,3.3,1.5708", "start"),  # the start inside it
])
def test_infeasible_request_exits_1_with_status_and_reason(maps, tmp_path, start, goal, expected):
    out = tmp_path / "plan.json"
    run = plan_footsteps("--map", maps / "corridor.yaml", "--start", start, "--goal", goal, "--json", out)
    assert run.returncode == 1, run.stdout + run.stderr
    shown = printed(run.stdout)
    assert "infeasible" in shown["status"] and expected in shown["status"]
    assert shown["reason"]
    result = json.loads(out.read_text())
    assert result["status"] == shown["status"] and result["steps"] == []


@pytest.mark.parametrize("args,message", [
    ([], "--map is required"),
    (["--map", "m.yaml", "--start", "1,2", "--goal", "0,0,0"], "--start: expected x,y,yaw"),
    (["--map", "m.yaml", "--start", "1,2,x", "--goal", "0,0,0"], "--start: expected a number, got 'x'"),
    (["--map", "m.yaml", "--start", "1,2,0"], "--goal is required"),
    (["--map", "m.yaml", "--start", "1,2,0", "--goal", "0,0,0", "--budget", "-1"], "--budget"),
    (["--map", "m.yaml", "--bogus", "1"], "unknown option '--bogus'"),
])
def test_bad_arguments_print_usage_and_exit_2(args, message):
    run = plan_footsteps(*args)
    assert run.returncode == 2
    assert message in run.stderr
    assert "usage: plan_footsteps" in run.stderr


def test_bad_files_are_named_and_exit_2(maps, tmp_path):
    missing = tmp_path / "none.yaml"
    run = plan_footsteps("--map", missing, "--start", "0,0,0", "--goal", "1,1,0")
    assert run.returncode == 2 and str(missing) in run.stderr
    bad = tmp_path / "bad.yaml"
    bad.write_text("image: corridor.pgm\nresolution: -1\norigin: [0, 0, 0]\nnegate: 0\n"
                   "occupied_thresh: 0.65\nfree_thresh: 0.196\n")
    run = plan_footsteps("--map", bad, "--start", "0,0,0", "--goal", "1,1,0")
    assert run.returncode == 2 and str(bad) in run.stderr and "resolution" in run.stderr
    run = plan_footsteps("--map", maps / "corridor.yaml", "--start", "0.5,0.5,0", "--goal", "0.5,3,0",
                         "--footsteps", missing)
    assert run.returncode == 2 and str(missing) in run.stderr
