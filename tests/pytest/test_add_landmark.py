"""add_landmark.py makes a landmark's model from a photo of it: photos of the city's own artwork
(a logo, the station's facade) taken at a slant under a dimmer light with sensor noise give
models that agree with the artwork itself; photos that cannot make a model are refused with
the photo's name and the reason."""
import os
import pathlib
import shutil
import subprocess
import sys

import cv2
import numpy as np
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
TOOL = ROOT / "src" / "landmark_anchoring" / "scripts" / "add_landmark.py"
MODELS = ROOT / "src" / "landmark_anchoring" / "models"
sys.path.insert(0, str(ROOT / "worlds"))
import generate_city  # noqa: E402

CORNERS = [[150, 100], [520, 140], [500, 330], [170, 360]]  # the landmark in the 640 x 480 photo


def photograph(art, corners=CORNERS, gain=0.8, noise=2.0, seed=3):
    """`art` seen at a slant (its corners at `corners`) in front of a blurred random background,
    darker by `gain`, with Gaussian noise."""
    rng = np.random.default_rng(seed)
    bg = cv2.GaussianBlur(rng.uniform(60, 200, (480, 640, 3)).astype(np.float32), (0, 0), 6)
    h, w = art.shape[:2]
    to_photo = cv2.getPerspectiveTransform(np.float32([[0, 0], [w - 1, 0], [w - 1, h - 1], [0, h - 1]]),
                                           np.float32(corners))
    seen = cv2.warpPerspective(art.astype(np.float32), to_photo, (640, 480), flags=cv2.INTER_AREA)
    inside = cv2.warpPerspective(np.ones((h, w), np.float32), to_photo, (640, 480))[..., None]
    img = (bg * (1 - inside) + seen * inside) * gain + rng.normal(0, noise, bg.shape)
    return np.clip(img, 0, 255).astype(np.uint8)


def run(tmp_path, photo, *args):
    path = tmp_path / "photo.png"
    cv2.imwrite(str(path), photo)
    return subprocess.run(["/usr/bin/python3", str(TOOL), str(path), "--out-dir", str(tmp_path / "models"), *args],
                          capture_output=True, text=True, timeout=120)


def corners_arg(corners=CORNERS):
    return " ".join(f"{x},{y}" for x, y in corners)


@pytest.fixture(scope="module")
def textures():
    return generate_city.make_textures(0)


def test_a_logo_from_a_slanted_photo_matches_its_artwork(tmp_path, textures):
    art = textures["logo_lidl"]
    r = run(tmp_path, photograph(art), "--name", "Aldi", "--class", "Symbol", "--size", "0.54", "0.54",
            "--corners", corners_arg())
    assert r.returncode == 0, r.stderr
    assert "name: Aldi" in r.stdout and "appearance: aldi" in r.stdout  # the lexicon entry
    fs = cv2.FileStorage(str(tmp_path / "models" / "aldi.yml"), cv2.FILE_STORAGE_READ)
    assert fs.getNode("name").string() == "Aldi" and fs.getNode("feature_class").string() == "Symbol"
    assert fs.getNode("size_m").mat().ravel().tolist() == [0.54, 0.54]
    # Its colours: the artwork's hue (the generator paints the logo in it), the same histogram.
    bins = int(fs.getNode("hue_bins").real())
    assert int(fs.getNode("dominant_hue").real()) * bins // 180 == generate_city.LOGO_HUE["Lidl"] * bins // 180
    hist = fs.getNode("hue_histogram").mat().ravel()
    ref = cv2.FileStorage(str(MODELS / "lidl.yml"), cv2.FILE_STORAGE_READ)  # made from the artwork
    assert np.corrcoef(hist, ref.getNode("hue_histogram").mat().ravel())[0, 1] > 0.9
    # Its front view: the model's SIFT points match the artwork's under a homography that takes
    # the model image's corners onto the artwork's (the photo's slant undone).
    img = cv2.imread(str(tmp_path / "models" / fs.getNode("image").string()))
    kp = fs.getNode("sift_keypoints").mat()
    desc = fs.getNode("sift_descriptors").mat()
    assert len(kp) >= 20
    art_kp, art_desc = cv2.SIFT_create(contrastThreshold=0.03).detectAndCompute(cv2.cvtColor(art, cv2.COLOR_BGR2GRAY),
                                                                                None)
    pairs = [m for m, n in cv2.BFMatcher().knnMatch(desc, art_desc, k=2) if m.distance < 0.8 * n.distance]
    src = np.float32([kp[m.queryIdx, :2] for m in pairs])
    dst = np.float32([art_kp[m.trainIdx].pt for m in pairs])
    H, inliers = cv2.findHomography(src, dst, cv2.RANSAC, 3.0)
    assert H is not None and inliers.sum() >= 30
    h, w = img.shape[:2]
    mapped = cv2.perspectiveTransform(np.float32([[[0, 0]], [[w, 0]], [[w, h]], [[0, h]]]), H).reshape(4, 2)
    expected = np.float32([[0, 0], [art.shape[1], 0], [art.shape[1], art.shape[0]], [0, art.shape[0]]])
    assert np.abs(mapped - expected).max() < 0.03 * art.shape[1]


def test_a_facade_from_a_slanted_photo_has_its_walls_colour_and_openings(tmp_path, textures):
    art = textures["station_facade"]
    size = (0.9, 0.55)
    r = run(tmp_path, photograph(art), "--name", "Museum", "--class", "Shape", "--size", *map(str, size),
            "--corners", corners_arg())
    assert r.returncode == 0, r.stderr
    fs = cv2.FileStorage(str(tmp_path / "models" / "museum.yml"), cv2.FILE_STORAGE_READ)
    assert fs.getNode("feature_class").string() == "Shape"
    # The model make_models.py makes from the artwork itself: the same wall hue band, the same
    # openings (bounding boxes in metres on the facade).
    ref = cv2.FileStorage(str(MODELS / "railwaystation.yml"), cv2.FILE_STORAGE_READ)
    for key in ("wall_lo", "wall_hi"):
        assert abs(fs.getNode(key).mat()[0, 0] - ref.getNode(key).mat()[0, 0]) <= 2, key
    assert openings(fs) and len(openings(fs)) == len(openings(ref))
    for m, r in zip(openings(fs), openings(ref)):
        assert np.abs(np.subtract(m, r)).max() < 0.025, (m, r)  # metres


def openings(fs):
    """A Shape model's openings as sorted (x0, z0, width, height), metres."""
    boxes = []
    for i in range(int(fs.getNode("window_count").real())):
        c = fs.getNode("window_%d" % i).mat()
        boxes.append((round(float(c[:, 0].min()), 2), float(c[:, 1].min()), float(np.ptp(c[:, 0])), float(np.ptp(c[:, 1]))))
    return sorted(boxes)


RECOGNITION_TEST = ROOT / "devel" / "lib" / "landmark_anchoring" / "anchoring_recognition_test"


@pytest.mark.skipif(not RECOGNITION_TEST.exists(), reason="the workspace is not built")
def test_logos_from_photos_are_recognised_in_the_rendered_city(tmp_path, textures):
    """Every logo's model replaced by one made from a slanted, dim, noisy photo of its artwork:
    the recognition gtest (every landmark from its street, judged by the world's geometry)
    still finds the logos with precision and recall >= 0.95 and no logo taken for another."""
    models = tmp_path / "models"
    shutil.copytree(MODELS, models)
    for k, name in enumerate(generate_city.LOGOS):
        ref = cv2.FileStorage(str(MODELS / (name.lower() + ".yml")), cv2.FILE_STORAGE_READ)
        w, h = ref.getNode("size_m").mat().ravel()
        r = run(tmp_path, photograph(textures["logo_" + name.lower()], seed=10 + k), "--name", name, "--class", "Symbol",
                "--size", str(w), str(h), "--corners", corners_arg())
        assert r.returncode == 0, r.stderr
    assert (models / "lidl.png").read_bytes() != (MODELS / "lidl.png").read_bytes()
    out = subprocess.run([str(RECOGNITION_TEST)], env=dict(os.environ, ANCHORING_MODELS_DIR=str(models)),
                         capture_output=True, text=True, timeout=600).stdout
    row = next(line for line in out.splitlines() if line.startswith("| Symbol |")).split("|")
    recall, precision = float(row[4]), float(row[7])
    assert recall >= 0.95 and precision >= 0.95, out
    assert "recognised as" not in out, out  # the gtest's confusion check


@pytest.mark.parametrize("photo, args, message", [
    ("flat", ["--class", "Symbol"], "coloured"),
    ("grey_noise", ["--class", "Symbol"], "coloured"),
    ("flat", ["--class", "Shape"], "wall"),
    ("logo", ["--class", "Symbol", "--corners", "10,10 900,10 900,400 10,400"], "outside the photo"),
    ("logo", ["--class", "Symbol", "--corners", "10,10 300,300 300,10 10,300"], "quadrilateral"),
    ("logo", ["--class", "Symbol", "--corners", "10,10 20"], "four X,Y pairs"),
    ("logo", ["--class", "Symbol", "--size", "0", "1"], "positive"),
])
def test_a_photo_that_cannot_make_a_model_is_refused_naming_it(tmp_path, textures, photo, args, message):
    rng = np.random.default_rng(1)
    img = {"flat": np.full((480, 640, 3), 128, np.uint8),
           "grey_noise": np.repeat(rng.integers(0, 255, (480, 640, 1), dtype=np.uint8), 3, axis=2),
           "logo": photograph(textures["logo_lidl"])}[photo]
    sized = args if "--size" in args else args + ["--size", "0.5", "0.5"]
    r = run(tmp_path, img, "--name", "X", *sized)
    assert r.returncode == 2
    assert "photo.png" in r.stderr and message in r.stderr, r.stderr
    assert not (tmp_path / "models" / "x.yml").exists()


def test_an_unreadable_photo_is_refused(tmp_path):
    bad = tmp_path / "not_an_image.jpg"
    bad.write_text("hello")
    r = subprocess.run(["/usr/bin/python3", str(TOOL), str(bad), "--name", "X", "--class", "Symbol", "--size", "1", "1",
                        "--out-dir", str(tmp_path)], capture_output=True, text=True, timeout=60)
    assert r.returncode == 2 and "not_an_image.jpg: cannot be read" in r.stderr
