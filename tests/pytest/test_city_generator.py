"""worlds/generate_city.py and the committed miniature city: the layout of shared/CITY.md at any
pitch and street width, no drift between generator and world, logos fit for SIFT and hue."""
import itertools
import math
import pathlib
import subprocess
import xml.etree.ElementTree as ET

import cv2
import numpy as np
import pytest

from city_md import LANDMARKS

WORLDS = pathlib.Path(__file__).resolve().parents[2] / "worlds"
GENERATOR = WORLDS / "generate_city.py"
RIL = "{urn:ril-nav:miniature-city}"
ROBOT_HEIGHT = 0.57


def generate(out_dir, *args):
    subprocess.run(["/usr/bin/python3", str(GENERATOR), "--out-dir", str(out_dir), *args],
                   check=True, timeout=120, capture_output=True)
    return out_dir / "miniature_city.world"


def pose_matrix(text):
    x, y, z, roll, pitch, yaw = (float(v) for v in (text or "0 0 0 0 0 0").split())
    cr, sr, cp, sp, cy, sy = (math.cos(roll), math.sin(roll), math.cos(pitch), math.sin(pitch),
                              math.cos(yaw), math.sin(yaw))
    t = np.eye(4)
    t[:3, :3] = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]]) @ \
        np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]]) @ \
        np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    t[:3, 3] = (x, y, z)
    return t


class Box:
    def __init__(self, model, el, parent):
        self.model = model
        self.name = el.get("name")
        self.pose = parent @ pose_matrix(el.findtext("pose"))
        self.size = np.array([float(v) for v in el.find("geometry/box/size").text.split()])
        self.texture = el.findtext("material/pbr/metal/albedo_map")
        corners = np.array(list(itertools.product(*[(-s / 2, s / 2) for s in self.size])))
        world = corners @ self.pose[:3, :3].T + self.pose[:3, 3]
        self.lo, self.hi = world.min(0), world.max(0)

    def overlaps_xy(self, lo, hi):
        return bool(np.all(self.lo[:2] < hi) and np.all(self.hi[:2] > lo))


class World:
    def __init__(self, path):
        self.path = pathlib.Path(path)
        self.root = ET.parse(path).getroot()
        world = self.root.find("world")
        city = world.find(RIL + "city")
        self.P, self.W = float(city.get("pitch")), float(city.get("street_width"))
        self.models = {}
        self.visuals, self.collisions = [], []
        self.landmarks, self.obstacles = [], {}
        for m in world.findall("model"):
            name = m.get("name")
            mp = pose_matrix(m.findtext("pose"))
            self.models[name] = mp
            for link in m.findall("link"):
                lp = mp @ pose_matrix(link.findtext("pose"))
                self.visuals += [Box(name, v, lp) for v in link.findall("visual")]
                self.collisions += [Box(name, c, lp) for c in link.findall("collision")]
            for lm in m.findall(RIL + "landmark"):
                self.landmarks.append((name, dict(lm.attrib)))
            for ob in m.findall(RIL + "obstacle"):
                self.obstacles[ob.get("name")] = (name, dict(ob.attrib))

    def visual(self, model, name):
        return next(v for v in self.visuals if v.model == model and v.name == name)

    def facade(self, model_name, attrs):
        """Centre and outward normal of a landmark's facade: the visual's local -y face."""
        v = self.visual(model_name, attrs["facade"])
        normal = -v.pose[:3, 1]
        return v.pose[:3, 3] + normal * v.size[1] / 2, normal, v


def street_area(P, W, axis, idx, a, b):
    """Driving area of the street segment between intersections a and b (excl. crossroads)."""
    if axis == "x":
        lo = (idx * P - W / 2, min(a[1], b[1]) * P + W / 2)
        hi = (idx * P + W / 2, max(a[1], b[1]) * P - W / 2)
    else:
        lo = (min(a[0], b[0]) * P + W / 2, idx * P - W / 2)
        hi = (max(a[0], b[0]) * P - W / 2, idx * P + W / 2)
    return np.array(lo), np.array(hi)


def all_street_areas(P, W):
    """Every street segment and every crossroads of the grid."""
    out = []
    for k in range(4):
        for j in range(3):
            out.append((("x", k, (k, j), (k, j + 1)),) + street_area(P, W, "x", k, (k, j), (k, j + 1)))
            out.append((("y", k, (j, k), (j + 1, k)),) + street_area(P, W, "y", k, (j, k), (j + 1, k)))
        for j in range(4):
            c = np.array((k * P, j * P))
            out.append((("I", k, j), c - W / 2, c + W / 2))
    return out


def check_layout(w):
    P, W = w.P, w.W
    hw = W / 2
    by_name = {}
    for model, attrs in w.landmarks:
        by_name.setdefault(attrs["name"], []).append((model, attrs))

    # the definite landmarks of the table, their facades on the named street side
    for name, cls, block, (axis, idx), (a, b) in LANDMARKS:
        assert len(by_name.get(name, [])) == 1, name
        model, attrs = by_name[name][0]
        assert attrs["class"] == cls and attrs["definite"] == "true", name
        assert attrs["block"] == "%d %d" % block and attrs["faces"] == "%s=%d" % (axis, idx)
        centre, normal, _ = w.facade(model, attrs)
        k = 0 if axis == "x" else 1          # coordinate across the street
        block_lo = block[k] * P
        inward = 1.0 if block_lo == idx * P else -1.0  # from the street into the block
        across = (centre[k] - idx * P) * inward
        assert hw < across < hw + 0.25 * P, (name, centre)
        along = centre[1 - k]
        lo, hi = sorted((a[1 - k] * P, b[1 - k] * P))
        assert lo + hw < along < hi - hw, (name, centre)
        expected = np.zeros(3)
        expected[k] = -inward
        assert normal @ expected > 0.999, (name, normal)

    # crossroads: one alike patch at each of the 16 intersections
    cross = by_name["CrossRoads"]
    assert sorted(a["at"] for _, a in cross) == sorted(
        "I(%d,%d)" % (i, j) for i in range(4) for j in range(4))
    textures = set()
    for model, attrs in cross:
        i, j = (int(v) for v in attrs["at"][2:-1].split(","))
        assert attrs["class"] == "Color" and attrs["definite"] == "false"
        patches = [v for v in w.visuals if v.model == model]
        assert len(patches) == 1
        assert np.allclose(patches[0].pose[:2, 3], (i * P, j * P), atol=1e-6)
        assert np.allclose(patches[0].hi[:2] - patches[0].lo[:2], (W, W), atol=1e-4)
        textures.add(patches[0].texture)
    assert len(textures) == 1

    # a building with a pavement in every other block; none in the parking lot
    landmark_blocks = {c[2] for c in LANDMARKS}
    buildings = {a["block"]: m for m, a in by_name["Building"]}
    for bx, by in itertools.product(range(-1, 4), repeat=2):
        centre = np.array(((bx + 0.5) * P, (by + 0.5) * P))
        inside = [c for c in w.collisions if c.overlaps_xy(centre - 1e-3, centre + 1e-3)]
        if (bx, by) == (2, 1):
            assert not inside and "%d %d" % (bx, by) not in buildings
            assert not [c for c in w.collisions
                        if c.overlaps_xy(centre - (P - W) / 2, centre + (P - W) / 2)]
            continue
        assert inside, (bx, by)
        if (bx, by) not in landmark_blocks:
            assert "%d %d" % (bx, by) in buildings, (bx, by)
            assert all(0.75 * 1.5 * ROBOT_HEIGHT < c.hi[2] < 1.25 * 1.5 * ROBOT_HEIGHT
                       for c in inside), (bx, by)
    for c in w.collisions:  # pavements: buildings stay 5 cm off every street
        if c.model.startswith("obstacle_"):
            continue
        for street, lo, hi in all_street_areas(P, W):
            assert not c.overlaps_xy(lo - 0.05, hi + 0.05), (c.model, c.name, street)

    # streets free but for O1-O3, where CITY.md puts them
    expected = {"O1": ("y", 1, (1, 1), (2, 1)), "O2": ("x", 3, (3, 1), (3, 2)),
                "O3": ("y", 2, (2, 2), (3, 2))}
    assert set(w.obstacles) == set(expected)
    for name, (axis, idx, a, b) in expected.items():
        model, attrs = w.obstacles[name]
        assert attrs["street"] == "%s=%d" % (axis, idx)
        assert attrs["between"] == "I(%d,%d) I(%d,%d)" % (a + b)
        lo, hi = street_area(P, W, axis, idx, a, b)
        boxes = [c for c in w.collisions if c.model == model]
        assert boxes and all(np.all(c.lo[:2] >= lo - 1e-6) and np.all(c.hi[:2] <= hi + 1e-6)
                             for c in boxes), name
        for street, slo, shi in all_street_areas(P, W):
            if street != (axis, idx, a, b):
                assert not any(c.overlaps_xy(slo, shi) for c in boxes), (name, street)
    o1 = [c for c in w.collisions if c.model == w.obstacles["O1"][0]]
    y0, y1 = min(c.lo[1] for c in o1), max(c.hi[1] for c in o1)
    x0, x1 = min(c.lo[0] for c in o1), max(c.hi[0] for c in o1)
    assert P - 1e-6 <= y0 <= P + 0.05 * W and y1 >= P + 0.45 * W  # the northern half only
    assert abs((x0 + x1) / 2 - 1.5 * P) < 0.02 * P               # mid-block
    o2 = [c for c in w.collisions if c.model == w.obstacles["O2"][0]]
    cones = {(round(c.pose[0, 3], 4), round(c.pose[1, 3], 4)) for c in o2}
    assert len(cones) == 3
    west_gap = min(c.lo[0] for c in o2) - (3 * P - hw)
    assert west_gap >= 0.5 * W                                    # a lane to pass
    o3 = [c for c in w.collisions if c.model == w.obstacles["O3"][0]]
    y0, y1 = min(c.lo[1] for c in o3), max(c.hi[1] for c in o3)
    assert abs((y0 + y1) / 2 - 2 * P) < 0.02 * W                   # in the middle
    assert min(y0 - (2 * P - hw), (2 * P + hw) - y1) >= 0.3 * W     # room on either side
    return {"O2_lane": west_gap, "O3_room": min(y0 - (2 * P - hw), (2 * P + hw) - y1)}


def test_committed_world_is_what_the_generator_writes(tmp_path):
    world = generate(tmp_path)
    assert world.read_text() == (WORLDS / "miniature_city.world").read_text()
    fresh = sorted(p.name for p in (tmp_path / "textures").glob("*.png"))
    committed = sorted(p.name for p in (WORLDS / "textures").glob("*.png"))
    assert fresh == committed
    for name in fresh:
        a = cv2.imread(str(tmp_path / "textures" / name), cv2.IMREAD_UNCHANGED)
        b = cv2.imread(str(WORLDS / "textures" / name), cv2.IMREAD_UNCHANGED)
        assert a.shape == b.shape and np.array_equal(a, b), name


def test_committed_world_has_the_city_layout():
    w = World(WORLDS / "miniature_city.world")
    assert (w.P, w.W) == (2.0, 0.8)
    room = check_layout(w)
    # the robot is about 0.26 m across its arms
    assert room["O2_lane"] >= 0.3 - 1e-9 and room["O3_room"] >= 0.3 - 1e-9


@pytest.mark.parametrize("pitch,width", [(3.0, 1.0), (1.6, 0.5)])
def test_other_pitch_and_street_width_give_the_same_city_scaled(tmp_path, pitch, width):
    w = World(generate(tmp_path, "--pitch", str(pitch), "--street-width", str(width)))
    assert (w.P, w.W) == (pitch, width)
    check_layout(w)
    ref = World(WORLDS / "miniature_city.world")
    assert set(w.models) == set(ref.models)
    for name, pose in ref.models.items():  # every model sits on the grid: it scales with P
        if not name.startswith("obstacle_"):
            assert np.allclose(w.models[name][:3, 3], pose[:3, 3] * pitch / ref.P), name
    # street surfaces and kerbs follow the street width
    assert np.isclose(w.visual("streets", "street_x2").size[0], width)
    kerbs = [v for v in w.visuals if v.name.startswith("kerb_x1_01")]
    assert np.isclose(max(v.hi[0] for v in kerbs) - min(v.lo[0] for v in kerbs), width)


def test_generator_is_deterministic_and_the_seed_varies_only_ordinary_buildings(tmp_path):
    a = generate(tmp_path / "a", "--seed", "7").read_text()
    assert a == generate(tmp_path / "b", "--seed", "7").read_text()
    c = World(generate(tmp_path / "c", "--seed", "8"))
    assert c.path.read_text() != a
    check_layout(c)
    ref = World(WORLDS / "miniature_city.world")
    for name, attrs in ref.landmarks:
        if attrs["name"] not in ("Building",):
            assert np.allclose(c.models[name], ref.models[name])


def dominant_hue(img):
    hsv = cv2.cvtColor(img, cv2.COLOR_BGR2HSV)
    coloured = (hsv[..., 1] > 80) & (hsv[..., 2] > 50)
    hist = np.bincount(hsv[..., 0][coloured].ravel(), minlength=180).astype(float)
    hist = sum(np.roll(hist, k) for k in range(-3, 4))  # +-6 degrees
    return int(hist.argmax()), coloured.mean()


def hue_distance(a, b):
    d = abs(a - b) % 180
    return min(d, 180 - d)


def test_logos_have_many_sift_keypoints_and_their_own_dominant_hues():
    w = World(WORLDS / "miniature_city.world")
    sift = cv2.SIFT_create()
    hues = {}
    for model, attrs in w.landmarks:
        if attrs["class"] not in ("Symbol", "Color"):
            continue
        texture = w.visual(model, attrs.get("facade", "patch")).texture
        img = cv2.imread(str(WORLDS / texture))
        assert img is not None, texture
        hue, coloured = dominant_hue(img)
        assert coloured > 0.5, attrs["name"]
        hues[attrs["name"]] = hue
        if attrs["class"] == "Symbol":
            keypoints = sift.detect(cv2.cvtColor(img, cv2.COLOR_BGR2GRAY), None)
            assert len(keypoints) >= 100, (attrs["name"], len(keypoints))
    assert {"KarStadt", "Lidl", "BurgerKing", "McDonalds", "Saturn", "Parking",
            "CrossRoads"} <= set(hues)
    for (a, ha), (b, hb) in itertools.combinations(hues.items(), 2):
        if a != b:
            assert hue_distance(ha, hb) >= 10, (a, ha, b, hb)  # 20 degrees apart


def test_world_uses_boxes_and_small_textures_only():
    text = (WORLDS / "miniature_city.world").read_text()
    root = ET.fromstring(text)
    geometries = [g for g in root.iter("geometry")]
    assert geometries and all([c.tag for c in g] == ["box"] for g in geometries)
    referenced = {e.text for e in root.iter("albedo_map")}
    on_disk = {"textures/" + p.name for p in (WORLDS / "textures").glob("*.png")}
    assert referenced == on_disk
    total = 0
    for rel in sorted(on_disk):
        img = cv2.imread(str(WORLDS / rel), cv2.IMREAD_UNCHANGED)
        assert img is not None and max(img.shape[:2]) <= 256, rel
        total += (WORLDS / rel).stat().st_size
    assert total < 2_000_000
