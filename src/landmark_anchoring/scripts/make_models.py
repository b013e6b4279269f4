#!/usr/bin/python3
"""Makes the appearance models of the lexicon's landmarks (models/<appearance>.yml and their
images) from the city's own procedural generator, worlds/generate_city.py.

    make_models.py [--out-dir DIR] [--lexicon FILE] [--seed 0] [--pitch 2.0] [--street-width 0.8]

The drawings (logos, facades, patches) are generate_city's textures, made by its drawing
functions with the world's seed; sizes come from the world it builds (the facade boxes). No
simulator, no ground truth at run time: anchoring only ever reads these files. Deterministic
for given options; the committed models are what the defaults write
(tests/pytest/test_anchoring_models.py holds that). Run it again after changing the generator.

Every model is an OpenCV FileStorage YAML file with at least
  name, feature_class, definite, appearance, recognise (0: kept for the lexicon only),
  hue_bins, hue_sat_min, hue_val_min, hue_histogram (1 x hue_bins, sums to 1),
and per feature class (the conceptual space's quality dimensions they feed):
  Symbol:  image, size_m (w h), dominant_hue, sift_keypoints (N x 6: x y size angle response
           octave, model image pixels), sift_descriptors (N x 128);
  Color:   image, hue_centre, hue_tolerance, sat_min, val_min, size_m (side of the patch),
           on_ground;
  Shape:   image, size_m (facade w h), wall_lo / wall_hi (HSV box of the wall colour),
           window_count, window_<k> (M x 2 outline of the k-th opening of the wall, metres in
           the facade: x right from its left edge, z up from its bottom);
  Texture: images (facade family), wall_sat_max, dark_ratio (window / wall brightness),
           window_width_m / window_height_m (ranges), window_count, window_<k> as for Shape.
"""
import argparse
import pathlib
import sys
import xml.etree.ElementTree as ET

import cv2
import numpy as np
import yaml

HERE = pathlib.Path(__file__).resolve().parent
PACKAGE = HERE.parent
ROOT = PACKAGE.parents[1]
sys.path.insert(0, str(ROOT / "worlds"))
import generate_city as city  # noqa: E402  (the world's generator, its drawing functions)

HUE_BINS = 30         # 6 OpenCV hue units a bin
HUE_SAT_MIN = 60      # pixels that count in a hue histogram
HUE_VAL_MIN = 40
MAX_SIFT_POINTS = 400  # strongest keypoints kept per logo
SIFT_CONTRAST = 0.03


def hue_histogram(bgr, mask=None):
    """Saturated pixels' hue, HUE_BINS bins, circularly smoothed [1 2 1] / 4, sum 1.
    (landmark_anchoring/src/core/appearance.cpp computes the same for image regions.)"""
    hsv = cv2.cvtColor(bgr, cv2.COLOR_BGR2HSV)
    m = (hsv[..., 1] >= HUE_SAT_MIN) & (hsv[..., 2] >= HUE_VAL_MIN)
    if mask is not None:
        m &= mask.astype(bool)
    h = np.bincount(hsv[..., 0][m].astype(np.int64) * HUE_BINS // 180, minlength=HUE_BINS)
    h = h.astype(np.float64)
    h = (np.roll(h, 1) + 2 * h + np.roll(h, -1)) / 4
    return (h / h.sum() if h.sum() > 0 else h).astype(np.float32).reshape(1, -1)


def facade_boxes(world_xml):
    """model name -> size (x, y, z) of its 'facade' visual, from the generated SDF."""
    root = ET.fromstring(world_xml)
    out = {}
    for model in root.iter("model"):
        for visual in model.iter("visual"):
            if visual.get("name") == "facade":
                out[model.get("name")] = [float(v) for v in visual.find("geometry/box/size").text.split()]
    return out


def sift_model(img):
    gray = cv2.cvtColor(img, cv2.COLOR_BGR2GRAY)
    sift = cv2.SIFT_create(contrastThreshold=SIFT_CONTRAST)
    kps, desc = sift.detectAndCompute(gray, None)
    order = sorted(range(len(kps)), key=lambda i: (-kps[i].response, kps[i].pt[1], kps[i].pt[0]))
    order = order[:MAX_SIFT_POINTS]
    pts = np.float32([[kps[i].pt[0], kps[i].pt[1], kps[i].size, kps[i].angle, kps[i].response,
                       kps[i].octave] for i in order])
    return pts, np.float32(desc[order])


def hsv_box(img, hue_centre, hue_halfwidth, sat_min):
    """The HSV box of a wall colour: its hue band, the saturation and brightness its pixels
    have (widened for the renderer's lighting, which scales brightness by 0.45..1)."""
    hsv = cv2.cvtColor(img, cv2.COLOR_BGR2HSV).reshape(-1, 3).astype(np.int64)
    dh = (hsv[:, 0] - hue_centre + 90) % 180 - 90
    sel = (np.abs(dh) <= hue_halfwidth) & (hsv[:, 1] >= sat_min)
    s = hsv[sel, 1]
    v = hsv[sel, 2]
    lo = [hue_centre - hue_halfwidth - 2, max(0, int(np.percentile(s, 1)) - 12), int(0.4 * np.percentile(v, 2))]
    hi = [hue_centre + hue_halfwidth + 2, min(255, int(np.percentile(s, 99)) + 12), 255]
    return np.int32(lo).reshape(1, 3), np.int32(hi).reshape(1, 3)


def openings(wall_mask, size_m, min_area, min_side=0.04):
    """Outlines of the holes of the wall (windows, doors) at least min_side m wide and high,
    metres in the facade."""
    h, w = wall_mask.shape
    m = cv2.morphologyEx(wall_mask.astype(np.uint8) * 255, cv2.MORPH_CLOSE, np.ones((3, 3), np.uint8))
    contours, hierarchy = cv2.findContours(m, cv2.RETR_CCOMP, cv2.CHAIN_APPROX_SIMPLE)
    out = []
    if hierarchy is None:
        return out
    for c, hrc in zip(contours, hierarchy[0]):
        if hrc[3] < 0 or cv2.contourArea(c) < min_area:  # holes only: contours with a parent
            continue
        pts = c.reshape(-1, 2).astype(np.float64)
        metric = np.stack([(pts[:, 0] + 0.5) * size_m[0] / w, (h - (pts[:, 1] + 0.5)) * size_m[1] / h], 1)
        if metric[:, 0].ptp() >= min_side and metric[:, 1].ptp() >= min_side:
            out.append(np.float32(metric))
    out.sort(key=lambda c: (round(float(c[:, 0].mean()), 4), round(float(c[:, 1].mean()), 4)))
    return out


class Writer:
    def __init__(self, path):
        self.fs = cv2.FileStorage(str(path), cv2.FILE_STORAGE_WRITE | cv2.FILE_STORAGE_FORMAT_YAML)

    def __setitem__(self, key, value):
        if isinstance(value, (list, tuple)):
            value = np.float64(value).reshape(1, -1)
        self.fs.write(key, value)

    def close(self):
        self.fs.release()


def common(w, entry, recognise=1):
    w["name"] = entry["name"]
    w["feature_class"] = entry["class"]
    w["definite"] = int(bool(entry["definite"]))
    w["appearance"] = entry["appearance"]
    w["recognise"] = recognise
    w["hue_bins"] = HUE_BINS
    w["hue_sat_min"] = HUE_SAT_MIN
    w["hue_val_min"] = HUE_VAL_MIN


def write_image(out_dir, name, img):
    cv2.imwrite(str(out_dir / name), img, [cv2.IMWRITE_PNG_COMPRESSION, 9])
    return name


def write_symbol(w, out_dir, app, img, size_m, dominant_hue):
    """A Symbol's fields: its front view `img` (BGR) of size_m (w, h) metres, the hue it is
    painted in (OpenCV units), its hue histogram and SIFT points."""
    w["image"] = write_image(out_dir, app + ".png", img)
    w["size_m"] = list(size_m)
    w["dominant_hue"] = int(dominant_hue)
    w["hue_histogram"] = hue_histogram(img)
    pts, desc = sift_model(img)
    w["sift_keypoints"] = pts
    w["sift_descriptors"] = desc
    return len(pts)


def write_shape(w, out_dir, app, tex, size_m):
    """A Shape's fields: its facade's front view `tex` (BGR) of size_m (w, h) metres, the
    HSV box of its wall colour (the most frequent hue of the saturated pixels), the wall's
    openings and the wall's hue histogram."""
    w["image"] = write_image(out_dir, app + ".png", tex)
    w["size_m"] = list(size_m)
    lo, hi, inside = wall_colour(tex)
    w["wall_lo"] = lo
    w["wall_hi"] = hi
    holes = openings(inside, size_m, min_area=40)
    w["window_count"] = len(holes)
    for k, c in enumerate(holes):
        w["window_%d" % k] = c
    w["hue_histogram"] = hue_histogram(tex, inside)


def wall_colour(tex):
    """A facade's wall colour: the HSV box (lo, hi) around the most frequent hue of its
    saturated pixels and the mask of the pixels inside it; None if no pixel is saturated."""
    hsv = cv2.cvtColor(tex, cv2.COLOR_BGR2HSV)
    sat = hsv[..., 1] >= 40
    if not sat.any():
        return None
    hue_centre = int(np.bincount(hsv[..., 0][sat].ravel(), minlength=180).argmax())
    lo, hi = hsv_box(tex, hue_centre, 5, 40)
    return lo, hi, np.all((hsv >= lo.reshape(3)) & (hsv <= hi.reshape(3)), axis=2)


def make(out_dir, lexicon_path, seed, pitch, street_width):
    out_dir.mkdir(parents=True, exist_ok=True)
    lexicon = yaml.safe_load(lexicon_path.read_text())
    textures = city.make_textures(seed)
    boxes = facade_boxes(city.build_world(pitch, street_width, seed, textures))
    written = []
    for entry in lexicon["landmarks"]:
        name, cls, app = entry["name"], entry["class"], entry["appearance"]
        path = out_dir / (app + ".yml")
        w = Writer(path)
        if cls == "Symbol":
            common(w, entry)
            size = boxes[name.lower()]
            write_symbol(w, out_dir, app, textures["logo_" + name.lower()], [size[0], size[2]], city.LOGO_HUE[name])
        elif cls == "Color" and name in ("CrossRoads", "Parking"):
            tex = textures["crossroads" if name == "CrossRoads" else "parking"]
            hue = city.CROSSROADS_HUE if name == "CrossRoads" else city.PARKING_HUE
            common(w, entry)
            w["image"] = write_image(out_dir, app + ".png", tex)
            hsv = cv2.cvtColor(tex, cv2.COLOR_BGR2HSV).reshape(-1, 3).astype(np.int64)
            sel = hsv[:, 1] >= 100
            dh = (hsv[sel, 0] - hue + 90) % 180 - 90
            w["hue_centre"] = hue
            w["hue_tolerance"] = int(np.abs(dh).max()) + 6
            w["sat_min"] = max(60, int(np.percentile(hsv[sel, 1], 1)) - 60)
            w["val_min"] = int(0.35 * np.percentile(hsv[sel, 2], 1))
            side = street_width if name == "CrossRoads" else boxes[name.lower()][0]
            w["size_m"] = [side, side]
            w["on_ground"] = 1
            w["hue_histogram"] = hue_histogram(tex)
        elif cls == "Shape":
            key = {"TownHall": "townhall_facade", "RailwayStation": "station_facade"}[name]
            common(w, entry)
            box = boxes[name.lower()]
            write_shape(w, out_dir, app, textures[key], [box[0], box[2]])
        elif cls == "Texture":
            common(w, entry)
            fam = [textures["facade_%d" % k] for k in range(4)]
            w["image_count"] = len(fam)
            for k, img in enumerate(fam):
                w["image_%d" % k] = write_image(out_dir, "%s_%d.png" % (app, k), img)
            side = pitch - street_width - 2 * 0.075 * pitch  # the generator's building footprint
            hsv = [cv2.cvtColor(img, cv2.COLOR_BGR2HSV) for img in fam]
            walls, holes, sizes, dark = [], [], [], []
            for img, hv in zip(fam, hsv):
                v = hv[..., 2].astype(np.float64)
                wall = (hv[..., 1] <= 60) & (v >= 0.75 * np.percentile(v, 90))
                walls.append(hv[wall])
                # Far away the thin mullion of a window fades into its glass: both kinds count.
                merged = cv2.morphologyEx(wall.astype(np.uint8), cv2.MORPH_OPEN, np.ones((3, 3), np.uint8))
                for height in city.BUILDING_HEIGHT:
                    for m in (wall, merged):
                        sizes += [[c[:, 0].ptp(), c[:, 1].ptp()] for c in openings(m, (side, height), 30)]
                holes += openings(wall, (side, float(np.mean(city.BUILDING_HEIGHT))), 30)
                glass = v < 0.6 * np.percentile(v, 90)
                dark.append(np.median(v[glass]) / np.median(v[wall]))
            sizes = np.float64(sizes)
            wall_px = np.concatenate(walls)
            w["wall_sat_max"] = int(np.percentile(wall_px[:, 1], 99)) + 15
            w["dark_ratio"] = float(round(max(dark), 4))
            w["window_width_m"] = [float(sizes[:, 0].min()), float(sizes[:, 0].max())]
            w["window_height_m"] = [float(sizes[:, 1].min()), float(sizes[:, 1].max())]
            w["size_m"] = [side, float(np.mean(city.BUILDING_HEIGHT))]
            w["window_count"] = len(holes)
            for k, c in enumerate(holes):
                w["window_%d" % k] = c
            w["hue_histogram"] = hue_histogram(np.vstack(fam))
        else:  # a Color landmark that is not one of CITY.md's (Street): kept for the lexicon
            tex = textures.get(app, textures["street"])
            common(w, entry, recognise=0)
            w["image"] = write_image(out_dir, app + ".png", tex)
            w["size_m"] = [street_width, street_width]
            w["on_ground"] = 1
            w["hue_histogram"] = hue_histogram(tex)
        w.close()
        written.append(path)
    return written


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out-dir", type=pathlib.Path, default=PACKAGE / "models")
    ap.add_argument("--lexicon", type=pathlib.Path,
                    default=ROOT / "src" / "ril_interpreter" / "config" / "lexicon.yaml")
    ap.add_argument("--seed", type=int, default=0, help="the world's seed (generate_city --seed)")
    ap.add_argument("--pitch", type=float, default=2.0)
    ap.add_argument("--street-width", type=float, default=0.8)
    args = ap.parse_args(argv)
    for p in make(args.out_dir, args.lexicon, args.seed, args.pitch, args.street_width):
        print(p)


if __name__ == "__main__":
    main()
