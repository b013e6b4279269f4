"""The routes written for issue 7's acceptance (tests/data/routes/NAME.{ril,en,yaml} and
tests/data/sketches/NAME.json): together they use all nine RIL commands, counts and
controlled English; each is told in RIL and English with one script; and their sketches, drawn
on the city grid (sketch unit = 1 cm of the world frame), put the route's path on the
metadata's waypoints and every landmark in its own block, so the sides the route names (which
the sketch reading derives from the drawing, test_multimodal_agreement.py) are the city's."""
import json
import math
import re
import subprocess
import sys

import pytest
import yaml

from sketch_tools import ROOT, tool

sys.path.insert(0, str(ROOT / "tests" / "scripts"))
import city_judge  # noqa: E402

ROUTES = ROOT / "tests" / "data" / "routes"
PAPER = {"fig2_townhall_to_railway", "experiment1_station_to_mcdonalds"}
MINE = sorted(p.stem for p in ROUTES.glob("*.yaml") if p.stem not in PAPER)
COMMANDS = {"START", "STOP", "BE", "GO", "CROSS", "PASS", "FOLLOW", "ROTATE", "TURN"}
CITY = city_judge.city()
SCALE = 100.0  # sketch units per metre


def run(*args):
    result = subprocess.run([str(a) for a in args], capture_output=True, text=True, timeout=60)
    assert result.returncode == 0, result.stderr
    return result.stdout


def meta(name):
    return yaml.safe_load((ROUTES / f"{name}.yaml").read_text())


def canonical(path):
    return run(tool("ril_parse"), "--format", "ril", path)


def test_five_routes_use_all_nine_commands_counts_and_english():
    assert len(MINE) >= 5
    used, counts = set(), []
    for name in MINE:
        m = meta(name)
        ril = canonical(ROOT / m["route"])
        used |= set(re.findall(r"^\$([A-Z]+)\(", ril, re.M))
        counts += re.findall(r"^\$(?:GO|TURN)\((\d+),", ril, re.M)
        assert (ROOT / m["english"]).read_text().lstrip()[:1] != "$"   # told in English
        assert run(tool("ril_parse"), "--language", "en", ROOT / m["english"]) == \
            run(tool("ril_parse"), ROOT / m["route"])
    assert used == COMMANDS
    assert counts and all(int(n) >= 2 for n in counts)
    assert any(meta(n)["obstacles"] for n in MINE)


@pytest.mark.parametrize("name", MINE)
def test_the_sketch_is_drawn_on_the_city(name):
    m = meta(name)
    sk = json.loads((ROOT / m["sketch"]).read_text())
    points = [tuple(c / SCALE for c in p) for mv in sk["moves"] for p in mv["points"]]
    path = [points[0]] + [p for a, p in zip(points, points[1:]) if p != a]
    wp = [tuple(map(float, p)) for p in m["waypoints"]]
    # the drawn path is the walk (corners and ends; straight runs may be drawn in pieces)
    assert [p for p in path if p in wp] == wp and path[0] == wp[0] and path[-1] == wp[-1]
    assert tuple(c / SCALE for c in sk["robot"]["at"]) == wp[0]
    turn = math.radians(sk["robot"]["heading"]) - m["start"]["yaw"]
    assert abs((turn + math.pi) % (2 * math.pi) - math.pi) < 1e-5
    # junctions at crossroads
    for j in sk.get("junctions", []):
        x, y = (c / SCALE for c in j["at"])
        assert len(CITY.on_street_centre_line(x, y)) == 2, j
    # every landmark drawn in its own block (a Building in an ordinary building's block)
    ordinary = {b.owner for b in CITY.buildings if b.owner.startswith("building_")}
    for lm in sk["landmarks"]:
        x, y = (c / SCALE for c in lm["at"])
        block = (math.floor(x / CITY.pitch), math.floor(y / CITY.pitch))
        name_ = run_name(lm["name"])
        if name_ == "Building":
            owner = "building_%s_%s" % tuple(str(v).replace("-", "m") for v in block)
            assert owner in ordinary, lm
        else:
            assert CITY.landmarks[name_].block == block, lm
    # the stop's landmark is the destination
    stop_ids = sk["stop"].get("landmarks") or [sk["stop"]["landmark"]]
    names = {lm["id"]: run_name(lm["name"]) for lm in sk["landmarks"]}
    assert [names[i] for i in stop_ids] == [m["destination"]["landmark"]]


_SYNONYMS = {}


def run_name(name):
    """The lexicon's canonical name of a landmark name or synonym (as the sketch reads it)."""
    if not _SYNONYMS:
        lex = yaml.safe_load((ROOT / "src" / "ril_interpreter" / "config" / "lexicon.yaml").read_text())
        for entry in lex["landmarks"]:
            for n in [entry["name"], *entry.get("synonyms", [])]:
                _SYNONYMS[re.sub(r"[' ]", "", n).lower()] = entry["name"]
    return _SYNONYMS[re.sub(r"[' ]", "", name).lower()]
