"""tests/scripts/city_judge.py, the judge of route-following runs: the world read back agrees
with CITY.md's table, the destination criterion holds at the paper's end poses and fails just
beyond it, collisions are found; and every route's metadata (tests/data/routes/**/*.yaml) is
physically sensible in the city: starts on a street centre line heading along it, walks the
centre lines turning only at crossroads, names the obstacles it passes, and ends at its
destination."""
import math
import pathlib
import sys

import pytest
import yaml

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tests" / "scripts"))
import city_judge  # noqa: E402
from city_md import LANDMARKS  # noqa: E402

ROUTES = ROOT / "tests" / "data" / "routes"
METAS = sorted(ROUTES.rglob("*.yaml"))
CITY = city_judge.city()
P, W = CITY.pitch, CITY.street_width


# CITY.md, "Routes of the paper in this city": the end poses.
FIG2 = {"landmark": "RailwayStation", "side": "left", "street": "x=3", "between": ["I(3,1)", "I(3,0)"]}
FIG2_END = (3 * P, 0.5 * P, -math.pi / 2)          # x=3 between I(3,1) and I(3,0), heading south
EXP1 = {"landmark": "McDonalds", "side": "left", "street": "x=2", "between": ["I(2,2)", "I(2,3)"]}
EXP1_END = (2 * P, 2.5 * P, math.pi / 2)           # x=2 between I(2,2) and I(2,3), heading north


def load(path):
    return yaml.safe_load(path.read_text())


# ---------------------------------------------------------------------------- the world

def test_the_world_has_the_table_s_landmarks_and_obstacles():
    assert set(CITY.landmarks) == {row[0] for row in LANDMARKS}
    assert set(CITY.obstacles) == {"O1", "O2", "O3"}
    assert len(CITY.crossroads) == 16 and CITY.n == 4
    assert (P, W) == (2.0, 0.8)


@pytest.mark.parametrize("name,cls,block,street,between", LANDMARKS, ids=[r[0] for r in LANDMARKS])
def test_facade_centres_agree_with_city_md(name, cls, block, street, between):
    lm = CITY.landmarks[name]
    assert (lm.cls, lm.block, lm.street, set(lm.between)) == (cls, block, street, set(between))
    axis, idx = street
    fx, fy = lm.facade
    along, across = (fy, fx) if axis == "x" else (fx, fy)
    # Mid-block along the street, between the two intersections.
    k = block[1] if axis == "x" else block[0]
    assert along == pytest.approx((k + 0.5) * P)
    # Off the street, on the block's side of it, no further than the block's middle.
    offset = across - idx * P
    assert W / 2 <= abs(offset) <= P / 2 + 1e-9
    block_middle = ((block[0] if axis == "x" else block[1]) + 0.5) * P
    assert (block_middle - idx * P) * offset > 0
    # The facade faces the street.
    n = lm.normal[0] if axis == "x" else lm.normal[1]
    assert n * offset < 0 and abs(n) == pytest.approx(1.0)
    assert lm.street_side == {("x", -1): "west", ("x", 1): "east", ("y", -1): "south",
                              ("y", 1): "north"}[(axis, 1 if offset > 0 else -1)]


def test_obstacles_lie_where_city_md_puts_them():
    o1, o2, o3 = (CITY.obstacles[k] for k in ("O1", "O2", "O3"))
    assert (o1.street, set(o1.between)) == (("y", 1), {(1, 1), (2, 1)})
    x0, y0, x1, y1 = o1.box          # northern half of y=1, mid-block
    assert y0 >= P - 1e-9 and y1 <= P + W / 2 and (x0 + x1) / 2 == pytest.approx(1.5 * P)
    assert (o2.street, set(o2.between)) == (("x", 3), {(3, 1), (3, 2)})
    x0, y0, x1, y1 = o2.box          # on x=3, between I(3,1) and I(3,2)
    assert 3 * P - W / 2 <= x0 and x1 <= 3 * P + W / 2 and P < y0 and y1 < 2 * P
    assert len({round(p.lo[1] + p.hi[1], 3) for p in o2.parts}) == 3      # three cones
    assert (o3.street, set(o3.between)) == (("y", 2), {(2, 2), (3, 2)})
    x0, y0, x1, y1 = o3.box          # middle of y=2, room on either side
    assert (y0 + y1) / 2 == pytest.approx(2 * P) and y0 > 2 * P - W / 2 + 0.2 and y1 < 2 * P + W / 2 - 0.2


def test_buildings_are_every_block_but_the_parking_lot():
    owners = {b.owner for b in CITY.buildings}
    assert "parking" not in owners and len(owners) == 25 - 1
    assert not any(b.owner.startswith("obstacle_") for b in CITY.buildings)


# ---------------------------------------------------------------------------- destination

@pytest.mark.parametrize("dest,end", [(FIG2, FIG2_END), (EXP1, EXP1_END)], ids=["fig2", "experiment1"])
def test_the_papers_end_poses_are_reached(dest, end):
    assert city_judge.destination_check(dest, *end) == (True, [])
    assert city_judge.destination_reached({"destination": dest}, *end)


@pytest.mark.parametrize("dest,end", [(FIG2, FIG2_END), (EXP1, EXP1_END)], ids=["fig2", "experiment1"])
def test_small_perturbations_within_the_criterion_are_reached(dest, end):
    x, y, yaw = end
    for dx, dy, dyaw in [(0, 0.24 * P, 0), (0, -0.24 * P, 0), (W / 2 - 0.01, 0, 0),
                         (-(W / 2 - 0.01), 0.2 * P, 0), (0, 0, math.radians(40)),
                         (0, 0, -math.radians(40))]:
        assert city_judge.destination_reached(dest, x + dx, y + dy, yaw + dyaw), (dx, dy, dyaw)


@pytest.mark.parametrize("dest,end", [(FIG2, FIG2_END), (EXP1, EXP1_END)], ids=["fig2", "experiment1"])
def test_beyond_the_criterion_is_not_reached(dest, end):
    x, y, yaw = end
    reached = city_judge.destination_reached
    # along the street, just beyond 0.25 P of the facade centre
    assert not reached(dest, x, y + 0.26 * P, yaw)
    assert not reached(dest, x, y - 0.26 * P, yaw)
    # off the street (beside it, on the pavement)
    assert not reached(dest, x + W / 2 + 0.01, y, yaw)
    assert not reached(dest, x - W / 2 - 0.01, y, yaw)
    # the heading reversed: the landmark on the other side
    ok, why = city_judge.destination_check(dest, x, y, yaw + math.pi)
    assert not ok and "on the right, not the left" in why[0]
    # facing across the street: the landmark ahead or behind, on neither side
    assert not reached(dest, x, y, yaw + math.pi / 2)
    assert not reached(dest, x, y, yaw - math.pi / 2)
    # still walking
    assert not reached(dest, x, y, yaw, standing=False)


def test_the_wrong_street_is_not_reached():
    # Fig. 2: heading south with a landmark on the left, but on x=2 (Burger King's back) or on
    # y=1 at the station's corner.
    assert not city_judge.destination_reached(FIG2, 2 * P, 0.5 * P, -math.pi / 2)
    assert not city_judge.destination_reached(FIG2, 2.75 * P, P, 0.0)
    # Experiment 1: McDonald's is on x=2; the same heading on x=1 or on x=3 is wrong.
    assert not city_judge.destination_reached(EXP1, P, 2.5 * P, math.pi / 2)
    assert not city_judge.destination_reached(EXP1, 3 * P, 2.5 * P, math.pi / 2)
    # the right street, the next segment
    assert not city_judge.destination_reached(EXP1, 2 * P, 1.5 * P, math.pi / 2)


def test_metadata_that_contradicts_the_world_is_an_error():
    with pytest.raises(ValueError):
        city_judge.destination_reached(dict(FIG2, street="x=2", between=["I(2,0)", "I(2,1)"]), *FIG2_END)
    with pytest.raises(ValueError):
        city_judge.destination_reached(dict(FIG2, landmark="Kiosk"), *FIG2_END)
    with pytest.raises(ValueError):
        city_judge.destination_reached(dict(FIG2, side="ahead"), *FIG2_END)


# ---------------------------------------------------------------------------- collisions

def test_collisions_with_buildings_and_obstacles():
    # Fig. 2 on the centre lines: the barrier O1 reaches to 1 cm north of y=1's centre line.
    path = [(0, 0.5 * P), (0, P), (3 * P, P), (3 * P, 0.5 * P)]
    hits = city_judge.collisions(path)
    assert {h.owner for h in hits} == {"obstacle_O1"} and all(h.obstacle for h in hits)
    # ... and on the southern half of y=1 past it, nothing.
    path = [(0, 0.5 * P), (0, P), (1.25 * P, P), (1.3 * P, P - 0.18), (1.7 * P, P - 0.18),
            (1.75 * P, P), (3 * P, P), (3 * P, 0.5 * P)]
    assert city_judge.collisions(path) == []
    # Walking into Lidl's front: a building, not an obstacle.
    hits = city_judge.collisions([(0.5 * P, P), (0.5 * P, 1.5 * P)])
    assert {h.owner for h in hits} == {"lidl"} and not hits[0].obstacle
    # Footsteps: a sole on the pavement is clear, one on the building's corner is not.
    clear = {"x": P - W / 2 - 0.07, "y": P - W / 2 - 0.07, "yaw": 0.0}
    corner = {"x": 0.5 * P + 0.45, "y": 0.5 * P + 0.45, "yaw": 0.3}
    hits = city_judge.collisions([clear, corner])
    assert [h.index for h in hits] == [1] and hits[0].owner == "karstadt"
    # Footprints as polygons: around the cones of O2.
    cone = [(3 * P + 0.15, 1.5 * P - 0.05), (3 * P + 0.3, 1.5 * P - 0.05),
            (3 * P + 0.3, 1.5 * P + 0.05), (3 * P + 0.15, 1.5 * P + 0.05)]
    assert {h.owner for h in city_judge.collisions([cone])} == {"obstacle_O2"}
    assert city_judge.collisions([[(3 * P - 0.3, 1.5 * P), (3 * P - 0.15, 1.5 * P), (3 * P - 0.15, 1.6 * P)]]) == []
    assert city_judge.polygon_distance([(0, 0)], [(1, 0), (2, 0), (2, 1), (1, 1)]) == pytest.approx(1.0)


# ---------------------------------------------------------------------------- the routes' metadata

def heading_of(a, b):
    return math.atan2(b[1] - a[1], b[0] - a[0])


def angle_diff(a, b):
    return abs((a - b + math.pi) % (2 * math.pi) - math.pi)


def test_there_are_the_routes_of_issue_7():
    names = {p.stem for p in METAS}
    assert {"fig2_townhall_to_railway", "experiment1_station_to_mcdonalds",
            "one_wrong_instruction", "two_wrong_instructions"} <= names
    assert len([m for m in METAS if m.parent == ROUTES]) >= 7


@pytest.mark.parametrize("meta_path", METAS, ids=[p.stem for p in METAS])
def test_route_metadata_is_sensible_in_the_city(meta_path):
    meta = load(meta_path)
    assert (ROOT / meta["route"]).is_file()
    for key in ("english", "sketch"):
        if key in meta:
            assert (ROOT / meta[key]).is_file()
    assert meta["expect"] in ("arrive", "refuse")
    assert set(meta["obstacles"]) <= set(CITY.obstacles)
    assert isinstance(meta["reports"], list) and isinstance(meta["notes"], str)
    start = meta["start"]
    sx, sy, syaw = start["x"], start["y"], start["yaw"]
    # The start: on a street centre line, away from the crossroads, heading along the street.
    streets = CITY.on_street_centre_line(sx, sy)
    assert len(streets) == 1, f"start ({sx}, {sy}) is not inside one street segment"
    axis = streets[0][0]
    along = (math.pi / 2) if axis == "x" else 0.0
    assert min(angle_diff(syaw, along), angle_diff(syaw, along + math.pi)) < 1e-5
    # The walk: street centre lines, turning only at crossroads.
    wp = [tuple(p) for p in meta["waypoints"]]
    assert wp[0] == (sx, sy)
    for a, b in zip(wp, wp[1:]):
        assert a[0] == b[0] or a[1] == b[1], f"{a} -> {b} is not along a street"
        assert CITY.on_street_centre_line(*a) and CITY.on_street_centre_line(*b)
        mid = ((a[0] + b[0]) / 2, (a[1] + b[1]) / 2)
        assert CITY.on_street_centre_line(*mid), f"{a} -> {b} leaves the streets"
    if len(wp) > 1:
        assert angle_diff(heading_of(wp[0], wp[1]), syaw) < 1e-5, "the start heading is not the walk's"
    for a, b, c in zip(wp, wp[1:], wp[2:]):
        if angle_diff(heading_of(a, b), heading_of(b, c)) > 1e-6:
            assert len(CITY.on_street_centre_line(*b)) == 2, f"a turn at {b}, which is no crossroads"
    length = sum(math.dist(a, b) for a, b in zip(wp, wp[1:]))
    assert meta["length_m"] == pytest.approx(length)
    assert length <= 8.0 + 1e-9
    # The obstacles it passes are the ones it names; it touches no building on the centre line.
    hits = city_judge.collisions(wp) if len(wp) > 1 else []
    assert not [h for h in hits if not h.obstacle], hits
    passed = set()
    for name, ob in CITY.obstacles.items():
        line, (lo, hi) = CITY.street_segment(ob.street, ob.between)
        for a, b in zip(wp, wp[1:]):
            k = 0 if ob.street[0] == "x" else 1
            if a[k] == b[k] == line and min(a[1 - k], b[1 - k]) < (lo + hi) / 2 < max(a[1 - k], b[1 - k]):
                passed.add(name)
    assert passed == set(meta["obstacles"])
    # The destination: a definite landmark on the named street and side; the walk ends there.
    dest = meta["destination"]
    lm = CITY.landmarks[dest["landmark"]]
    assert city_judge.parse_street(dest["street"]) == lm.street
    assert set(city_judge.parse_between(dest["between"])) == set(lm.between)
    if meta["expect"] == "arrive":
        end_yaw = heading_of(wp[-2], wp[-1])
        assert city_judge.destination_check(meta, *wp[-1], end_yaw) == (True, [])
        assert not city_judge.destination_reached(meta, *wp[-1], end_yaw + math.pi)
    else:
        assert length == 0 and not city_judge.destination_reached(meta, sx, sy, syaw)
    if "unrecognisable" in meta:
        u = meta["unrecognisable"]
        assert u["landmark"] in CITY.landmarks and (ROOT / "worlds" / "textures" / (u["texture"] + ".png")).is_file()
        assert u["landmark"] != dest["landmark"] and "fallback" in u["reports"]
