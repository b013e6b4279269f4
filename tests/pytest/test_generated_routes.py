"""The generated routes walked as rostests (issue 16; tests/generated/*.test and
tests/data/routes/generated/): each is what route_grounding's generate_route_runs writes today
(the generator and the harness have not drifted from the committed files), told in RIL and
English with one script, and its metadata hold for the independent judge: the start on a
street's centre line heading along it, the walk's end at the destination by CITY.md's rule."""
import math
import pathlib
import re
import subprocess
import sys

import pytest
import yaml

from sketch_tools import ROOT, tool

sys.path.insert(0, str(ROOT / "tests" / "scripts"))
import city_judge  # noqa: E402

DATA = ROOT / "tests" / "data" / "routes" / "generated"
TESTS = ROOT / "tests" / "generated"
NAMES = sorted(p.stem for p in TESTS.glob("*.test"))


def run(*args):
    result = subprocess.run([str(a) for a in args], capture_output=True, text=True, timeout=120)
    assert result.returncode == 0, result.stderr
    return result.stdout


def test_ten_routes_as_the_generator_writes_them(tmp_path):
    assert len(NAMES) == 10
    seeds = {re.match(r"gen_(\d+)_\d+$", n).group(1) for n in NAMES}
    assert len(seeds) == 1, seeds
    (tmp_path / "data").mkdir()
    (tmp_path / "tests").mkdir()
    run(tool("generate_route_runs", "route_grounding"), "--seed", seeds.pop(), "--pick", len(NAMES),
        "--out", tmp_path / "data", "--tests", tmp_path / "tests")
    for name in NAMES:
        for folder, here, suffixes in ((tmp_path / "data", DATA, (".ril", ".en", ".yaml")),
                                       (tmp_path / "tests", TESTS, (".test",))):
            for suffix in suffixes:
                assert (folder / (name + suffix)).read_text() == (here / (name + suffix)).read_text(), name + suffix


@pytest.mark.parametrize("name", NAMES)
def test_the_metadata_hold_for_the_judge(name):
    m = yaml.safe_load((DATA / f"{name}.yaml").read_text())
    assert run(tool("ril_parse"), "--language", "en", ROOT / m["english"]) == run(tool("ril_parse"), ROOT / m["route"])
    city = city_judge.city()
    start = m["start"]
    assert city.on_street_centre_line(start["x"], start["y"]), start
    (x0, y0), (x1, y1) = m["waypoints"][0], m["waypoints"][1]
    assert (x0, y0) == (start["x"], start["y"])
    heading = math.atan2(y1 - y0, x1 - x0)
    assert abs((heading - start["yaw"] + math.pi) % (2 * math.pi) - math.pi) < 1e-5
    (xa, ya), (xb, yb) = m["waypoints"][-2], m["waypoints"][-1]
    reached, why = city_judge.destination_check(m, xb, yb, math.atan2(yb - ya, xb - xa))
    assert reached, why
    length = sum(math.dist(a, b) for a, b in zip(m["waypoints"], m["waypoints"][1:]))
    assert length == pytest.approx(m["length_m"])
    test = (TESTS / f"{name}.test").read_text()
    assert f'generated/{name}.yaml' in test and re.search(rf'generated/{name}\.(ril|en)"', test)
