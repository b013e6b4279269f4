"""Multimodal agreement: every route in tests/ told as a sketch, in RIL and in English gives one
and the same symbolic script (and the paper's Fig. 4 where the golden case has it).

A route is a name: NAME.ril and NAME.en anywhere under tests/ (tests/data/golden,
tests/data/sketches, tests/worlds/routes, ...), NAME.json (and NAME.svg, the same drawn in
SVG) in tests/data/sketches. Every route needs its JSON sketch.

Two kinds of route are treated apart:
- tests/data/routes/faulty/ and tests/data/routes/generated/ are skipped (see `FAULTY`,
  `GENERATED`);
- a route that uses $CROSS, $FOLLOW or $ROTATE cannot be drawn exactly (see `UNDRAWABLE`):
  its sketch draws the same route with the paper's three sketch actions, and must agree with
  its verbal versions action by action (same segments, same primitives, same positions and
  views); its verbal versions still agree exactly."""
import os
import pathlib
import re
import subprocess

import pytest

from sketch_tools import ROOT, tool

TESTS = ROOT / "tests"
SKETCHES = TESTS / "data" / "sketches"
GOLDEN_SCRIPTS = {"fig2_townhall_to_railway": TESTS / "data" / "golden" / "fig4_townhall_to_railway.sym"}

FAULTY = (TESTS / "data" / "routes" / "faulty").resolve()
# Generated routes have no sketch (test_generated_routes.py reads their RIL and English).
GENERATED = (TESTS / "data" / "routes" / "generated").resolve()
"""Routes with wrong instructions (issue 7: one wrong instruction run with defaults, two
consecutive ones refused). They have no equivalent sketch by nature: a sketch is read into
well-formed RIL only, so it cannot hold an unknown command or a missing argument, and a
refused route gives no script to compare (ril_parse exits 1). test_faulty_routes.py checks
what the interpreter says about them."""

UNDRAWABLE = {"CROSS", "FOLLOW", "ROTATE"}
"""Commands the paper's graphical route description has no element for: a sketch has only
move, notify and stop, which give $START, $BE, $GO, $PASS, $TURN and $STOP (docs/ril.md,
"Sketches", "Map reasoning"). A crossing is drawn as a straight line over the junction, a
follow as a line, a rotation around a landmark's corner as a turn."""


def route_files():
    """{name: [files]} for the verbal routes under tests/, each real file once."""
    routes, seen = {}, set()
    for folder, subfolders, files in os.walk(TESTS, followlinks=True):
        if pathlib.Path(folder).resolve() in (FAULTY, GENERATED):
            subfolders[:] = []
            continue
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


def canonical_ril(path):
    result = subprocess.run([str(tool("ril_parse")), "--format", "ril", str(path)],
                            capture_output=True, text=True, timeout=60)
    assert result.returncode == 0, f"{path}: {result.stderr}"
    return result.stdout


def undrawable_commands(paths):
    """The commands of UNDRAWABLE that the verbal versions use."""
    used = set()
    for path in paths:
        used |= {c.upper() for c in re.findall(r"^\s*\$([A-Za-z]+)", canonical_ril(path), re.M)}
    return used & UNDRAWABLE


def actions(script):
    """A script action by action as a sketch can draw it: segment and primitive of every
    line, the direction of every change of orientation, and for positions (!BE_AT, !VIEW)
    the relations with the landmarks named (symbols, variables and reference systems left
    out, since the undrawn relations shift their numbers)."""
    out = []
    for line in script.splitlines():
        head, relations, symbols = line.split(";;")
        seg, prim = re.match(r"(\d+)-!(\w+)\(", head).groups()
        if prim in ("BE_AT", "VIEW"):
            names = dict(re.findall(r"(LM\d+)\( (\w+),\w+\)", symbols))
            relations = re.sub(r"LM\d+", lambda m: names[m.group(0)], relations)
            relations = re.sub(r"\b[pd]\d+,|,?rsys\d+", "", relations)
            out.append(f"{seg}-!{prim} {relations}")
        elif prim == "CH_ORIENT":
            out.append(f"{seg}-!{prim} " + re.match(r"TO\(d\d+,(\w+)\(", relations).group(1))
        else:
            out.append(f"{seg}-!{prim}")
    return out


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
    if undrawable_commands(verbal):
        scripts = {path: script_of(path) for path in verbal}
        first = verbal[0]
        for path in verbal[1:]:
            assert scripts[path] == scripts[first], f"{path.relative_to(ROOT)} and {first.relative_to(ROOT)} differ"
        assert actions(scripts[first]) == actions(expected), \
            f"{first.relative_to(ROOT)} and {sketch.relative_to(ROOT)} differ action by action"
        return
    for path in verbal:
        assert script_of(path) == expected, f"{path.relative_to(ROOT)} and {sketch.relative_to(ROOT)} differ"
    if name in GOLDEN_SCRIPTS:
        assert expected == GOLDEN_SCRIPTS[name].read_text()
