"""The run report of a route-following run (issue #7): what the run left behind, drawn over the
city of the world file (report.png), the route's topological map (topological_map.png, drawn by
ril_parse) and a summary (summary.json). ROS-free: the route_report node only turns messages
into a RunRecord; tests build one by hand.

Frames: the ground truth is in `world` (CITY.md's frame); footsteps, anchors and the obstacle
grid are in `odom` and are drawn in `world` through the world -> odom transforms recorded during
the run, each item through the one nearest its own stamp (odometry drifts). Units SI, yaw in
radians from +x.
"""
import bisect
import json
import math
import pathlib
import subprocess

import cv2
import numpy as np

from route_evaluation.city_world import SOLE_SIZE, sole_polygon

# The middle of the foot lies ahead of the sole frame (ode_humanoid_sim/config/step_limits.yaml).
SOLE_FRONT = 0.02
LEFT, RIGHT = 0, 1                   # ril_msgs/Footstep.foot
OCCUPIED = 65                        # grid values at or above it are drawn (map_saver's 0.65)
# Trajectory samples closer than this (m) to the previous one are dropped: the walk's lateral
# sway at the state rate would add to the distance walked.
TRAJECTORY_SPACING = 0.01
TF_SPACING = 0.05                    # s of sim time between recorded world -> odom samples

PIXELS_PER_METRE = 100.0
MARGIN = 0.3                         # m around what is drawn
BANNER = 60                          # px of title above the map
LEGEND_ROW = 22                      # px per legend line below the map

# Colours (BGR).
PAVEMENT = (214, 218, 220)
STREET = (96, 96, 96)
BUILDING = (168, 178, 186)
LANDMARK = (120, 190, 240)
FACADE = (0, 90, 200)
CROSSROADS = (150, 160, 90)
OBSTACLE = (0, 0, 220)
GRID = (200, 40, 160)
TRAJECTORY = (0, 170, 0)
FOOT = {LEFT: (40, 40, 230), RIGHT: (230, 90, 20)}
ANCHOR = (0, 215, 255)
START = (0, 120, 0)
END = (0, 0, 0)
TEXT = (20, 20, 20)
GRID_ALPHA = 0.45


def yaw_of_quaternion(x, y, z, w):
    return math.atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z))


def compose(a, b):
    """a * b of planar poses (x, y, yaw)."""
    c, s = math.cos(a[2]), math.sin(a[2])
    return (a[0] + c * b[0] - s * b[1], a[1] + s * b[0] + c * b[1], a[2] + b[2])


def odometry_drift(record, final, final_odom):
    """How far the robot's own estimate at the end is from the truth: the final pose in odom
    taken to world by the odom frame's placement at the start (the simulator's world -> odom
    tf moves with the drift, so that world -> base_link is the truth), against the true final
    pose; position (m), heading (rad) and both per 10 m of the true path (distance_walked).
    None without the poses or the tf."""
    if final is None or not final_odom or not record.world_from_odom:
        return None
    start = record.world_from_odom[0][1:]
    estimate = compose(start, (final_odom["x"], final_odom["y"], final_odom["yaw"]))
    position = math.hypot(estimate[0] - final[1], estimate[1] - final[2])
    heading = abs(math.remainder(estimate[2] - final[3], 2 * math.pi))
    distance = distance_walked(record.trajectory)
    per_10m = (lambda v: None) if distance < 1.0 else (lambda v: v * 10.0 / distance)
    return {"position": position, "heading": heading, "percent_of_distance": per_10m(10.0 * position),
            "heading_deg_per_10m": per_10m(math.degrees(heading))}


class RunRecord:
    """What a run left behind, in plain Python. Times are sim time in seconds.

    trajectory: [(t, x, y, yaw)] of base_link in world; steps: [{index, foot, x, y, yaw, t}] sole
    poses in odom; anchors: the latest anchor list, [{id, symbol, name, feature_class, definite,
    state, confidence, choice_confidence, observations, position (odom), t}]; grid: {resolution,
    width, height, origin (x, y, yaw), data (int8 rows, row 0 lowest y), t}; world_from_odom:
    [(t, x, y, yaw)]; route: {text, language, script, executable, segment_count, diagnostics};
    result: {success, reason, status, segments_done, distance_walked, sim_time, log,
    diagnostics, final_pose_odom}; feedback: the latest {segment, segment_count, action, state,
    progress, views}."""

    def __init__(self):
        self.trajectory = []
        self.steps = []
        self.anchors = []
        self.anchor_stamp = None
        self.grid = None
        self.world_from_odom = []
        self.route = None
        self.result = None
        self.feedback = None
        self.first_time = None
        self.last_time = None
        self._last_kept = True
        self._tf_times = []

    def _saw(self, t):
        if self.first_time is None or t < self.first_time:
            self.first_time = t
        if self.last_time is None or t > self.last_time:
            self.last_time = t

    def add_pose(self, t, x, y, yaw):
        """A ground-truth pose: kept when it lies TRAJECTORY_SPACING from the last one kept;
        the latest pose received is always the trajectory's last (the final pose)."""
        self._saw(t)
        traj = self.trajectory
        if not self._last_kept:
            traj.pop()
        traj.append((t, x, y, yaw))
        self._last_kept = len(traj) == 1 or math.hypot(x - traj[-2][1], y - traj[-2][2]) >= TRAJECTORY_SPACING

    def add_step(self, index, foot, x, y, yaw, t):
        self._saw(t)
        self.steps.append({"index": index, "foot": foot, "x": x, "y": y, "yaw": yaw, "t": t})

    def add_world_from_odom(self, t, x, y, yaw):
        """A world -> odom transform; one every TF_SPACING s of sim time is kept."""
        times = self._tf_times
        if times and t < times[-1]:              # time went back (a restarted clock): start over
            k = bisect.bisect_left(times, t)
            del times[k:], self.world_from_odom[k:]
        if times and t < times[-1] + TF_SPACING:
            return
        times.append(t)
        self.world_from_odom.append((t, x, y, yaw))

    def transform_at(self, t):
        """The world -> odom transform (x, y, yaw) nearest to t; None when none was recorded."""
        times = self._tf_times
        if not times:
            return None
        k = bisect.bisect_left(times, t)
        best = min((j for j in (k - 1, k) if 0 <= j < len(times)), key=lambda j: abs(times[j] - t))
        return self.world_from_odom[best][1:]

    def to_world(self, t, x, y, yaw=0.0):
        tf = self.transform_at(t)
        return None if tf is None else compose(tf, (x, y, yaw))


# ---------------------------------------------------------------------------- summary

def distance_walked(trajectory):
    return sum(math.hypot(b[1] - a[1], b[2] - a[2]) for a, b in zip(trajectory, trajectory[1:]))


def world_anchors(record):
    """The anchors with their positions in world (None when no transform was recorded)."""
    out = []
    for a in record.anchors:
        w = record.to_world(a["t"], a["position"][0], a["position"][1])
        out.append(dict(a, position_world=None if w is None else [w[0], w[1], a["position"][2]]))
    return out


def missing_items(record):
    """What the report lacks, in words."""
    missing = []
    if record.result is None:
        missing.append("follow_route result (the node was shut down before the route ended)")
    if not record.trajectory:
        missing.append("ground_truth/pose (no trajectory, no distance, no final pose)")
    if not record.steps:
        missing.append("executed_steps (no footsteps)")
    if record.route is None:
        missing.append("route_follower/route (no route text, no topological map)")
    if record.grid is None:
        missing.append("obstacle_grid")
    if not record.world_from_odom and (record.steps or record.anchors or record.grid):
        missing.append("tf world -> odom (footsteps, anchors and grid are not drawn in world)")
    return missing


def summary(record, wall_time=None, missing=()):
    """The summary.json document."""
    res = record.result or {}
    observed = None if record.first_time is None else record.last_time - record.first_time
    sim_time = res.get("sim_time", observed)
    final = record.trajectory[-1] if record.trajectory else None
    start = record.trajectory[0] if record.trajectory else None
    pose = (lambda p: None if p is None else {"frame": "world", "x": p[1], "y": p[2], "yaw": p[3], "t": p[0]})
    route = record.route or {}
    fb = record.feedback or {}
    anchors = [{"symbol": a["symbol"], "name": a["name"], "class": a["feature_class"],
                "confidence": a["confidence"], "choice_confidence": a.get("choice_confidence"),
                "state": a.get("state"), "observations": a.get("observations"),
                "position_world": a["position_world"], "position_odom": list(a["position"])}
               for a in world_anchors(record)]
    return {
        "success": bool(res.get("success", False)),
        "reason": res.get("reason", "no follow_route result"),
        "result_status": res.get("status"),
        "sim_time": sim_time,                    # the follower's, from the goal; else observed
        "sim_time_observed": observed,           # from the first to the last stamp received
        "wall_time": wall_time,
        "steps_executed": len(record.steps),
        "distance_walked": distance_walked(record.trajectory),
        "distance_walked_odometry": res.get("distance_walked"),
        "segments_done": res.get("segments_done"),
        "segment_count": route.get("segment_count", fb.get("segment_count")),
        "start_pose": pose(start),
        "final_pose": pose(final),
        "final_pose_odom": res.get("final_pose_odom"),
        "odometry_drift": odometry_drift(record, final, res.get("final_pose_odom")),
        "anchors": anchors,
        "log": list(res.get("log", [])),
        "views": list(fb.get("views", [])),
        "last_feedback": {k: fb[k] for k in ("segment", "segment_count", "action", "state", "progress") if k in fb},
        "route": {k: route[k] for k in ("text", "language", "executable", "script") if k in route},
        "diagnostics": list(res.get("diagnostics") or route.get("diagnostics", [])),
        "missing": list(missing),
    }


# ---------------------------------------------------------------------------- drawing

class Canvas:
    """A top-down image of the world rectangle [x0, x1] x [y0, y1], north up."""

    def __init__(self, x0, y0, x1, y1, ppm=PIXELS_PER_METRE, top=BANNER, bottom=0):
        self.x0, self.y1, self.ppm, self.top = x0, y1, ppm, top
        self.map_w = int(math.ceil((x1 - x0) * ppm))
        self.map_h = int(math.ceil((y1 - y0) * ppm))
        self.image = np.full((top + self.map_h + bottom, self.map_w, 3), PAVEMENT, np.uint8)

    def pixel(self, x, y):
        """The image coordinates (column, row) of a world point: pixel [c, r] spans [c, c+1) x
        [r, r+1)."""
        return (x - self.x0) * self.ppm, self.top + (self.y1 - y) * self.ppm

    def pts(self, points):
        return np.array([[int(round(c)) for c in self.pixel(x, y)] for x, y in points], np.int32)

    def polygon(self, corners, colour, filled=True, thickness=1):
        p = self.pts(corners)
        if filled:
            cv2.fillPoly(self.image, [p], colour, cv2.LINE_AA)
        else:
            cv2.polylines(self.image, [p], True, colour, thickness, cv2.LINE_AA)

    def polyline(self, points, colour, thickness):
        if len(points) >= 2:
            cv2.polylines(self.image, [self.pts(points)], False, colour, thickness, cv2.LINE_AA)

    def text(self, x, y, s, colour=TEXT, scale=0.45, centred=False):
        s = ascii_text(s)
        (w, h), _ = cv2.getTextSize(s, cv2.FONT_HERSHEY_SIMPLEX, scale, 1)
        c, r = self.pixel(x, y)
        org = (int(c - w / 2), int(r + h / 2)) if centred else (int(c), int(r))
        cv2.putText(self.image, s, org, cv2.FONT_HERSHEY_SIMPLEX, scale, colour, 1, cv2.LINE_AA)


def ascii_text(s):
    """OpenCV's Hershey fonts draw ASCII only."""
    return str(s).encode("ascii", "replace").decode("ascii")


def foot_polygon(step):
    """The sole's rectangle of an executed step (odom): SOLE_SIZE, SOLE_FRONT ahead of the frame."""
    x, y, yaw = step["x"], step["y"], step["yaw"]
    return sole_polygon(x + SOLE_FRONT * math.cos(yaw), y + SOLE_FRONT * math.sin(yaw), yaw, SOLE_SIZE)


def _grid_to_world(record):
    """The grid's affine transform (3x3) from cell coordinates (col, row; cell k spans [k, k+1))
    to world x, y; None without a world -> odom transform."""
    g = record.grid
    tf = record.to_world(g["t"], *g["origin"])
    if tf is None:
        return None
    ox, oy, oyaw = tf
    c, s, r = math.cos(oyaw), math.sin(oyaw), g["resolution"]
    return np.array([[c * r, -s * r, ox], [s * r, c * r, oy], [0.0, 0.0, 1.0]])


def _bounds(record, city):
    xs, ys = [], []
    if city is not None:
        rects = city.buildings + [p for o in city.obstacles.values() for p in o.parts]
        for rect in rects:
            xs += [rect.lo[0], rect.hi[0]]
            ys += [rect.lo[1], rect.hi[1]]
        top = (city.n - 1) * city.pitch
        xs += [-city.street_width, top + city.street_width]
        ys += [-city.street_width, top + city.street_width]
    for _, x, y, _ in record.trajectory:
        xs.append(x)
        ys.append(y)
    for step in record.steps:
        w = record.to_world(step["t"], step["x"], step["y"])
        if w is not None:
            xs.append(w[0])
            ys.append(w[1])
    for a in world_anchors(record):
        if a["position_world"] is not None:
            xs.append(a["position_world"][0])
            ys.append(a["position_world"][1])
    if not xs:
        return -1.0, -1.0, 1.0, 1.0
    return min(xs) - MARGIN, min(ys) - MARGIN, max(xs) + MARGIN, max(ys) + MARGIN


def _draw_city(cv, city):
    P, W, n = city.pitch, city.street_width, city.n
    top = (n - 1) * P
    for i in range(n):
        cv.polygon([(i * P - W / 2, -W / 2), (i * P + W / 2, -W / 2),
                    (i * P + W / 2, top + W / 2), (i * P - W / 2, top + W / 2)], STREET)
        cv.polygon([(-W / 2, i * P - W / 2), (top + W / 2, i * P - W / 2),
                    (top + W / 2, i * P + W / 2), (-W / 2, i * P + W / 2)], STREET)
    h = 0.35 * W
    for x, y in city.crossroads.values():
        cv.polygon([(x - h, y - h), (x + h, y - h), (x + h, y + h), (x - h, y + h)], CROSSROADS)
    landmark_models = {lm.model: lm for lm in city.landmarks.values()}
    for rect in city.buildings:
        cv.polygon(rect.corners, LANDMARK if rect.owner in landmark_models else BUILDING)
    for lm in city.landmarks.values():
        solids = [r for r in city.buildings if r.owner == lm.model]
        if solids:                  # its identifying facade as a short thick line
            fx, fy = lm.facade
            tx, ty = -lm.normal[1], lm.normal[0]
            cv.polyline([(fx - 0.3 * tx, fy - 0.3 * ty), (fx + 0.3 * tx, fy + 0.3 * ty)], FACADE, 4)
        else:                       # an open lot (Parking): its ground visuals
            solids = city.visuals.get(lm.model, [])
            for rect in solids:
                cv.polygon(rect.corners, LANDMARK)
        for rect in solids:
            cv.polygon(rect.corners, TEXT, filled=False)
        bx, by = lm.block
        cv.text((bx + 0.5) * P, (by + 0.5) * P, lm.name, TEXT, 0.5, centred=True)
    for name, ob in sorted(city.obstacles.items()):
        for rect in ob.parts:
            cv.polygon(rect.corners, OBSTACLE, filled=False, thickness=2)
        cv.text(ob.box[2] + 0.05, ob.box[1] - 0.02, name, OBSTACLE, 0.5)


def _draw_grid(cv, record):
    g = record.grid
    to_world = _grid_to_world(record)
    if to_world is None or g["width"] <= 0 or g["height"] <= 0:
        return
    data = np.asarray(g["data"], np.int16).reshape(g["height"], g["width"])
    mask = ((data >= OCCUPIED) * 255).astype(np.uint8)
    # warpAffine works on pixel indices (index k is the point k + 0.5 of the cells / pixels):
    # index -> cell coordinates -> world -> image coordinates (Canvas.pixel) -> index.
    to_image = np.array([[cv.ppm, 0.0, -cv.x0 * cv.ppm], [0.0, -cv.ppm, cv.top + cv.y1 * cv.ppm], [0, 0, 1]])
    half = np.array([[1.0, 0.0, 0.5], [0.0, 1.0, 0.5], [0, 0, 1]])
    m = (np.linalg.inv(half) @ to_image @ to_world @ half)[:2]
    h, w = cv.image.shape[:2]
    warped = cv2.warpAffine(mask, m, (w, h), flags=cv2.INTER_NEAREST, borderValue=0)
    sel = warped > 0
    cv.image[sel] = (cv.image[sel] * (1 - GRID_ALPHA) + np.array(GRID) * GRID_ALPHA).astype(np.uint8)


def render(record, city=None, ppm=PIXELS_PER_METRE):
    """The top-down report image (BGR numpy array) and the Canvas it was drawn on, at ppm
    pixels per metre."""
    legend = [("ground-truth trajectory (base_link)", TRAJECTORY), ("left sole", FOOT[LEFT]),
              ("right sole", FOOT[RIGHT]), ("anchor: symbol name confidence", ANCHOR),
              ("obstacle grid, occupied (as the OctoMap saw it)", GRID), ("obstacles O1-O3 (world file)", OBSTACLE),
              ("start", START), ("end", END)]
    x0, y0, x1, y1 = _bounds(record, city)
    cv = Canvas(x0, y0, x1, y1, ppm, bottom=LEGEND_ROW * (len(legend) + 1))
    if city is not None:
        _draw_city(cv, city)
    if record.grid is not None:
        _draw_grid(cv, record)
    for step in record.steps:
        tf = record.transform_at(step["t"])
        if tf is None:
            continue
        poly = [compose(tf, (x, y, 0.0))[:2] for x, y in foot_polygon(step)]
        colour = FOOT.get(step["foot"], TEXT)
        cv.polygon(poly, colour)
        cv.polygon(poly, (255, 255, 255), filled=False)
    cv.polyline([(x, y) for _, x, y, _ in record.trajectory], TRAJECTORY, 3)
    for a in world_anchors(record):
        if a["position_world"] is None:
            continue
        x, y = a["position_world"][:2]
        c, r = (int(round(v)) for v in cv.pixel(x, y))
        cv2.circle(cv.image, (c, r), 7, ANCHOR, -1, cv2.LINE_AA)
        cv2.circle(cv.image, (c, r), 7, TEXT, 1, cv2.LINE_AA)
        label = "%s %s %.2f" % (a["symbol"] or "-", a["name"], a["confidence"])
        cv.text(x + 0.1, y + 0.05, label, TEXT, 0.42)
    if record.trajectory:
        _, sx, sy, _ = record.trajectory[0]
        c, r = (int(round(v)) for v in cv.pixel(sx, sy))
        cv2.circle(cv.image, (c, r), 9, START, 2, cv2.LINE_AA)
        cv.text(sx + 0.12, sy - 0.12, "start", START, 0.5)
        _, ex, ey, eyaw = record.trajectory[-1]
        c, r = (int(round(v)) for v in cv.pixel(ex, ey))
        cv2.rectangle(cv.image, (c - 7, r - 7), (c + 7, r + 7), END, 2)
        tip = cv.pixel(ex + 0.25 * math.cos(eyaw), ey + 0.25 * math.sin(eyaw))
        cv2.arrowedLine(cv.image, (c, r), tuple(int(round(v)) for v in tip), END, 2, cv2.LINE_AA, tipLength=0.3)
        cv.text(ex + 0.12, ey + 0.12, "end", END, 0.5)
    # Title above, legend below.
    res = record.result
    head = ("ARRIVED" if res and res.get("success") else "FAILED" if res else "NO RESULT")
    reason = res.get("reason", "") if res else "the route did not end (no follow_route result)"
    cv2.rectangle(cv.image, (0, 0), (cv.map_w, BANNER - 1), (255, 255, 255), -1)
    cv2.putText(cv.image, ascii_text(head), (8, 24), cv2.FONT_HERSHEY_SIMPLEX, 0.7,
                (0, 140, 0) if res and res.get("success") else (0, 0, 200), 2, cv2.LINE_AA)
    cv2.putText(cv.image, ascii_text(reason)[:int(cv.map_w / 7)], (8, 48), cv2.FONT_HERSHEY_SIMPLEX,
                0.45, TEXT, 1, cv2.LINE_AA)
    y = BANNER + cv.map_h
    cv2.rectangle(cv.image, (0, y), (cv.map_w, cv.image.shape[0]), (255, 255, 255), -1)
    for k, (label, colour) in enumerate(legend):
        r = y + LEGEND_ROW * (k + 1)
        cv2.rectangle(cv.image, (10, r - 12), (30, r), colour, -1)
        cv2.putText(cv.image, label, (40, r), cv2.FONT_HERSHEY_SIMPLEX, 0.45, TEXT, 1, cv2.LINE_AA)
    return cv.image, cv


# ---------------------------------------------------------------------------- files

def topological_map_png(route_text, path, ril_parse, lexicon=None):
    """Draws the route's topological map with `ril_parse --map-png`; None, or what went wrong."""
    if not ril_parse or not pathlib.Path(ril_parse).is_file():
        return "ril_parse not found (%s)" % (ril_parse or "no path")
    cmd = [str(ril_parse), "--format", "map-json", "--map-png", str(path)]
    if lexicon:
        cmd += ["--lexicon", str(lexicon)]
    try:
        done = subprocess.run(cmd + ["-"], input=route_text, capture_output=True, text=True, timeout=60)
    except (OSError, subprocess.SubprocessError) as e:
        return "ril_parse failed: %s" % e
    # Exit 1 is a refused route, whose map is still drawn; 2 is a set-up error.
    if done.returncode not in (0, 1) or not pathlib.Path(path).is_file():
        return "ril_parse exit %d: %s" % (done.returncode, done.stderr.strip()[-300:])
    return None


def write_report(record, out_dir, city=None, ril_parse=None, lexicon=None, wall_time=None,
                 notes=()):
    """Writes report.png, topological_map.png and summary.json into out_dir; returns the
    summary. `notes` are further things missing (e.g. the world file could not be read)."""
    out = pathlib.Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    missing = list(notes) + missing_items(record)
    files = {}
    try:
        image, _ = render(record, city)
        if cv2.imwrite(str(out / "report.png"), image):
            files["report_png"] = "report.png"
        else:
            missing.append("report.png could not be written")
    except Exception as e:  # noqa: BLE001 -- the summary is written whatever the drawing does
        missing.append("report.png: drawing failed: %r" % (e,))
    if record.route is not None and record.route.get("text", "").strip():
        problem = topological_map_png(record.route["text"], out / "topological_map.png", ril_parse, lexicon)
        if problem:
            missing.append("topological_map.png: " + problem)
        else:
            files["topological_map_png"] = "topological_map.png"
    doc = summary(record, wall_time, missing)
    doc["files"] = files
    tmp = out / "summary.json.tmp"
    tmp.write_text(json.dumps(doc, indent=2, default=float) + "\n", encoding="utf-8")
    tmp.replace(out / "summary.json")
    return doc
