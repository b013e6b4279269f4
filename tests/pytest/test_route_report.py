"""route_evaluation.report, the run report of route_report, on runs made up by hand (no roscore):
things land in the image where their world coordinates say (checked against the city drawn
from the world file and against colours computed here), odom data goes through the world ->
odom transform nearest its stamp, footsteps are the sole's rectangle 2 cm ahead of the sole
frame, the summary's figures are those of the made-up run, and odd input still gives a
report that says what was missing."""
import json
import math
import pathlib

import numpy as np
import pytest

from route_evaluation import city_world, report

ROOT = pathlib.Path(__file__).resolve().parents[2]
WORLD = ROOT / "worlds" / "miniature_city.world"
RIL_PARSE = ROOT / "devel" / "lib" / "ril_interpreter" / "ril_parse"
FIG2_RIL = ROOT / "tests" / "data" / "golden" / "fig2_townhall_to_railway.ril"
CITY = city_world.city(WORLD)
P, W = CITY.pitch, CITY.street_width


def colour_at(image, canvas, x, y):
    c, r = canvas.pixel(x, y)
    return tuple(int(v) for v in image[int(r), int(c)])


def odom_of(world_from_odom, x, y, yaw=0.0):
    """The inverse of world_from_odom applied to a world pose."""
    tx, ty, tyaw = world_from_odom
    c, s = math.cos(tyaw), math.sin(tyaw)
    dx, dy = x - tx, y - ty
    return c * dx + s * dy, -s * dx + c * dy, yaw - tyaw


def walk(record, points, t0=0.0, dt=0.01, spacing=0.005):
    """Ground truth along a polyline, a pose every `spacing` m."""
    t = t0
    for a, b in zip(points, points[1:]):
        n = max(1, int(round(math.dist(a, b) / spacing)))
        heading = math.atan2(b[1] - a[1], b[0] - a[0])
        for k in range(n + 1):
            record.add_pose(t, a[0] + (b[0] - a[0]) * k / n, a[1] + (b[1] - a[1]) * k / n, heading)
            t += dt
    return t


# ---------------------------------------------------------------------------- the image

def test_the_city_and_the_trajectory_land_where_the_world_says():
    rec = report.RunRecord()
    # On street y=1, south of its centre line, past O1 (which covers the northern half).
    y = P - 0.2
    walk(rec, [(1.1 * P, y), (1.9 * P, y)])
    image, cv = report.render(rec, CITY)
    assert image.shape[1] == cv.map_w and cv.ppm == report.PIXELS_PER_METRE
    # The city from the world file: block centres, a crossroads, a street away from all.
    lidl = [r for r in CITY.buildings if r.owner == CITY.landmarks["Lidl"].model][0]
    lx, ly = (lidl.lo[0] + lidl.hi[0]) / 2, (lidl.lo[1] + lidl.hi[1]) / 2
    assert colour_at(image, cv, lx + 0.2, ly - 0.2) == report.LANDMARK
    assert colour_at(image, cv, 1.5 * P, 1.5 * P) == report.BUILDING       # B(1,1), no landmark
    assert colour_at(image, cv, P, 2 * P) == report.CROSSROADS              # I(1,2)
    assert colour_at(image, cv, 0.5 * P, 2 * P + 0.3) == report.STREET      # street y=2
    assert colour_at(image, cv, 0.5 * P, 2 * P + W / 2 + 0.1) == report.PAVEMENT
    # The trajectory at its coordinates, and not 10 cm beside it (the street shows there).
    for x in (1.4 * P, 1.5 * P, 1.8 * P):     # (east of the start's label)
        assert colour_at(image, cv, x, y) == report.TRAJECTORY
        assert colour_at(image, cv, x, y - 0.1) == report.STREET
    # O1 outlined: its box's western edge, half way up.
    x0, y0, x1, y1 = CITY.obstacles["O1"].box
    assert colour_at(image, cv, x0, (y0 + y1) / 2) == report.OBSTACLE
    assert colour_at(image, cv, (x0 + x1) / 2, (y0 + y1) / 2) == report.STREET


def test_footsteps_are_the_sole_2_cm_ahead_of_its_frame_through_world_from_odom():
    rec = report.RunRecord()
    tf = (1.0, 2.0, math.pi / 2)                 # odom's origin in world
    rec.add_world_from_odom(0.0, *tf)
    # A left sole frame at world (3, 4) heading east, a right one at (3, 3.5) heading north.
    rec.add_step(0, report.LEFT, *odom_of(tf, 3.0, 4.0, 0.0), 0.5)
    rec.add_step(1, report.RIGHT, *odom_of(tf, 3.0, 3.5, math.pi / 2), 1.0)
    image, cv = report.render(rec, None, ppm=400.0)
    left, right = report.FOOT[report.LEFT], report.FOOT[report.RIGHT]
    L, Wd = city_world.SOLE_SIZE
    # The left sole spans x in [3 - L/2 + 0.02, 3 + L/2 + 0.02] = [2.94, 3.10], y 4 +- 0.045.
    for x, y in [(3.0, 4.0), (3.09, 4.0), (2.95, 4.0), (3.02, 4.0 + Wd / 2 - 0.01)]:
        assert colour_at(image, cv, x, y) == left, (x, y)
    for x, y in [(3.11, 4.0), (2.93, 4.0), (3.02, 4.0 + Wd / 2 + 0.01)]:
        assert colour_at(image, cv, x, y) == report.PAVEMENT, (x, y)
    # The right sole, heading north: y in [3.44, 3.60], x 3 +- 0.045.
    assert colour_at(image, cv, 3.0, 3.59) == right
    assert colour_at(image, cv, 3.0, 3.45) == right
    assert colour_at(image, cv, 3.0, 3.61) == report.PAVEMENT
    assert colour_at(image, cv, 3.0, 3.43) == report.PAVEMENT


def test_odom_items_use_the_transform_nearest_their_stamp():
    rec = report.RunRecord()
    rec.add_world_from_odom(0.0, 0.0, 0.0, 0.0)
    rec.add_world_from_odom(0.01, 5.0, 5.0, 0.0)      # within TF_SPACING of the first: dropped
    rec.add_world_from_odom(10.0, 0.5, 0.0, 0.1)      # odometry drifted by 10 s
    assert len(rec.world_from_odom) == 2
    assert rec.transform_at(4.0) == (0.0, 0.0, 0.0)
    assert rec.transform_at(9.0) == (0.5, 0.0, 0.1)
    assert rec.transform_at(99.0) == (0.5, 0.0, 0.1)
    rec.anchors = [{"id": 1, "symbol": "LM3", "name": "KarStadt", "feature_class": "Symbol",
                    "confidence": 0.8, "position": [1.0, 0.0, 0.4], "t": 9.0}]
    (a,) = report.summary(rec)["anchors"]
    assert a["position_world"] == pytest.approx([0.5 + math.cos(0.1), math.sin(0.1), 0.4])
    assert a["position_odom"] == [1.0, 0.0, 0.4]


def test_occupied_grid_cells_are_drawn_semi_transparent_in_world():
    rec = report.RunRecord()
    tf = (2.0, 1.0, math.pi / 2)
    rec.add_world_from_odom(0.0, *tf)
    res, width, height = 0.1, 20, 10
    data = np.zeros((height, width), np.int8)
    data[2, 5] = 100                                 # one occupied cell: row 2, column 5
    data[7, 15] = -1                                 # unknown: not drawn
    # The grid's origin in odom, turned by -pi/2: in world its x axis points east again.
    origin = odom_of(tf, 1.0, 3.0, 0.0)
    rec.grid = {"resolution": res, "width": width, "height": height, "origin": origin,
                "data": data.ravel(), "t": 0.0}
    rec.add_pose(0.0, 0.0, 0.0, 0.0)                 # bounds: the grid lies inside them
    rec.add_pose(1.0, 4.0, 5.0, 0.0)
    image, cv = report.render(rec, None)
    blended = tuple(int(v) for v in (np.array(report.PAVEMENT) * (1 - report.GRID_ALPHA)
                                     + np.array(report.GRID) * report.GRID_ALPHA).astype(np.uint8))
    cell_x, cell_y = 1.0 + 5.5 * res, 3.0 + 2.5 * res
    assert colour_at(image, cv, cell_x, cell_y) == blended
    assert colour_at(image, cv, cell_x + res, cell_y) == report.PAVEMENT
    assert colour_at(image, cv, cell_x, cell_y + res) == report.PAVEMENT
    assert colour_at(image, cv, 1.0 + 15.5 * res, 3.0 + 7.5 * res) == report.PAVEMENT


# ---------------------------------------------------------------------------- the summary

def test_the_summary_has_the_run_s_figures(tmp_path):
    rec = report.RunRecord()
    tf = (0.0, 0.0, 0.0)
    rec.add_world_from_odom(0.0, *tf)
    path = [(0.0, 0.5 * P), (0.0, P), (3 * P, P), (3 * P, 0.5 * P)]
    end_t = walk(rec, path, t0=2.0)
    length = sum(math.dist(a, b) for a, b in zip(path, path[1:]))
    for k in range(7):
        rec.add_step(k, k % 2, 0.0, 0.1 * k, math.pi / 2, 2.0 + k)
    rec.route = {"text": FIG2_RIL.read_text(), "language": "ril", "script": "1-!BE_AT(x,p1)",
                 "executable": True, "segment_count": 6,
                 "diagnostics": [{"severity": 1, "line": 3, "column": 1, "message": "m",
                                  "expected": "e", "repaired": True}]}
    rec.feedback = {"segment": 6, "segment_count": 6, "action": "a", "state": "s", "progress": 1.0,
                    "views": ["LM3 KarStadt RIGHT confirmed 0.92"]}
    rec.result = {"success": True, "reason": "at the destination", "status": 3, "segments_done": 6,
                  "distance_walked": 8.1, "sim_time": 123.5, "log": ["one", "two"], "diagnostics": [],
                  "final_pose_odom": {"frame": "odom", "x": 6.0, "y": 1.0, "yaw": -1.57}}
    rec.grid = {"resolution": 0.05, "width": 0, "height": 0, "origin": (0, 0, 0), "data": [], "t": 0.0}
    doc = report.write_report(rec, tmp_path, CITY, RIL_PARSE, wall_time=42.0)
    on_disk = json.loads((tmp_path / "summary.json").read_text())
    assert on_disk == json.loads(json.dumps(doc))
    assert doc["success"] is True and doc["reason"] == "at the destination"
    assert doc["sim_time"] == 123.5 and doc["wall_time"] == 42.0
    assert doc["steps_executed"] == 7 and doc["segments_done"] == 6
    # The samples TRAJECTORY_SPACING apart cut each corner by less than a spacing.
    assert doc["distance_walked"] == pytest.approx(length, abs=2 * report.TRAJECTORY_SPACING)
    assert doc["distance_walked"] <= length + 1e-9
    assert doc["final_pose"]["frame"] == "world"
    assert (doc["final_pose"]["x"], doc["final_pose"]["y"]) == pytest.approx(path[-1])
    assert doc["final_pose"]["yaw"] == pytest.approx(-math.pi / 2)
    assert doc["final_pose"]["t"] == pytest.approx(end_t - 0.01)
    assert (doc["start_pose"]["x"], doc["start_pose"]["y"], doc["start_pose"]["t"]) == pytest.approx((0.0, 0.5 * P, 2.0))
    assert doc["log"] == ["one", "two"] and doc["views"] == ["LM3 KarStadt RIGHT confirmed 0.92"]
    assert doc["diagnostics"] == rec.route["diagnostics"]       # the result had none: the route's
    assert doc["route"]["text"] == FIG2_RIL.read_text() and doc["missing"] == []
    assert doc["files"] == {"report_png": "report.png", "topological_map_png": "topological_map.png"}
    for name in ("report.png", "topological_map.png"):
        assert (tmp_path / name).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_the_odometry_drift_is_the_final_estimate_through_the_start_s_odom_frame_against_the_truth(tmp_path):
    rec = report.RunRecord()
    rec.add_world_from_odom(0.0, 1.0, 2.0, math.pi / 2)  # odom's x along world's y
    path = [(1.0, 2.0), (1.0, 2.0 + 5 * P)]
    walk(rec, path, t0=1.0)
    length = report.distance_walked(rec.trajectory)
    # Later the simulator's world -> odom follows the drift; the start's placement counts.
    rec.add_world_from_odom(50.0, 1.3, 2.0, math.pi / 2 + 0.1)
    truth = rec.trajectory[-1]
    # The estimate: 0.3 m short along the street and 0.05 rad turned left.
    along = (truth[2] - 2.0) - 0.3
    rec.result = {"final_pose_odom": {"frame": "odom", "x": along, "y": -(truth[1] - 1.0), "yaw": truth[3] - math.pi / 2 + 0.05}}
    drift = report.write_report(rec, tmp_path, CITY, RIL_PARSE)["odometry_drift"]
    assert drift["position"] == pytest.approx(0.3, abs=1e-9)
    assert drift["heading"] == pytest.approx(0.05, abs=1e-9)
    assert drift["percent_of_distance"] == pytest.approx(100 * 0.3 / length)
    assert drift["heading_deg_per_10m"] == pytest.approx(math.degrees(0.05) * 10 / length)
    rec.world_from_odom.clear()
    assert report.write_report(rec, tmp_path, CITY, RIL_PARSE)["odometry_drift"] is None


def test_standing_sway_adds_no_distance_and_the_last_pose_is_the_final_one():
    rec = report.RunRecord()
    for k in range(500):                            # 5 s standing, swaying 3 mm at 100 Hz
        rec.add_pose(k * 0.01, 1.0 + 0.003 * math.sin(k), 2.0, 0.0)
    assert report.distance_walked(rec.trajectory) < 0.01
    assert rec.trajectory[-1] == (4.99, 1.0 + 0.003 * math.sin(499), 2.0, 0.0)
    walk(rec, [(1.0, 2.0), (1.0, 3.0)], t0=5.0)
    assert report.distance_walked(rec.trajectory) == pytest.approx(1.0, abs=0.012)


# ---------------------------------------------------------------------------- odd input

def test_a_run_with_nothing_still_writes_a_report_saying_what_is_missing(tmp_path):
    doc = report.write_report(report.RunRecord(), tmp_path / "out", None, RIL_PARSE,
                              notes=["~world_file not set: the city is not drawn"])
    assert doc["success"] is False and doc["reason"] == "no follow_route result"
    assert doc["steps_executed"] == 0 and doc["distance_walked"] == 0
    assert doc["final_pose"] is None and doc["sim_time"] is None and doc["anchors"] == []
    text = " | ".join(doc["missing"])
    for what in ("~world_file", "follow_route result", "ground_truth/pose", "executed_steps",
                 "route_follower/route", "obstacle_grid"):
        assert what in text, what
    assert doc["files"] == {"report_png": "report.png"}
    assert json.loads((tmp_path / "out" / "summary.json").read_text())["missing"] == doc["missing"]


def test_odom_data_without_tf_is_reported_not_drawn(tmp_path):
    rec = report.RunRecord()
    rec.add_step(0, report.LEFT, 1.0, 1.0, 0.0, 1.0)
    rec.anchors = [{"id": 1, "symbol": "", "name": "CrossRoads", "feature_class": "Color",
                    "confidence": 0.5, "position": [1.0, 1.0, 0.0], "t": 1.0}]
    rec.route = {"text": "this is no route", "language": "en", "executable": False}
    doc = report.write_report(rec, tmp_path, CITY, tmp_path / "no_ril_parse")
    assert doc["anchors"][0]["position_world"] is None
    assert any("tf world -> odom" in m for m in doc["missing"])
    assert any(m.startswith("topological_map.png: ril_parse not found") for m in doc["missing"])
    assert (tmp_path / "report.png").is_file() and not (tmp_path / "topological_map.png").exists()


def test_a_refused_route_still_gets_its_topological_map(tmp_path):
    two_wrong = ROOT / "tests" / "data" / "routes" / "faulty" / "two_wrong_instructions.ril"
    rec = report.RunRecord()
    rec.route = {"text": two_wrong.read_text(), "executable": False}
    doc = report.write_report(rec, tmp_path, None, RIL_PARSE)
    assert doc["files"].get("topological_map_png") == "topological_map.png", doc["missing"]
