"""sim_snapshot, the simulator's headless picture tool, as a user runs it."""
import pathlib
import subprocess

import cv2
import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[2]
SNAPSHOT = ROOT / "devel" / "lib" / "ode_humanoid_sim" / "sim_snapshot"
CITY = ROOT / "worlds" / "miniature_city.world"


def snapshot(*args):
    return subprocess.run([str(SNAPSHOT), *map(str, args)], capture_output=True, text=True,
                          timeout=120)


def test_writes_the_stereo_pair_and_a_labelled_top_down_map(tmp_path):
    # On street x=0 south of I(0,1), heading north: the Lidl logo (yellow) ahead on the right.
    result = snapshot("--world", CITY, "--x", 0.0, "--y", 0.5, "--yaw", 1.5708, "--out-dir", tmp_path)
    assert result.returncode == 0, result.stderr
    left, right = cv2.imread(str(tmp_path / "left.png")), cv2.imread(str(tmp_path / "right.png"))
    assert left.shape == right.shape == (240, 320, 3)
    assert not np.array_equal(left, right)  # two viewpoints 7 cm apart
    top = cv2.imread(str(tmp_path / "top_down.png"))
    assert top.shape == (1024, 1024, 3)
    # The robot's arrow is drawn in magenta, the labels in white on black.
    magenta = np.all(top == (255, 0, 255), axis=2)
    assert magenta.sum() > 50
    ys, xs = np.nonzero(magenta)
    assert xs.min() < top.shape[1] / 2  # street x = 0 is west of the city's middle


def test_size_options_and_bad_input(tmp_path):
    result = snapshot("--world", CITY, "--width", 160, "--height", 120, "--top-size", 256,
                      "--out-dir", tmp_path)
    assert result.returncode == 0, result.stderr
    assert cv2.imread(str(tmp_path / "left.png")).shape == (120, 160, 3)
    missing = snapshot("--world", tmp_path / "nowhere.world")
    assert missing.returncode == 2
    assert "nowhere.world" in missing.stderr
    assert snapshot("--bogus", 1).returncode == 2
