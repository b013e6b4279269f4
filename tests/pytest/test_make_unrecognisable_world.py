"""tests/scripts/make_unrecognisable_world.py: the copy of the city for issue 7's run "a definite
landmark made unrecognisable" differs from the world only in that landmark's facade material
(an ordinary Building facade texture and its colour), loads in the simulator, and no longer
shows the logo."""
import subprocess
import sys

import cv2
import numpy as np
import pytest
import yaml

from sketch_tools import ROOT, tool

sys.path.insert(0, str(ROOT / "tests" / "scripts"))
import city_judge  # noqa: E402

TOOL = ROOT / "tests" / "scripts" / "make_unrecognisable_world.py"
WORLD = ROOT / "worlds" / "miniature_city.world"
META = ROOT / "tests" / "data" / "routes" / "station_to_lidl.yaml"


def make(tmp_path, *args):
    out = tmp_path / "run" / "city.world"
    result = subprocess.run(["/usr/bin/python3", str(TOOL), "--out", str(out), *args],
                            capture_output=True, text=True, timeout=60)
    return result, out


@pytest.fixture(scope="module")
def swapped(tmp_path_factory):
    u = yaml.safe_load(META.read_text())["unrecognisable"]
    result, out = make(tmp_path_factory.mktemp("unrecognisable"), "--landmark", u["landmark"],
                       "--texture", u["texture"])
    assert result.returncode == 0, result.stderr
    return u, out


def test_the_copy_differs_only_in_the_landmark_s_facade_material(swapped):
    u, out = swapped
    old, new = WORLD.read_text().splitlines(), out.read_text().splitlines()
    assert len(old) == len(new)
    changed = [k for k, (a, b) in enumerate(zip(old, new)) if a != b]
    assert len(changed) == 2
    # both lines inside the landmark model's facade visual
    model_start = max(k for k in range(changed[0]) if old[k].startswith("    <model "))
    assert any('<ril:landmark name="%s"' % u["landmark"] in line for line in old[model_start:changed[0]])
    visual_start = max(k for k in range(changed[0]) if "<visual " in old[k])
    assert 'name="facade"' in old[visual_start]
    assert all("</visual>" not in line for line in old[visual_start:changed[1]])
    assert "<material><ambient>" in new[changed[0]]
    assert "textures/%s.png" % u["texture"] in new[changed[1]]
    assert "logo_" in old[changed[1]]
    # the colour is that of an ordinary building with the same texture
    text = WORLD.read_text()
    k = text.index("textures/%s.png" % u["texture"])
    colour_line = text.rfind("<material>", 0, k)
    assert text[colour_line:text.index("\n", colour_line)] == new[changed[0]].strip()


def test_the_judge_reads_the_copy_as_the_same_city(swapped):
    _, out = swapped
    a, b = city_judge.City(WORLD), city_judge.City(out)
    assert {n: (l.facade, l.street, l.between) for n, l in a.landmarks.items()} == \
        {n: (l.facade, l.street, l.between) for n, l in b.landmarks.items()}
    assert [r.corners for r in a.buildings] == [r.corners for r in b.buildings]
    # every texture of the copy resolves next to it (the textures symlink)
    for line in out.read_text().splitlines():
        if "<albedo_map>" in line:
            rel = line.split("<albedo_map>")[1].split("</albedo_map>")[0]
            assert (out.parent / rel).is_file(), rel


def test_bad_input_is_refused(tmp_path):
    result, _ = make(tmp_path, "--landmark", "Kiosk")
    assert result.returncode != 0 and "Kiosk" in result.stderr
    result, _ = make(tmp_path, "--landmark", "BurgerKing", "--texture", "logo_lidl")
    assert result.returncode != 0 and "logo_lidl" in result.stderr
    result = subprocess.run(["/usr/bin/python3", str(TOOL), "--landmark", "Lidl", "--out", str(WORLD)],
                            capture_output=True, text=True, timeout=60)
    assert result.returncode != 0 and "overwrite" in result.stderr


def orange_fraction(png):
    hsv = cv2.cvtColor(cv2.imread(str(png)), cv2.COLOR_BGR2HSV)
    h, s, v = hsv[..., 0].astype(int), hsv[..., 1], hsv[..., 2]
    return float(np.mean((abs(h - 14) <= 5) & (s > 150) & (v > 120)))


def test_the_simulator_renders_the_copy_without_the_logo(swapped, tmp_path):
    u, out = swapped
    snapshot = tool("sim_snapshot", "ode_humanoid_sim")
    assert u["landmark"] == "BurgerKing"  # Burger King's logo is orange (hue 14)
    lm = city_judge.city().landmarks[u["landmark"]]
    x, y = lm.facade[0], 1.0 * city_judge.city().pitch          # on y=1, facing the facade
    fractions = []
    for world, d in ((WORLD, tmp_path / "orig"), (out, tmp_path / "swapped")):
        r = subprocess.run([str(snapshot), "--world", str(world), "--x", str(x), "--y", str(y),
                            "--yaw", "-1.5708", "--out-dir", str(d)], capture_output=True,
                           text=True, timeout=120)
        assert r.returncode == 0, r.stderr
        fractions.append(orange_fraction(d / "left.png"))
    assert fractions[0] > 0.05 and fractions[1] < 0.2 * fractions[0], fractions
