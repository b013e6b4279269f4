#!/usr/bin/python3
"""The judge of route-following runs in the miniature city (shared/CITY.md): whether a run
reached its destination and what it touched, from what the world file says about where things
are (tests and reports only: the robot never reads it).

    import city_judge
    city = city_judge.City()                      # worlds/miniature_city.world
    city.landmarks["Lidl"].facade                 # (x, y) of the identifying facade's centre
    city_judge.destination_reached(meta, x, y, yaw, standing=True)
    city_judge.collisions(path_or_footprints)     # [] when nothing was touched

The world is read by footstep_planner's city_world module (City, Landmark, Obstacle, Rect, the
street and intersection parsers, sole_polygon; all re-exported here), which the run report
(route_report) shares; import it with the workspace's devel/setup.bash sourced. Otherwise the
standard library only (PyYAML for load_route_meta), so rostest scripts and pytest can both
import this (add tests/scripts to sys.path).

Conventions: the world frame of CITY.md (origin at I(0,0), x east, y north), I(i,j) at
(i P, j P); a street "x=i" is the line x = i P (it runs north-south), "y=j" the line y = j P;
yaw in radians from +x, counter-clockwise.
"""
import math
import pathlib

from route_evaluation import city_world
from route_evaluation.city_world import (  # noqa: F401  (the judge's API, as before)
    NS, SOLE_SIZE, Landmark, Obstacle, Rect, parse_between, parse_intersection, parse_street,
    sole_polygon, street_name)

ROOT = pathlib.Path(__file__).resolve().parents[2]
WORLD = ROOT / "worlds" / "miniature_city.world"

# The radius of the disc a base_link trajectory point stands for (half the shoulder width of
# src/ode_humanoid_sim/urdf/humanoid.urdf, rounded up); the sole is city_world.SOLE_SIZE.
ROBOT_RADIUS = 0.1
# A robot standing at its destination heads along the street: within this of one of the
# street's two directions (beyond it, it faces across the street and the landmark is ahead
# or behind, on neither side).
HEADING_TOLERANCE = math.pi / 4


class City(city_world.City):
    """The world file read for judging (default: the workspace's city)."""

    def __init__(self, world=WORLD):
        super().__init__(world)


def city(world=WORLD):
    """The City of a world file, read once."""
    return city_world.city(world)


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
