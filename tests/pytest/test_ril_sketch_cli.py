"""ril_sketch, the sketch converter and renderer, used as a person would (no roscore)."""
import json
import subprocess

import pytest

from sketch_tools import ROOT, tool

RIL_SKETCH = tool("ril_sketch")
SKETCHES = ROOT / "tests" / "data" / "sketches"
FIG2 = SKETCHES / "fig2_townhall_to_railway.json"
GOLDEN = ROOT / "tests" / "data" / "golden"
FIG4 = (GOLDEN / "fig4_townhall_to_railway.sym").read_text()


def ril_sketch(*args, stdin=None):
    return subprocess.run([str(RIL_SKETCH), *map(str, args)], input=stdin, capture_output=True,
                          text=True, timeout=60)


def test_convert_prints_the_ril_then_the_script():
    result = ril_sketch("convert", FIG2)
    assert result.returncode == 0, result.stderr
    assert result.stderr == ""
    ril, script = result.stdout.split("\n\n")
    assert ril + "\n" == (GOLDEN / "fig2_townhall_to_railway.ril").read_text()
    assert script == FIG4
    assert ril_sketch("convert", "--format", "fig4", FIG2).stdout == FIG4
    assert ril_sketch("convert", "--format", "ril", "-", stdin=FIG2.read_text()).stdout == ril + "\n"


def test_json_names_the_source_of_every_line():
    result = ril_sketch("convert", "--format", "json", SKETCHES / "experiment1_station_to_mcdonalds.json")
    assert result.returncode == 0, result.stderr
    doc = json.loads(result.stdout)
    assert doc["readable"] and doc["executable"]
    assert len(doc["sources"]) == doc["ril"].count("\n") == 11
    assert doc["sources"][0] == 'notifies[0] "start"'
    assert doc["sources"][3] == 'notifies[1] "car-park"'
    assert doc["route"]["script"] == doc["script"]
    assert doc["sketch_diagnostics"] == []


def test_an_unreadable_sketch_exits_1_naming_the_element(tmp_path):
    sketch = json.loads(FIG2.read_text())
    sketch["notifies"][3]["from"] = [65, 200]  # the Lidl's dashed line starts off the path
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(sketch))
    result = ril_sketch("convert", path)
    assert result.returncode == 1
    assert f'{path}: notifies[3] "lidl": error: starts at (65, 200), 70 away from the path: ignored' in result.stderr
    assert "the sketch cannot be read as it is drawn" in result.stderr
    assert "$PASS(Lidl" not in result.stdout  # the rest is still read
    assert "$PASS(KarStadt, RIGHT)" in result.stdout


def test_not_a_sketch_and_usage_errors_exit_2(tmp_path):
    broken = tmp_path / "broken.json"
    broken.write_text('{"sketch": 1,\n "moves": [[}\n')
    result = ril_sketch("convert", broken)
    assert result.returncode == 2
    assert result.stderr.startswith(f"{broken}:2:")
    assert ril_sketch("convert", tmp_path / "nowhere.json").returncode == 2
    assert ril_sketch("render", FIG2).returncode == 2  # no -o
    assert ril_sketch("render", FIG2, "-o", tmp_path / "x.gif").returncode == 2
    assert ril_sketch("paint", FIG2).returncode == 2
    assert ril_sketch("convert", "--format", "xml", FIG2).returncode == 2
    assert "usage: ril_sketch convert" in ril_sketch("--help").stdout


@pytest.mark.parametrize("name", ["fig2_townhall_to_railway", "experiment1_station_to_mcdonalds"])
def test_render_draws_png_and_svg(tmp_path, name):
    png, svg = tmp_path / "s.png", tmp_path / "s.svg"
    for out in (png, svg):
        result = ril_sketch("render", SKETCHES / f"{name}.json", "-o", out, "--width", 640)
        assert result.returncode == 0, result.stderr
    data = png.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    assert int.from_bytes(data[16:20], "big") == 640  # IHDR width
    text = svg.read_text()
    assert text.startswith("<?xml") and 'width="640"' in text
    assert text.count('<g class="landmark"') == len(json.loads((SKETCHES / f"{name}.json").read_text())["landmarks"])
    assert 'stroke-dasharray' in text and '<g class="robot" data-heading="90">' in text and '<g class="stop">' in text


def test_png_shows_the_papers_style(tmp_path):
    cv2 = pytest.importorskip("cv2")
    np = pytest.importorskip("numpy")
    png = tmp_path / "fig2.png"
    assert ril_sketch("render", FIG2, "-o", png).returncode == 0
    image = cv2.imread(str(png))
    assert image.shape[1] == 800
    # Solid black path, blue dashed notify lines, red target, white background.
    black = np.all(image < 40, axis=2).sum()
    blue = np.all(image == (192, 96, 48), axis=2).sum()  # BGR of #3060c0
    red = np.all(image == (48, 48, 192), axis=2).sum()   # BGR of #c03030
    assert black > 2000 and blue > 300 and red > 100
    assert np.all(image[0, 0] == 255)


def test_topological_map_of_a_sketch(tmp_path):
    svg = tmp_path / "map.svg"
    result = ril_sketch("convert", "--format", "ril", "--map-svg", svg, FIG2)
    assert result.returncode == 0, result.stderr
    assert b"<svg" in svg.read_bytes()


def test_svg_sketches_read_like_json(tmp_path):
    # A plain SVG drawing (solid path, dashed notifies, text labels) and a rendered picture.
    assert ril_sketch("convert", "--format", "fig4", SKETCHES / "fig2_townhall_to_railway.svg").stdout == FIG4
    svg = tmp_path / "fig2.svg"
    assert ril_sketch("render", FIG2, "-o", svg).returncode == 0
    again = ril_sketch("convert", "--format", "fig4", svg)
    assert again.returncode == 0, again.stderr
    assert again.stdout == FIG4
