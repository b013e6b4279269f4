#!/usr/bin/python3
"""Generates the miniature city of shared/CITY.md: worlds/miniature_city.world (SDF 1.7) and
the textures it uses (worlds/textures/*.png), all drawn here, procedurally.

    worlds/generate_city.py [--pitch 2.0] [--street-width 0.8] [--seed 0] [--out-dir worlds]

Deterministic for given options. The committed world is what this writes with the defaults
(tests/pytest/test_city_generator.py holds that); run it again after changing anything here.

Geometry is boxes only (the simulator collides and draws boxes). Conventions the loader
(ode_humanoid_sim/world_model.h) relies on:
  - world frame: origin at the centre of I(0,0) on the ground, x east, y north, z up;
    I(i,j) at (i P, j P, 0); the ground itself is the simulator's plane z = 0 (a Gazebo user
    adds a ground_plane model); the visuals at ground level lie at or just below z = 0;
  - every model is static, has one link "link"; visual and collision names are unique in it;
  - a landmark model carries <ril:landmark>, its identifying face is the visual named by its
    `facade` attribute: a box whose local -y axis is the outward normal (local x to the
    right of a viewer facing it, z up); an obstacle model carries <ril:obstacle>;
  - <ril:texture tile="m"/> in a visual: m of face per texture repeat (the renderer's
    SceneBox::texture_tile); without it one copy covers each face;
  - <diffuse> colours are linear RGB (the textures are sRGB PNGs).
"""
import argparse
import math
import pathlib
import zlib

import cv2
import numpy as np

ROBOT_HEIGHT = 0.57               # m, the humanoid (src/ode_humanoid_sim/urdf)
BUILDING_HEIGHT = (0.8, 1.0)      # m, ordinary buildings: about 1.5 robot heights
N = 4                             # intersections per grid line: I(0..3, 0..3)
BLOCKS = range(-1, N)             # B(bx, by), bx, by = -1..3
NS = "urn:ril-nav:miniature-city"

# CITY.md's landmark table: name, class, block, facing street (axis, index), between.
LANDMARKS = [
    ("TownHall", "Shape", (-1, 0), ("x", 0), ((0, 0), (0, 1))),
    ("KarStadt", "Symbol", (0, 0), ("y", 1), ((0, 1), (1, 1))),
    ("Lidl", "Symbol", (0, 1), ("y", 1), ((0, 1), (1, 1))),
    ("BurgerKing", "Symbol", (1, 0), ("y", 1), ((1, 1), (2, 1))),
    ("Parking", "Color", (2, 1), ("y", 1), ((2, 1), (3, 1))),
    ("RailwayStation", "Shape", (3, 0), ("x", 3), ((3, 0), (3, 1))),
    ("McDonalds", "Symbol", (1, 2), ("x", 2), ((2, 2), (2, 3))),
    ("Saturn", "Symbol", (0, 2), ("y", 2), ((0, 2), (1, 2))),
]

# Dominant hue of each Symbol logo (OpenCV hue, 0..179), pairwise apart; the Color landmarks
# (parking lot, crossroads patch) have their own.
LOGO_HUE = {"KarStadt": 0, "BurgerKing": 14, "Lidl": 28, "Saturn": 60, "McDonalds": 140}
PARKING_HUE, CROSSROADS_HUE = 108, 88


# ----------------------------------------------------------------------------- textures

def rng_for(seed, name):
    return np.random.default_rng([seed, zlib.crc32(name.encode())])


def hsv(h, s, v):
    """OpenCV HSV (h 0..179, s, v 0..255) -> BGR tuple of ints."""
    px = cv2.cvtColor(np.uint8([[[h, s, v]]]), cv2.COLOR_HSV2BGR)[0, 0]
    return tuple(int(c) for c in px)


def noisy(shape_hw, bgr, amplitude, rng, levels=4):
    """A plain colour with a little quantised noise (stereo texture, small PNGs)."""
    h, w = shape_hw
    img = np.empty((h, w, 3), np.float32)
    img[:] = bgr
    noise = rng.integers(-levels, levels + 1, size=(h, w, 1)).astype(np.float32)
    img += noise * (amplitude / levels)
    return np.clip(img, 0, 255).astype(np.uint8)


def text_centred(img, text, cx, cy, font, scale, color, thickness):
    (tw, th), _ = cv2.getTextSize(text, font, scale, thickness)
    cv2.putText(img, text, (int(cx - tw / 2), int(cy + th / 2)), font, scale, color, thickness,
                cv2.LINE_AA)


def fit_text(img, text, cx, cy, max_w, font, thickness, color):
    scale = 4.0
    while scale > 0.2 and cv2.getTextSize(text, font, scale, thickness)[0][0] > max_w:
        scale -= 0.05
    text_centred(img, text, cx, cy, font, scale, color, thickness)


def star(img, cx, cy, r_out, r_in, points, color, angle=0.0):
    pts = []
    for k in range(2 * points):
        r = r_out if k % 2 == 0 else r_in
        a = angle + math.pi * k / points - math.pi / 2
        pts.append((cx + r * math.cos(a), cy + r * math.sin(a)))
    cv2.fillPoly(img, [np.int32(np.round(pts))], color, cv2.LINE_AA)


def checker_border(img, cells, width, c1, c2):
    h, w = img.shape[:2]
    step = w / cells
    for k in range(cells):
        col = c1 if k % 2 == 0 else c2
        x0, x1 = int(k * step), int((k + 1) * step)
        cv2.rectangle(img, (x0, 0), (x1, width), col, -1)
        cv2.rectangle(img, (w - 1 - x1, h - 1 - width), (w - 1 - x0, h - 1), col, -1)
        cv2.rectangle(img, (0, w - 1 - x1), (width, w - 1 - x0), col, -1)
        cv2.rectangle(img, (w - 1 - width, x0), (w - 1, x1), col, -1)


S = 256  # logo side, px
F_SIMPLEX, F_DUPLEX, F_TRIPLEX, F_COMPLEX = (cv2.FONT_HERSHEY_SIMPLEX, cv2.FONT_HERSHEY_DUPLEX,
                                             cv2.FONT_HERSHEY_TRIPLEX, cv2.FONT_HERSHEY_COMPLEX)
WHITE, BLACK = (255, 255, 255), (20, 20, 20)


def logo_karstadt():
    h = LOGO_HUE["KarStadt"]
    img = np.full((S, S, 3), hsv(h, 220, 205), np.uint8)
    dark = hsv(h, 230, 110)
    checker_border(img, 16, 14, WHITE, dark)
    # a lattice of small diamonds, a big white K in a square, the name
    for gy in range(3):
        for gx in range(7):
            cx, cy = 34 + gx * 31, 42 + gy * 20
            cv2.fillPoly(img, [np.int32([(cx, cy - 7), (cx + 7, cy), (cx, cy + 7), (cx - 7, cy)])],
                         WHITE if (gx + gy) % 2 else dark, cv2.LINE_AA)
    cv2.rectangle(img, (84, 104), (172, 192), WHITE, -1)
    cv2.rectangle(img, (92, 112), (164, 184), dark, 3)
    text_centred(img, "K", 128, 148, F_TRIPLEX, 2.2, hsv(h, 220, 205), 5)
    fit_text(img, "KARSTADT", 128, 220, 200, F_DUPLEX, 2, WHITE)
    return img


def logo_lidl():
    h = LOGO_HUE["Lidl"]
    img = np.full((S, S, 3), hsv(h, 230, 235), np.uint8)
    dark = hsv(h, 200, 60)
    # concentric rotated squares around the name, sawtooth bands top and bottom
    for k, r in enumerate((118, 100, 82)):
        pts = np.int32([(128, 128 - r), (128 + r, 128), (128, 128 + r), (128 - r, 128)])
        cv2.polylines(img, [pts], True, dark, 5 if k == 0 else 3, cv2.LINE_AA)
    for x in range(0, S, 16):
        cv2.fillPoly(img, [np.int32([(x, 0), (x + 16, 0), (x + 8, 14)])], dark, cv2.LINE_AA)
        cv2.fillPoly(img, [np.int32([(x, S - 1), (x + 16, S - 1), (x + 8, S - 15)])], dark,
                     cv2.LINE_AA)
    cv2.rectangle(img, (66, 104), (190, 152), dark, -1)
    text_centred(img, "LIDL", 128, 128, F_TRIPLEX, 1.5, hsv(h, 230, 235), 3)
    for cx in (40, 216):
        for cy in (40, 216):
            cv2.circle(img, (cx, cy), 11, dark, -1, cv2.LINE_AA)
            cv2.circle(img, (cx, cy), 5, WHITE, -1, cv2.LINE_AA)
    text_centred(img, "discount", 128, 178, F_SIMPLEX, 0.6, dark, 2)
    return img


def logo_burgerking():
    h = LOGO_HUE["BurgerKing"]
    img = np.full((S, S, 3), hsv(h, 235, 240), np.uint8)
    dark = hsv(h, 220, 110)
    # a sunburst disc, a zigzag band, the name on two lines
    for k in range(24):
        a0, a1 = 2 * math.pi * k / 24, 2 * math.pi * (k + 0.5) / 24
        pts = [(128, 96), (128 + 80 * math.cos(a0), 96 + 80 * math.sin(a0)),
               (128 + 80 * math.cos(a1), 96 + 80 * math.sin(a1))]
        cv2.fillPoly(img, [np.int32(np.round(pts))], hsv(h, 140, 255), cv2.LINE_AA)
    cv2.circle(img, (128, 96), 44, WHITE, -1, cv2.LINE_AA)
    cv2.circle(img, (128, 96), 44, dark, 3, cv2.LINE_AA)
    text_centred(img, "BK", 128, 96, F_DUPLEX, 1.6, dark, 4)
    zig = [(x, 176 + (8 if (x // 16) % 2 else -8)) for x in range(0, S + 16, 16)]
    cv2.polylines(img, [np.int32(zig)], False, WHITE, 5, cv2.LINE_AA)
    fit_text(img, "BURGER", 128, 204, 170, F_COMPLEX, 2, WHITE)
    fit_text(img, "KING", 128, 234, 96, F_COMPLEX, 2, dark)
    return img


def logo_mcdonalds():
    h = LOGO_HUE["McDonalds"]
    img = np.full((S, S, 3), hsv(h, 200, 190), np.uint8)
    dark = hsv(h, 220, 80)
    # stacked white chevrons, a row of stars, the name on a dark band
    for k in range(3):
        y = 30 + 34 * k
        pts = np.int32([(30, y + 40), (78, y), (128, y + 36), (178, y), (226, y + 40)])
        cv2.polylines(img, [pts], False, WHITE if k != 1 else dark, 9, cv2.LINE_AA)
    for k in range(5):
        star(img, 36 + 46 * k, 170, 15, 6, 5, WHITE if k % 2 == 0 else dark, angle=0.2 * k)
    cv2.rectangle(img, (0, 200), (S - 1, 246), dark, -1)
    fit_text(img, "McDONALDS", 128, 223, 220, F_SIMPLEX, 2, WHITE)
    for x in range(6, S, 20):
        cv2.rectangle(img, (x, 250), (x + 9, 255), WHITE, -1)
    return img


def logo_saturn():
    h = LOGO_HUE["Saturn"]
    img = np.full((S, S, 3), hsv(h, 210, 170), np.uint8)
    dark = hsv(h, 220, 70)
    # a ringed planet, a grid of squares (stars of the night), the name
    for gy in range(4):
        for gx in range(10):
            if (gx * 7 + gy * 3) % 4 == 0:
                x, y = 10 + gx * 25, 10 + gy * 22
                cv2.rectangle(img, (x, y), (x + 6, y + 6), WHITE, -1)
    cv2.circle(img, (128, 120), 46, hsv(h, 120, 250), -1, cv2.LINE_AA)
    for k in range(-2, 3):
        cv2.line(img, (86, 120 + 14 * k), (170, 120 + 14 * k), dark, 2, cv2.LINE_AA)
    cv2.ellipse(img, (128, 120), (100, 26), -15, 0, 360, WHITE, 6, cv2.LINE_AA)
    cv2.ellipse(img, (128, 120), (86, 20), -15, 0, 360, dark, 3, cv2.LINE_AA)
    cv2.rectangle(img, (20, 186), (236, 238), WHITE, -1)
    fit_text(img, "SATURN", 128, 212, 200, F_TRIPLEX, 3, dark)
    return img


LOGOS = {"KarStadt": logo_karstadt, "Lidl": logo_lidl, "BurgerKing": logo_burgerking,
         "McDonalds": logo_mcdonalds, "Saturn": logo_saturn}


def facade_family(variant, rng):
    """Ordinary buildings: pale plaster with a grid of windows; one family, four members."""
    walls = [(196, 208, 222), (198, 198, 194), (186, 194, 212), (214, 206, 194)]
    cols, rows = [(3, 3), (2, 3), (4, 3), (3, 4)][variant]
    img = noisy((128, 128), walls[variant], 10, rng)
    band = tuple(max(0, c - 28) for c in walls[variant])
    for r in range(1, rows):
        y = int(128 * r / rows)
        cv2.line(img, (0, y), (127, y), band, 2)
    cw, rh = 128 / cols, 128 / rows
    for r in range(rows):
        for c in range(cols):
            x0, y0 = int(c * cw + cw * 0.22), int(r * rh + rh * 0.2)
            x1, y1 = int((c + 1) * cw - cw * 0.22), int((r + 1) * rh - rh * 0.25)
            cv2.rectangle(img, (x0, y0), (x1, y1), (92, 78, 66), -1)
            cv2.rectangle(img, (x0, y0), (x1, y1), (235, 235, 235), 2)
            cv2.line(img, ((x0 + x1) // 2, y0), ((x0 + x1) // 2, y1), (235, 235, 235), 1)
            cv2.line(img, (x0 - 2, y1 + 3), (x1 + 2, y1 + 3), band, 2)
    return img


def townhall_facade(rng):
    img = noisy((200, 256), (150, 190, 214), 8, rng)
    shadow = (104, 140, 168)
    cv2.fillPoly(img, [np.int32([(20, 40), (128, 4), (236, 40)])], (170, 206, 226), cv2.LINE_AA)
    cv2.polylines(img, [np.int32([(20, 40), (128, 4), (236, 40)])], True, shadow, 3, cv2.LINE_AA)
    for k in range(7):  # columns
        x = 24 + 34 * k
        cv2.rectangle(img, (x, 44), (x + 10, 178), (182, 214, 232), -1)
        cv2.line(img, (x + 10, 44), (x + 10, 178), shadow, 2)
    for k in range(6):  # arched windows between the columns
        x = 41 + 34 * k
        cv2.rectangle(img, (x, 80), (x + 14, 120), (90, 70, 56), -1)
        cv2.circle(img, (x + 7, 80), 7, (90, 70, 56), -1, cv2.LINE_AA)
    cv2.rectangle(img, (110, 130), (146, 178), (50, 60, 90), -1)  # door
    cv2.rectangle(img, (76, 48), (180, 70), (215, 228, 236), -1)
    text_centred(img, "TOWN HALL", 128, 59, F_DUPLEX, 0.55, (60, 80, 100), 1)
    for k in range(3):  # steps
        cv2.rectangle(img, (0, 180 + 7 * k), (255, 186 + 7 * k), (170 - 20 * k,) * 3, -1)
    return img


def clock_face(rng):
    img = noisy((128, 128), (150, 190, 214), 8, rng)
    cv2.circle(img, (64, 64), 52, (245, 245, 245), -1, cv2.LINE_AA)
    cv2.circle(img, (64, 64), 52, (40, 40, 40), 4, cv2.LINE_AA)
    for k in range(12):
        a = 2 * math.pi * k / 12
        r0 = 38 if k % 3 else 32
        cv2.line(img, (int(64 + r0 * math.cos(a)), int(64 + r0 * math.sin(a))),
                 (int(64 + 46 * math.cos(a)), int(64 + 46 * math.sin(a))), (30, 30, 30), 3,
                 cv2.LINE_AA)
    cv2.line(img, (64, 64), (64, 28), (30, 30, 30), 4, cv2.LINE_AA)
    cv2.line(img, (64, 64), (90, 76), (30, 30, 30), 4, cv2.LINE_AA)
    return img


def station_facade(rng):
    img = noisy((128, 256), (64, 84, 150), 10, rng)
    mortar = (150, 160, 170)
    for r in range(0, 128, 8):  # bricks
        cv2.line(img, (0, r), (255, r), mortar, 1)
        off = 0 if (r // 8) % 2 == 0 else 8
        for x in range(off, 256, 16):
            cv2.line(img, (x, r), (x, r + 8), mortar, 1)
    glass, frame = (120, 96, 70), (220, 225, 225)
    for cx in (48, 128, 208):  # three arched windows
        cv2.rectangle(img, (cx - 26, 52), (cx + 26, 118), glass, -1)
        cv2.ellipse(img, (cx, 52), (26, 26), 0, 180, 360, glass, -1, cv2.LINE_AA)
        cv2.ellipse(img, (cx, 52), (26, 26), 0, 180, 360, frame, 2, cv2.LINE_AA)
        for dx in (-13, 0, 13):
            cv2.line(img, (cx + dx, 30 if dx == 0 else 36), (cx + dx, 118), frame, 2)
        cv2.line(img, (cx - 26, 80), (cx + 26, 80), frame, 2)
        cv2.rectangle(img, (cx - 26, 52), (cx + 26, 118), frame, 2)
    cv2.rectangle(img, (70, 2), (186, 22), (230, 230, 230), -1)
    text_centred(img, "STATION", 128, 12, F_SIMPLEX, 0.55, (40, 40, 40), 2)
    return img


def street_texture(rng):
    img = noisy((128, 128), (96, 96, 98), 14, rng)
    for _ in range(60):  # darker patches
        x, y = (int(v) for v in rng.integers(0, 128, 2))
        cv2.circle(img, (x, y), int(rng.integers(1, 4)), (74, 74, 76), -1)
    return img


def pavement_texture(rng):
    img = noisy((128, 128), (178, 186, 190), 10, rng)
    for k in range(0, 128, 32):
        cv2.line(img, (0, k), (127, k), (128, 134, 138), 2)
        cv2.line(img, (k, 0), (k, 127), (128, 134, 138), 2)
    return img


def crossroads_texture(rng):
    img = noisy((128, 128), hsv(CROSSROADS_HUE, 200, 170), 8, rng)
    cv2.rectangle(img, (10, 10), (117, 117), WHITE, 4)
    cv2.circle(img, (64, 64), 30, WHITE, 4, cv2.LINE_AA)
    return img


def parking_texture(rng):
    img = noisy((256, 256), hsv(PARKING_HUE, 190, 175), 8, rng)
    # bays along the north and south edges, a big P in the middle (top of image = north)
    for x in range(16, 256, 37):
        cv2.line(img, (x, 0), (x, 72), WHITE, 4)
        cv2.line(img, (x, 183), (x, 255), WHITE, 4)
    cv2.line(img, (0, 4), (255, 4), WHITE, 4)
    cv2.line(img, (0, 251), (255, 251), WHITE, 4)
    cv2.circle(img, (128, 128), 40, WHITE, -1, cv2.LINE_AA)
    text_centred(img, "P", 128, 128, F_DUPLEX, 2.0, hsv(PARKING_HUE, 190, 175), 6)
    return img


def barrier_texture(rng):
    img = np.full((64, 128, 3), WHITE, np.uint8)
    for x in range(-64, 192, 32):
        cv2.fillPoly(img, [np.int32([(x, 63), (x + 16, 63), (x + 80, 0), (x + 64, 0)])],
                     (30, 30, 210), cv2.LINE_AA)
    cv2.rectangle(img, (0, 0), (127, 63), BLACK, 3)
    return img


def box_texture(rng):
    img = noisy((128, 128), (90, 140, 190), 10, rng)
    cv2.rectangle(img, (54, 0), (74, 127), (150, 190, 215), -1)
    cv2.rectangle(img, (6, 6), (121, 121), (60, 100, 140), 2)
    for y in (30, 98):
        cv2.arrowedLine(img, (24, y + 8), (24, y - 12), (40, 40, 40), 3, tipLength=0.4)
        cv2.arrowedLine(img, (104, y + 8), (104, y - 12), (40, 40, 40), 3, tipLength=0.4)
    return img


def make_textures(seed):
    """name -> BGR image."""
    tex = {}
    for name, fn in LOGOS.items():
        tex["logo_" + name.lower()] = fn()
    for k in range(4):
        tex["facade_%d" % k] = facade_family(k, rng_for(seed, "facade_%d" % k))
    for name, fn in (("townhall_facade", townhall_facade), ("townhall_clock", clock_face),
                     ("station_facade", station_facade), ("street", street_texture),
                     ("pavement", pavement_texture), ("crossroads", crossroads_texture),
                     ("parking", parking_texture), ("barrier", barrier_texture),
                     ("box", box_texture)):
        tex[name] = fn(rng_for(seed, name))
    return tex


# ----------------------------------------------------------------------------- SDF

def num(v):
    s = ("%.6f" % v).rstrip("0").rstrip(".")
    return "0" if s in ("-0", "") else s


def nums(vs):
    return " ".join(num(v) for v in vs)


def srgb_to_linear(c):
    c = c / 255.0
    return c / 12.92 if c <= 0.04045 else ((c + 0.055) / 1.055) ** 2.4


def linear_rgb(bgr):
    return tuple(round(srgb_to_linear(c), 4) for c in (bgr[2], bgr[1], bgr[0]))


class Model:
    """A static model with one link; parts are boxes in the model frame (x, y, z, yaw)."""

    def __init__(self, name, x, y, meta):
        self.name, self.x, self.y, self.meta = name, x, y, meta
        self.parts = []

    def box(self, name, xyz, size, color, texture=None, tile=0.0, yaw=0.0, collide=True,
            visual=True):
        self.parts.append(dict(name=name, xyz=xyz, size=size, color=color, texture=texture,
                               tile=tile, yaw=yaw, collide=collide, visual=visual))

    def sdf(self, textures):
        out = ['    <model name="%s">' % self.name, "      <static>true</static>",
               "      <pose>%s 0 0 0 0</pose>" % nums((self.x, self.y))]
        out += ["      " + m for m in self.meta]
        out.append('      <link name="link">')
        for p in self.parts:
            pose = "<pose>%s 0 0 %s</pose>" % (nums(p["xyz"]), num(p["yaw"]))
            geom = "<geometry><box><size>%s</size></box></geometry>" % nums(p["size"])
            if p["visual"]:
                color = p["color"]
                if p["texture"] is not None:
                    color = tuple(float(c) for c in textures[p["texture"]].reshape(-1, 3).mean(0))
                rgb = nums(linear_rgb(color)) + " 1"
                out += ['        <visual name="%s">' % p["name"], "          " + pose,
                        "          " + geom,
                        "          <material><ambient>%s</ambient><diffuse>%s</diffuse>" % (rgb, rgb)]
                if p["texture"] is not None:
                    out.append("            <pbr><metal><albedo_map>textures/%s.png</albedo_map>"
                               "</metal></pbr>" % p["texture"])
                out.append("          </material>")
                if p["tile"] > 0:
                    out.append('          <ril:texture tile="%s"/>' % num(p["tile"]))
                out.append("        </visual>")
            if p["collide"]:
                out += ['        <collision name="%s">' % p["name"], "          " + pose,
                        "          " + geom, "        </collision>"]
        out += ["      </link>", "    </model>"]
        return out


def facade_yaw(normal):
    """Yaw of a facade box whose local -y axis is the outward normal (nx, ny)."""
    return math.atan2(normal[0], -normal[1])


def build_world(P, W, seed, textures):
    hw = W / 2
    pave = 0.075 * P                   # pavement between the kerb and a building
    foot = P - W - 2 * pave            # building footprint side
    if foot < 0.3:
        raise SystemExit("generate_city: pitch %.3g too small for street width %.3g" % (P, W))
    kerb = 0.05 * W                    # kerb line width
    rng = np.random.default_rng(seed)
    models = []

    def block_centre(b):
        return ((b[0] + 0.5) * P, (b[1] + 0.5) * P)

    def facing(block, street):
        """Outward normal of the block's side on the street."""
        axis, idx = street
        lo = block[0] if axis == "x" else block[1]
        assert idx in (lo, lo + 1), (block, street)
        s = -1.0 if idx == lo else 1.0
        return (s, 0.0) if axis == "x" else (0.0, s)

    def lm_meta(name, cls, block, street, between, facade="facade"):
        return ['<ril:landmark name="%s" class="%s" definite="true" block="%d %d" faces="%s=%d" '
                'between="I(%d,%d) I(%d,%d)" facade="%s"/>'
                % (name, cls, block[0], block[1], street[0], street[1], *between[0],
                   *between[1], facade)]

    # ground (visual only: the simulator's ground is the plane z = 0)
    g = Model("ground", 1.5 * P, 1.5 * P, [])
    span = 5 * P + P
    g.box("pavement", (0, 0, -0.014), (span, span, 0.02), None, texture="pavement", tile=0.5,
          collide=False)
    models.append(g)

    # streets along every grid line, kerb lines along both edges of every segment
    st = Model("streets", 0, 0, [])
    length = (N - 1) * P + W
    kerb_bgr = (222, 226, 228)
    for i in range(N):
        st.box("street_x%d" % i, (i * P, 1.5 * P, -0.003), (W, length, 0.002), None,
               texture="street", tile=1.0, collide=False)
        st.box("street_y%d" % i, (1.5 * P, i * P, -0.003), (length, W, 0.002), None,
               texture="street", tile=1.0, collide=False)
    for i in range(N):
        for j in range(N - 1):
            seg = P - W
            for side, s in (("w", -1), ("e", 1)):
                st.box("kerb_x%d_%d%d_%s" % (i, j, j + 1, side),
                       (i * P + s * (hw - kerb / 2), (j + 0.5) * P, -0.001), (kerb, seg, 0.002),
                       kerb_bgr, collide=False)
            for side, s in (("s", -1), ("n", 1)):
                st.box("kerb_y%d_%d%d_%s" % (i, j, j + 1, side),
                       ((j + 0.5) * P, i * P + s * (hw - kerb / 2), -0.001), (seg, kerb, 0.002),
                       kerb_bgr, collide=False)
    models.append(st)

    # a crossroads patch at every intersection (all alike: an indefinite Color landmark)
    for i in range(N):
        for j in range(N):
            m = Model("crossroads_%d_%d" % (i, j), i * P, j * P,
                      ['<ril:landmark name="CrossRoads" class="Color" definite="false" '
                       'at="I(%d,%d)"/>' % (i, j)])
            m.box("patch", (0, 0, -0.001), (W, W, 0.002), None, texture="crossroads",
                  collide=False)
            models.append(m)

    # the landmarks of CITY.md's table
    body_bgr = (200, 206, 210)
    for name, cls, block, street, between in LANDMARKS:
        cx, cy = block_centre(block)
        n = facing(block, street)
        yaw = facade_yaw(n)
        half = foot / 2
        meta = lm_meta(name, cls, block, street, between)
        m = Model(name.lower(), cx, cy, meta)
        if cls == "Symbol":
            hgt = 0.9
            m.box("body", (0, 0, hgt / 2), (foot, foot, hgt), body_bgr)
            side = min(0.6 * foot, 0.6 * hgt)
            t = 0.01
            m.box("facade", (n[0] * (half + t / 2), n[1] * (half + t / 2), 0.55 * hgt),
                  (side, t, side), None, texture="logo_" + name.lower(), yaw=yaw, collide=False)
        elif name == "TownHall":
            hgt = 0.7
            stone = (150, 190, 214)
            m.box("body", (0, 0, hgt / 2), (foot, foot, hgt), stone)
            tw, th = 0.33 * foot, 1.55  # the tower rises from the middle of the roof
            m.box("tower", (0, 0, th / 2), (tw, tw, th), stone)
            m.box("tower_cap", (0, 0, th + 0.06), (tw * 0.75, tw * 0.75, 0.12), (70, 80, 84))
            m.box("tower_top", (0, 0, th + 0.16), (tw * 0.45, tw * 0.45, 0.08), (70, 80, 84))
            m.box("spire", (0, 0, th + 0.28), (0.035, 0.035, 0.16), (60, 150, 190))
            t = 0.01
            m.box("clock", (n[0] * (tw / 2 + t / 2), n[1] * (tw / 2 + t / 2), th - 0.2),
                  (tw * 0.8, t, tw * 0.8), None, texture="townhall_clock", yaw=yaw,
                  collide=False)
            m.box("facade", (n[0] * (half + t / 2), n[1] * (half + t / 2), hgt / 2),
                  (foot, t, hgt), None, texture="townhall_facade", yaw=yaw, collide=False)
        elif name == "RailwayStation":
            # a hall at the street side of its footprint, under a long barrel roof that runs
            # along the street, stepped in boxes
            wall, depth, layers, rise = 0.55, 0.85 * foot, 5, 0.34

            def size_of(across, along, h):  # across: perpendicular to the street
                return (across, along, h) if n[0] else (along, across, h)

            def toward_street(d, z):
                return (n[0] * d, n[1] * d, z)

            d_hall = half - depth / 2
            m.box("walls", toward_street(d_hall, wall / 2), size_of(depth, foot, wall),
                  (64, 84, 150))
            for k in range(layers):
                z0 = wall + rise * k / layers
                w = depth * math.sqrt(1 - ((k + 0.5) / layers) ** 2)
                m.box("roof_%d" % k, toward_street(d_hall, z0 + rise / layers / 2),
                      size_of(w, foot * 1.04, rise / layers), (140, 150, 100))
            t = 0.01
            m.box("facade", toward_street(half + t / 2, wall / 2), (foot, t, wall), None,
                  texture="station_facade", yaw=yaw, collide=False)
        elif name == "Parking":
            # an open coloured lot: no building, no collision
            m.box("facade", (0, 0, -0.001), (foot, foot, 0.002), None, texture="parking",
                  yaw=yaw, collide=False)
        models.append(m)

    # one ordinary building in every other block
    taken = {b for _, _, b, _, _ in LANDMARKS}
    for bx in BLOCKS:
        for by in BLOCKS:
            if (bx, by) in taken:
                continue
            cx, cy = block_centre((bx, by))
            hgt = round(float(rng.uniform(*BUILDING_HEIGHT)), 2)
            variant = int(rng.integers(0, 4))
            m = Model("building_%s_%s" % (str(bx).replace("-", "m"), str(by).replace("-", "m")),
                      cx, cy, ['<ril:landmark name="Building" class="Texture" definite="false" '
                               'block="%d %d" faces="all"/>' % (bx, by)])
            m.box("body", (0, 0, hgt / 2), (foot, foot, hgt), None,
                  texture="facade_%d" % variant)
            models.append(m)

    # obstacles the robot does not know about
    o1 = Model("obstacle_O1", 1.5 * P, P + W / 4,
               ['<ril:obstacle name="O1" street="y=1" between="I(1,1) I(2,1)"/>'])
    o1.box("barrier", (0, 0, 0.15), (0.3 * P, hw - 0.02, 0.3), None, texture="barrier")
    models.append(o1)

    o2 = Model("obstacle_O2", 3 * P + W / 4, 1.5 * P,
               ['<ril:obstacle name="O2" street="x=3" between="I(3,1) I(3,2)"/>'])
    orange, white = hsv(LOGO_HUE["BurgerKing"], 235, 245), (240, 240, 240)
    for k, dy in enumerate((-0.2 * P, 0.0, 0.2 * P)):
        for part, z0, z1, s, col in (("base", 0.0, 0.02, 0.14, (40, 40, 40)),
                                     ("body", 0.02, 0.14, 0.09, orange),
                                     ("band", 0.14, 0.17, 0.07, white),
                                     ("top", 0.17, 0.24, 0.045, orange)):
            o2.box("cone%d_%s" % (k, part), (0, dy, (z0 + z1) / 2), (s, s, z1 - z0), col)
    models.append(o2)

    o3 = Model("obstacle_O3", 2.5 * P, 2 * P,
               ['<ril:obstacle name="O3" street="y=2" between="I(2,2) I(3,2)"/>'])
    o3.box("box", (0, 0, 0.125), (0.15 * P, W / 4, 0.25), None, texture="box")
    models.append(o3)

    head = [
        '<?xml version="1.0"?>',
        "<!-- The miniature city of shared/CITY.md, generated by worlds/generate_city.py",
        "     (pitch %s m, street width %s m, seed %d): do not edit, run the generator. -->"
        % (num(P), num(W), seed),
        '<sdf version="1.7" xmlns:ril="%s">' % NS,
        '  <world name="miniature_city">',
        '    <ril:city pitch="%s" street_width="%s" seed="%d"/>' % (num(P), num(W), seed),
        "    <gravity>0 0 -9.81</gravity>",
        "    <scene>",
        "      <ambient>0.45 0.45 0.45 1</ambient>",
        "      <background>0.62 0.75 0.9 1</background>",
        "      <shadows>false</shadows>",
        "    </scene>",
        '    <light type="directional" name="sun">',
        "      <cast_shadows>false</cast_shadows>",
        "      <diffuse>0.6 0.6 0.6 1</diffuse>",
        "      <specular>0.1 0.1 0.1 1</specular>",
        "      <direction>-0.4 -0.3 -1</direction>",
        "    </light>",
    ]
    body = []
    for m in models:
        body += m.sdf(textures)
    return "\n".join(head + body + ["  </world>", "</sdf>"]) + "\n"


def main(argv=None):
    here = pathlib.Path(__file__).resolve().parent
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--pitch", type=float, default=2.0, help="m between intersections")
    ap.add_argument("--street-width", type=float, default=0.8, help="m")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--out-dir", type=pathlib.Path, default=here)
    args = ap.parse_args(argv)
    if args.pitch <= 0 or args.street_width <= 0:
        ap.error("pitch and street width must be positive")
    textures = make_textures(args.seed)
    world = build_world(args.pitch, args.street_width, args.seed, textures)
    tex_dir = args.out_dir / "textures"
    tex_dir.mkdir(parents=True, exist_ok=True)
    for name, img in sorted(textures.items()):
        cv2.imwrite(str(tex_dir / (name + ".png")), img, [cv2.IMWRITE_PNG_COMPRESSION, 9])
    (args.out_dir / "miniature_city.world").write_text(world)


if __name__ == "__main__":
    main()
