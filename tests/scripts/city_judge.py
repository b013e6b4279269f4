#!/usr/bin/python3
"""The judge of route-following runs in the miniature city (shared/CITY.md): what the world
file says about where things are, for tests and reports only (the robot never reads it).

    import city_judge
    city = city_judge.City()                      # worlds/miniature_city.world
    city.landmarks["Lidl"].facade                 # (x, y) of the identifying facade's centre
    city_judge.destination_reached(meta, x, y, yaw, standing=True)
    city_judge.collisions(path_or_footprints)     # [] when nothing was touched

Reads the SDF world written by worlds/generate_city.py: <ril:city pitch street_width>, the
models' <ril:landmark> (name, class, definite, block, faces "x=i"|"y=j", between
"I(a,b) I(c,d)", facade: the name of the visual whose local -y axis is the outward normal of
the identifying face) and <ril:obstacle> (name, street, between), and every model's collision
boxes. ROS-free, the standard library only (PyYAML for load_route_meta), so rostest scripts
and pytest can both import it (add tests/scripts to sys.path).

Conventions: the world frame of CITY.md (origin at I(0,0), x east, y north), I(i,j) at
(i P, j P); a street "x=i" is the line x = i P (it runs north-south), "y=j" the line y = j P;
yaw in radians from +x, counter-clockwise.
"""
import math
import pathlib
import re
import xml.etree.ElementTree as ET

ROOT = pathlib.Path(__file__).resolve().parents[2]
WORLD = ROOT / "worlds" / "miniature_city.world"
NS = "{urn:ril-nav:miniature-city}"

# The robot (src/ode_humanoid_sim/urdf/humanoid.urdf): the sole's footprint and the radius
# of the disc a base_link trajectory point stands for (half the shoulder width, rounded up).
SOLE_SIZE = (0.16, 0.09)
ROBOT_RADIUS = 0.1
# A robot standing at its destination heads along the street: within this of one of the
# street's two directions (beyond it, it faces across the street and the landmark is ahead
# or behind, on neither side).
HEADING_TOLERANCE = math.pi / 4

_INTERSECTION = re.compile(r"\s*I\(\s*(-?\d+)\s*,\s*(-?\d+)\s*\)\s*")


def parse_intersection(text):
    """'I(3,1)' -> (3, 1)."""
    m = _INTERSECTION.fullmatch(text)
    if not m:
        raise ValueError("not an intersection I(i,j): %r" % (text,))
    return int(m.group(1)), int(m.group(2))


def parse_between(value):
    """'I(0,0) I(0,1)' or ['I(0,0)', 'I(0,1)'] -> ((0, 0), (0, 1))."""
    if isinstance(value, str):
        value = re.findall(r"I\([^)]*\)", value)
    items = [parse_intersection(v) if isinstance(v, str) else tuple(v) for v in value]
    if len(items) != 2:
        raise ValueError("between needs two intersections: %r" % (value,))
    return items[0], items[1]


def parse_street(text):
    """'x=3' -> ('x', 3)."""
    m = re.fullmatch(r"\s*([xy])\s*=\s*(-?\d+)\s*", str(text))
    if not m:
        raise ValueError("not a street x=i or y=j: %r" % (text,))
    return m.group(1), int(m.group(2))


def street_name(street):
    return "%s=%d" % street


def _pose(text):
    vals = [float(v) for v in (text or "0 0 0 0 0 0").split()]
    vals += [0.0] * (6 - len(vals))
    return vals


class Rect:
    """A footprint: a convex polygon in the ground plane (counter-clockwise corners) with the
    height band of the solid above it, and what it belongs to."""

    def __init__(self, corners, zmin, zmax, owner, part):
        self.corners = [tuple(c) for c in corners]
        self.zmin, self.zmax = zmin, zmax
        self.owner, self.part = owner, part
        xs, ys = zip(*self.corners)
        self.lo, self.hi = (min(xs), min(ys)), (max(xs), max(ys))

    def __repr__(self):
        return "Rect(%s/%s, x %.3f..%.3f, y %.3f..%.3f)" % (
            self.owner, self.part, self.lo[0], self.hi[0], self.lo[1], self.hi[1])


class Landmark:
    """A definite landmark of CITY.md's table as the world builds it."""

    def __init__(self, name, cls, block, street, between, facade, normal, model):
        self.name, self.cls, self.block = name, cls, block
        self.street = street              # ('x', 3)
        self.between = between            # ((3, 0), (3, 1))
        self.facade = facade              # (x, y) centre of the identifying face
        self.normal = normal              # outward unit normal (nx, ny), towards the street
        self.model = model

    @property
    def street_side(self):
        """The side of its street the landmark stands on: 'west', 'east', 'south', 'north'."""
        nx, ny = self.normal
        if abs(nx) > abs(ny):
            return "west" if nx > 0 else "east"
        return "south" if ny > 0 else "north"

    def __repr__(self):
        return "Landmark(%s, %s, faces %s between I%s I%s, facade (%.3f, %.3f), %s side)" % (
            self.name, self.cls, street_name(self.street), self.between[0], self.between[1],
            self.facade[0], self.facade[1], self.street_side)


class Obstacle:
    """An obstacle the robot does not know about: its parts' footprints and their
    axis-aligned bounding rectangle (xmin, ymin, xmax, ymax)."""

    def __init__(self, name, street, between, parts):
        self.name, self.street, self.between, self.parts = name, street, between, parts
        self.box = (min(p.lo[0] for p in parts), min(p.lo[1] for p in parts),
                    max(p.hi[0] for p in parts), max(p.hi[1] for p in parts))

    def __repr__(self):
        return "Obstacle(%s on %s, x %.3f..%.3f, y %.3f..%.3f)" % (
            self.name, street_name(self.street), self.box[0], self.box[2], self.box[1], self.box[3])


class City:
    """The world file read for judging."""

    def __init__(self, world=WORLD):
        self.path = pathlib.Path(world)
        root = ET.parse(str(self.path)).getroot()
        w = root.find("world")
        city = w.find(NS + "city")
        if city is None:
            raise ValueError("%s: no <ril:city> element" % self.path)
        self.pitch = float(city.get("pitch"))
        self.street_width = float(city.get("street_width"))
        self.landmarks = {}      # definite landmarks by name
        self.obstacles = {}      # by name: O1, O2, O3
        self.buildings = []      # Rect footprints of every collision box that is no obstacle
        self.crossroads = {}     # (i, j) -> (x, y)
        for model in w.findall("model"):
            self._read_model(model)
        ij = [k for k in self.crossroads]
        self.n = 1 + max(max(i for i, _ in ij), max(j for _, j in ij)) if ij else 4

    # ---- reading

    def _read_model(self, model):
        name = model.get("name")
        mx, my, _, _, _, myaw = _pose(model.findtext("pose"))
        link = model.find("link")
        boxes = []          # (kind, element name, Rect)
        visuals = {}
        if link is not None:
            for kind in ("visual", "collision"):
                for el in link.findall(kind):
                    size = el.find("geometry/box/size")
                    if size is None:
                        continue
                    sx, sy, sz = (float(v) for v in size.text.split())
                    px, py, pz, _, _, pyaw = _pose(el.findtext("pose"))
                    c, s = math.cos(myaw), math.sin(myaw)
                    cx, cy = mx + c * px - s * py, my + s * px + c * py
                    yaw = myaw + pyaw
                    cc, ss = math.cos(yaw), math.sin(yaw)
                    corners = [(cx + cc * u - ss * v, cy + ss * u + cc * v)
                               for u, v in ((-sx / 2, -sy / 2), (sx / 2, -sy / 2),
                                            (sx / 2, sy / 2), (-sx / 2, sy / 2))]
                    rect = Rect(corners, pz - sz / 2, pz + sz / 2, name, el.get("name"))
                    if kind == "collision":
                        boxes.append(rect)
                    else:
                        visuals[el.get("name")] = (cx, cy, yaw, el)
        lm = model.find(NS + "landmark")
        ob = model.find(NS + "obstacle")
        if ob is not None:
            self.obstacles[ob.get("name")] = Obstacle(
                ob.get("name"), parse_street(ob.get("street")), parse_between(ob.get("between")),
                boxes)
            return
        self.buildings += boxes
        if lm is None:
            return
        if lm.get("definite") != "true":
            if lm.get("at"):
                self.crossroads[parse_intersection(lm.get("at"))] = (mx, my)
            return
        facade = visuals[lm.get("facade")]
        fx, fy, fyaw, _ = facade
        normal = (math.sin(fyaw), -math.cos(fyaw))   # the visual's local -y axis
        bx, by = (int(v) for v in lm.get("block").split())
        self.landmarks[lm.get("name")] = Landmark(
            lm.get("name"), lm.get("class"), (bx, by), parse_street(lm.get("faces")),
            parse_between(lm.get("between")), (fx, fy), normal, name)

    # ---- geometry

    def intersection(self, ij):
        return ij[0] * self.pitch, ij[1] * self.pitch

    def street_segment(self, street, between):
        """Checks that `between` are two neighbouring intersections on `street`; returns the
        street line's coordinate and the segment's range along it."""
        axis, idx = street
        a, b = between
        k = 0 if axis == "x" else 1           # the coordinate that is fixed on the street
        if a[k] != idx or b[k] != idx or abs(a[1 - k] - b[1 - k]) != 1:
            raise ValueError("I%s and I%s are not neighbours on street %s" % (a, b, street_name(street)))
        lo, hi = sorted((a[1 - k], b[1 - k]))
        return idx * self.pitch, (lo * self.pitch, hi * self.pitch)

    def on_street_centre_line(self, x, y, tol=1e-6):
        """The streets (as ('x', i) / ('y', j)) whose centre line passes through (x, y) within
        tol, inside the grid."""
        out = []
        top = (self.n - 1) * self.pitch
        for i in range(self.n):
            if abs(x - i * self.pitch) <= tol and -tol <= y <= top + tol:
                out.append(("x", i))
            if abs(y - i * self.pitch) <= tol and -tol <= x <= top + tol:
                out.append(("y", i))
        return out

    def side_of(self, street, heading_sign, point):
        """'left' or 'right': where `point` lies for a robot on `street` heading along it in
        the +axis (heading_sign > 0) or -axis direction."""
        axis, idx = street
        line = idx * self.pitch
        if axis == "x":          # runs north (+y): left is west (-x)
            lateral = -(point[0] - line)
        else:                    # runs east (+x): left is north (+y)
            lateral = point[1] - line
        lateral *= heading_sign
        return "left" if lateral > 0 else "right"


_CITY = {}


def city(world=WORLD):
    """The City of a world file, read once."""
    key = str(pathlib.Path(world).resolve())
    if key not in _CITY:
        _CITY[key] = City(world)
    return _CITY[key]


# ---------------------------------------------------------------------------- destination

def destination_check(meta, pose_x, pose_y, pose_yaw, standing=True, world=WORLD,
                      heading_tolerance=HEADING_TOLERANCE):
    """CITY.md's destination criterion, with the reasons: (reached, [reasons it is not]).

    meta is a route's metadata (a dict with 'destination') or the destination itself:
    {landmark, side: left|right, street: "x=3", between: ["I(3,0)", "I(3,1)"]}. Reached when
    the robot stands still (standing), on the named street segment (within half the street
    width of its centre line, between the two intersections), within 0.25 P of the landmark's
    facade centre along the street, heading along the street (within heading_tolerance) so
    that the landmark is on the named side. Metadata that contradicts the world (the landmark
    does not face that street) raises ValueError."""
    c = city(world)
    dest = meta.get("destination", meta)
    name = dest["landmark"]
    if name not in c.landmarks:
        raise ValueError("no definite landmark %r in %s" % (name, c.path))
    lm = c.landmarks[name]
    street = parse_street(dest["street"])
    between = parse_between(dest["between"])
    side = str(dest["side"]).lower()
    if side not in ("left", "right"):
        raise ValueError("destination side must be left or right: %r" % (dest["side"],))
    if street != lm.street or set(between) != set(lm.between):
        raise ValueError("%s faces %s between I%s I%s, not %s between I%s I%s" % (
            name, street_name(lm.street), lm.between[0], lm.between[1], street_name(street),
            between[0], between[1]))
    line, (lo, hi) = c.street_segment(street, between)
    along, across = (pose_y, pose_x) if street[0] == "x" else (pose_x, pose_y)
    facade_along = lm.facade[1] if street[0] == "x" else lm.facade[0]
    reasons = []
    if not standing:
        reasons.append("not standing still")
    if abs(across - line) > c.street_width / 2 or not lo <= along <= hi:
        reasons.append("not on street %s between I%s and I%s" % (street_name(street), *between))
    if abs(along - facade_along) > 0.25 * c.pitch:
        reasons.append("%.3f m from %s's facade centre along the street (at most %.3f)" % (
            abs(along - facade_along), name, 0.25 * c.pitch))
    ux, uy = (0.0, 1.0) if street[0] == "x" else (1.0, 0.0)
    dot = math.cos(pose_yaw) * ux + math.sin(pose_yaw) * uy
    if abs(dot) < math.cos(heading_tolerance):
        reasons.append("heading %.0f deg is across the street, %s is on neither side" % (
            math.degrees(pose_yaw), name))
    else:
        seen = c.side_of(street, 1.0 if dot > 0 else -1.0, lm.facade)
        if seen != side:
            reasons.append("%s is on the %s, not the %s" % (name, seen, side))
    return not reasons, reasons


def destination_reached(meta, pose_x, pose_y, pose_yaw, standing=True, world=WORLD):
    """True when the pose meets CITY.md's destination criterion (see destination_check)."""
    return destination_check(meta, pose_x, pose_y, pose_yaw, standing, world)[0]


# ---------------------------------------------------------------------------- collisions

def _seg_dist(p, a, b):
    ax, ay = a
    dx, dy = b[0] - ax, b[1] - ay
    L = dx * dx + dy * dy
    t = 0.0 if L == 0 else max(0.0, min(1.0, ((p[0] - ax) * dx + (p[1] - ay) * dy) / L))
    return math.hypot(p[0] - ax - t * dx, p[1] - ay - t * dy)


def _inside(p, poly):
    """p inside the convex polygon (either orientation), boundary included."""
    sign = 0
    n = len(poly)
    for k in range(n):
        a, b = poly[k], poly[(k + 1) % n]
        cr = (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0])
        if abs(cr) < 1e-12:
            continue
        s = 1 if cr > 0 else -1
        if sign and s != sign:
            return False
        sign = s
    return True


def _segments_cross(a, b, c, d):
    def orient(p, q, r):
        return (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0])
    o1, o2, o3, o4 = orient(a, b, c), orient(a, b, d), orient(c, d, a), orient(c, d, b)
    return (o1 * o2 < 0) and (o3 * o4 < 0)


def polygon_distance(p, q):
    """Distance between two convex polygons (0 when they overlap or touch); a polygon may be
    a point or a segment (one or two corners)."""
    if len(p) >= 3 and any(_inside(v, p) for v in q):
        return 0.0
    if len(q) >= 3 and any(_inside(v, q) for v in p):
        return 0.0
    pe = [(p[k], p[(k + 1) % len(p)]) for k in range(len(p))] if len(p) > 1 else [(p[0], p[0])]
    qe = [(q[k], q[(k + 1) % len(q)]) for k in range(len(q))] if len(q) > 1 else [(q[0], q[0])]
    for a, b in pe:
        for c, d in qe:
            if _segments_cross(a, b, c, d):
                return 0.0
    best = math.inf
    for a, b in pe:
        for v in q:
            best = min(best, _seg_dist(v, a, b))
    for c, d in qe:
        for v in p:
            best = min(best, _seg_dist(v, c, d))
    return best


def sole_polygon(x, y, yaw, size=SOLE_SIZE):
    """The corners of a sole of `size` (length along yaw, width) centred at (x, y)."""
    L, W = size
    c, s = math.cos(yaw), math.sin(yaw)
    return [(x + c * u - s * v, y + s * u + c * v)
            for u, v in ((-L / 2, -W / 2), (L / 2, -W / 2), (L / 2, W / 2), (-L / 2, W / 2))]


class Collision:
    def __init__(self, index, rect, distance):
        self.index, self.owner, self.part, self.distance = index, rect.owner, rect.part, distance
        self.obstacle = rect.owner.startswith("obstacle_")

    def __repr__(self):
        return "Collision(#%d with %s/%s, clearance %.3f)" % (self.index, self.owner, self.part,
                                                             self.distance)


def _shapes(items, radius):
    """[(index, polygon, clearance)] of footprints, or of a path's segments with its radius."""
    items = list(items)
    if not items:
        return []
    first = items[0]
    if isinstance(first, dict):                   # footsteps: {x, y, yaw[, size]}
        return [(k, sole_polygon(f["x"], f["y"], f.get("yaw", 0.0),
                                 f.get("size", SOLE_SIZE)), 0.0) for k, f in enumerate(items)]
    if hasattr(first[0], "__len__"):              # polygons: [(x, y), ...]
        return [(k, [tuple(v) for v in poly], 0.0) for k, poly in enumerate(items)]
    pts = [(float(p[0]), float(p[1])) for p in items]   # a path of (x, y[, yaw]) points
    if len(pts) == 1:
        return [(0, [pts[0]], radius)]
    return [(k, [pts[k], pts[k + 1]], radius) for k in range(len(pts) - 1)]


def collisions(footprints_or_path, radius=ROBOT_RADIUS, world=WORLD, max_height=None):
    """What a run touched: [Collision] (empty when nothing), one per (item, solid) pair.

    footprints_or_path is either
      - footsteps: dicts {x, y, yaw[, size: (length, width)]} (a sole, SOLE_SIZE by default),
      - footprints: polygons, each a list of (x, y) corners (convex),
      - a path: (x, y) or (x, y, yaw) points of the robot's trajectory; each segment between
        consecutive points is swept by a disc of `radius`.
    Solids are every collision box of the world: buildings (landmarks and ordinary ones) and
    the obstacles O1..O3; with max_height, only those whose bottom is below it."""
    c = city(world)
    solids = c.buildings + [p for o in c.obstacles.values() for p in o.parts]
    if max_height is not None:
        solids = [s for s in solids if s.zmin < max_height]
    out = []
    for index, poly, clearance in _shapes(footprints_or_path, radius):
        xs, ys = zip(*poly)
        lo, hi = (min(xs) - clearance, min(ys) - clearance), (max(xs) + clearance, max(ys) + clearance)
        for s in solids:
            if lo[0] > s.hi[0] or hi[0] < s.lo[0] or lo[1] > s.hi[1] or hi[1] < s.lo[1]:
                continue
            d = polygon_distance(poly, s.corners)
            if d <= clearance:
                out.append(Collision(index, s, d))
    return out


def load_route_meta(path):
    """A route's metadata (tests/data/routes/NAME.yaml) as a dict."""
    import yaml  # python3-yaml; only needed here
    with open(str(path)) as f:
        return yaml.safe_load(f)
