"""The miniature city (shared/CITY.md) as its world file builds it: landmarks, obstacles,
building footprints and crossroads, read from the SDF that worlds/generate_city.py writes. For
the test judges and the run report only: the robot never reads it.

    from route_evaluation import city_world
    city = city_world.city("worlds/miniature_city.world")   # read once per file
    city.landmarks["Lidl"].facade       # (x, y) of the identifying facade's centre
    city.obstacles["O1"].box            # (xmin, ymin, xmax, ymax)
    city.buildings                      # Rect footprints of every solid that is no obstacle

Reads <ril:city pitch street_width>, the models' <ril:landmark> (name, class, definite, block,
faces "x=i"|"y=j", between "I(a,b) I(c,d)", facade: the name of the visual whose local -y axis
is the outward normal of the identifying face; indefinite ones with at "I(i,j)" are the
crossroads) and <ril:obstacle> (name, street, between), every model's collision boxes and the
ground footprints of its visual boxes. ROS-free, the standard library only.

Conventions: the world frame of CITY.md (origin at I(0,0), x east, y north), I(i,j) at
(i P, j P); a street "x=i" is the line x = i P (it runs north-south), "y=j" the line y = j P;
yaw in radians from +x, counter-clockwise.
"""
import math
import pathlib
import re
import xml.etree.ElementTree as ET

NS = "{urn:ril-nav:miniature-city}"

# The robot's sole (src/ode_humanoid_sim/urdf/humanoid.urdf): length along its heading, width.
SOLE_SIZE = (0.16, 0.09)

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
    """The city a world file builds."""

    def __init__(self, world):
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
        self.visuals = {}        # model name -> [Rect] ground footprints of its visual boxes
        for model in w.findall("model"):
            self._read_model(model)
        ij = [k for k in self.crossroads]
        self.n = 1 + max(max(i for i, _ in ij), max(j for _, j in ij)) if ij else 4

    # ---- reading

    def _read_model(self, model):
        name = model.get("name")
        mx, my, _, _, _, myaw = _pose(model.findtext("pose"))
        link = model.find("link")
        boxes = []          # collision Rects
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
                        self.visuals.setdefault(name, []).append(rect)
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


def city(world):
    """The City of a world file, read once."""
    key = str(pathlib.Path(world).resolve())
    if key not in _CITY:
        _CITY[key] = City(world)
    return _CITY[key]


def sole_polygon(x, y, yaw, size=SOLE_SIZE):
    """The corners of a sole of `size` (length along yaw, width) centred at (x, y)."""
    L, W = size
    c, s = math.cos(yaw), math.sin(yaw)
    return [(x + c * u - s * v, y + s * u + c * v)
            for u, v in ((-L / 2, -W / 2), (L / 2, -W / 2), (L / 2, W / 2), (-L / 2, W / 2))]
