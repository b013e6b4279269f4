"""Multimodal agreement: every route in tests/ told as a sketch, in RIL and in English gives one
and the same symbolic script (and the paper's Fig. 4 where the golden case has it).

A route is a name: NAME.ril and NAME.en anywhere under tests/ (tests/data/golden,
tests/data/sketches, tests/worlds/routes, ...), NAME.json (and NAME.svg, the same drawn in
SVG) in tests/data/sketches. Every route needs its JSON sketch."""
import os
import pathlib
import subprocess

import pytest

from sketch_tools import ROOT, tool

TESTS = ROOT / "tests"
SKETCHES = TESTS / "data" / "sketches"
GOLDEN_SCRIPTS = {"fig2_townhall_to_railway": TESTS / "data" / "golden" / "fig4_townhall_to_railway.sym"}


def route_files():
    """{name: [files]} for the verbal routes under tests/, each real file once."""
    routes, seen = {}, set()
    for folder, _, files in os.walk(TESTS, followlinks=True):
        for f in sorted(files):
            path = pathlib.Path(folder) / f
            if path.suffix not in (".ril", ".en") or not path.exists():
                continue
            real = path.resolve()
            if real in seen:
                continue
            seen.add(real)
            routes.setdefault(path.stem, []).append(path)
    for sketch in [*SKETCHES.glob("*.json"), *SKETCHES.glob("*.svg")]:
        routes.setdefault(sketch.stem, [])
    return routes


ROUTES = route_files()


def script_of(path):
    if path.suffix in (".json", ".svg"):
        cmd = [str(tool("ril_sketch")), "convert", "--format", "fig4", str(path)]
    else:
        cmd = [str(tool("ril_parse")), str(path)]
    result = subprocess.run(cmd, capture_output=True, text=True, timeout=60)
    assert result.returncode == 0, f"{path}: {result.stderr}"
    return result.stdout


def test_there_are_routes_to_compare():
    assert {"fig2_townhall_to_railway", "experiment1_station_to_mcdonalds"} <= set(ROUTES)


@pytest.mark.parametrize("name", sorted(ROUTES))
def test_sketch_ril_and_english_give_the_same_script(name):
    sketch = SKETCHES / f"{name}.json"
    assert sketch.is_file(), f"route {name} has no sketch: draw it as tests/data/sketches/{name}.json"
    verbal = ROUTES[name]
    assert verbal, f"sketch {name} has no RIL or English version under tests/"
    expected = script_of(sketch)
    svg = SKETCHES / f"{name}.svg"
    if svg.is_file():
        assert script_of(svg) == expected, f"{svg.relative_to(ROOT)} and {sketch.relative_to(ROOT)} differ"
    for path in verbal:
        assert script_of(path) == expected, f"{path.relative_to(ROOT)} and {sketch.relative_to(ROOT)} differ"
    if name in GOLDEN_SCRIPTS:
        assert expected == GOLDEN_SCRIPTS[name].read_text()
