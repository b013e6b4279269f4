#!/usr/bin/python3
"""Makes the appearance model of a new landmark from a photo of it: a sign or logo (Symbol) or
a facade whose wall has one colour (Shape). make_models.py's fields, the same files.

    add_landmark.py PHOTO --name NAME --class Symbol|Shape --size W H
                    [--corners X,Y X,Y X,Y X,Y] [--appearance NAME] [--out-dir DIR] [--indefinite]

--size is the sign's or facade's real width and height in metres. --corners are its four
corners in the photo (pixels, top-left, top-right, bottom-right, bottom-left): the photo is
warped to a front view of them; without them the whole photo is taken as the front view.
Writes DIR/<appearance>.yml and .png (DIR: the package's models/) and prints the lexicon entry
to add to ril_interpreter's config/lexicon.yaml, which names the landmark for the route
language and tells anchoring to load the model. Exit status 2 with a message naming the photo
and what is missing if the photo cannot make a model (unreadable, corners outside it, a logo
with too little colour or texture, a facade without a dominant wall colour).
"""
import argparse
import pathlib
import sys

import cv2
import numpy as np

import make_models as mm

FRONT_VIEW_SIDE = {"Symbol": 256, "Shape": 512}  # px of the front view's longer side
MIN_SIFT_POINTS = 20     # a logo with fewer cannot be told from another
MIN_COLOURED = 0.05      # share of a logo's pixels saturated enough for its hue histogram
MIN_WALL = 0.2           # share of a facade that is its wall colour


class PhotoError(Exception):
    pass


def parse_corners(text):
    try:
        pts = np.float32([[float(v) for v in p.split(",")] for p in text.split()])
    except ValueError as e:
        raise PhotoError(f"--corners: '{text}' is not four X,Y pairs ({e})") from e
    if pts.shape != (4, 2):
        raise PhotoError(f"--corners: '{text}' is not four X,Y pairs (top-left, top-right, bottom-right, bottom-left)")
    return pts


def front_view(photo, size_m, corners, longer_side):
    """The photo's front view of the landmark at longer_side px for its longer side."""
    scale = longer_side / max(size_m)
    w, h = max(8, round(size_m[0] * scale)), max(8, round(size_m[1] * scale))
    if corners is None:
        return cv2.resize(photo, (w, h), interpolation=cv2.INTER_AREA)
    ph, pw = photo.shape[:2]
    if (corners < 0).any() or (corners[:, 0] > pw - 1).any() or (corners[:, 1] > ph - 1).any():
        raise PhotoError(f"--corners: a corner lies outside the photo ({pw} x {ph} px)")
    if not cv2.isContourConvex(corners.reshape(-1, 1, 2)) or cv2.contourArea(corners) < 64:
        raise PhotoError("--corners: the four corners do not outline a quadrilateral (order: top-left, top-right, "
                         "bottom-right, bottom-left)")
    target = np.float32([[0, 0], [w - 1, 0], [w - 1, h - 1], [0, h - 1]])
    return cv2.warpPerspective(photo, cv2.getPerspectiveTransform(corners, target), (w, h), flags=cv2.INTER_AREA)


def dominant_hue(img):
    """The start of the hue histogram's highest bin, OpenCV hue units (what the models' loader
    checks the histogram against)."""
    return int(np.argmax(mm.hue_histogram(img))) * 180 // mm.HUE_BINS


def coloured_share(img):
    hsv = cv2.cvtColor(img, cv2.COLOR_BGR2HSV)
    return float(((hsv[..., 1] >= mm.HUE_SAT_MIN) & (hsv[..., 2] >= mm.HUE_VAL_MIN)).mean())


def make_model(photo, entry, size_m, corners, out_dir):
    """Writes the model; raises PhotoError (nothing written) if the photo cannot make one."""
    view = front_view(photo, size_m, corners, FRONT_VIEW_SIDE[entry["class"]])
    if entry["class"] == "Symbol":
        if coloured_share(view) < MIN_COLOURED:
            raise PhotoError(f"fewer than {MIN_COLOURED:.0%} of the logo's pixels are coloured (saturation >= "
                             f"{mm.HUE_SAT_MIN}): a Symbol is found by its colours first")
        points = len(mm.sift_model(view)[0])
        if points < MIN_SIFT_POINTS:
            raise PhotoError(f"{points} SIFT points on the logo, at least {MIN_SIFT_POINTS} needed: too little "
                             "texture (a sharper or closer photo)")
    else:
        wall = mm.wall_colour(view)
        share = float(wall[2].mean()) if wall else 0.0
        if share < MIN_WALL:
            raise PhotoError(f"only {share:.0%} of the facade has its most frequent wall colour (saturation >= 40), "
                             f"at least {MIN_WALL:.0%} needed: a Shape is found by its wall")
    out_dir.mkdir(parents=True, exist_ok=True)
    path = out_dir / (entry["appearance"] + ".yml")
    w = mm.Writer(path)
    mm.common(w, entry)
    if entry["class"] == "Symbol":
        mm.write_symbol(w, out_dir, entry["appearance"], view, size_m, dominant_hue(view))
    else:
        mm.write_shape(w, out_dir, entry["appearance"], view, size_m)
    w.close()
    return path


def lexicon_entry(entry):
    return (f"  - name: {entry['name']}\n    class: {entry['class']}\n    definite: {str(entry['definite']).lower()}\n"
            f"    appearance: {entry['appearance']}\n")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("photo", type=pathlib.Path)
    ap.add_argument("--name", required=True, help="the landmark's name in the route language, e.g. Aldi")
    ap.add_argument("--class", dest="cls", required=True, choices=["Symbol", "Shape"])
    ap.add_argument("--size", required=True, type=float, nargs=2, metavar=("W", "H"), help="metres")
    ap.add_argument("--corners", help="X,Y X,Y X,Y X,Y: the landmark's corners in the photo, px")
    ap.add_argument("--appearance", help="the model's file name (default: the name in lower case)")
    ap.add_argument("--out-dir", type=pathlib.Path, default=mm.PACKAGE / "models")
    ap.add_argument("--indefinite", action="store_true", help="one of many alike (a Building), not a unique one")
    a = ap.parse_args(argv)
    entry = {"name": a.name, "class": a.cls, "definite": not a.indefinite,
             "appearance": a.appearance or a.name.lower()}
    try:
        if min(a.size) <= 0:
            raise PhotoError(f"--size: {a.size[0]} x {a.size[1]} m, both must be positive")
        photo = cv2.imread(str(a.photo), cv2.IMREAD_COLOR)
        if photo is None:
            raise PhotoError("cannot be read as an image")
        path = make_model(photo, entry, a.size, parse_corners(a.corners) if a.corners else None, a.out_dir)
    except PhotoError as e:
        print(f"add_landmark: {a.photo}: {e}", file=sys.stderr)
        return 2
    print(f"wrote {path} and its image; add to ril_interpreter's config/lexicon.yaml, under landmarks:\n")
    print(lexicon_entry(entry))
    return 0


if __name__ == "__main__":
    sys.exit(main())
